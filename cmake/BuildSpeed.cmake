# How the build stays short on a 2-core machine (docs/developing.md, "Build time"). Included by the top
# CMakeLists.txt before any target (the unity and launcher settings are the defaults of targets made after them);
# ofreq_precompile_all() at its end gives every target one of the two precompiled headers.

# Unity build: each target's sources compiled as one translation unit (at most 16 files each), so that the
# Eigen and standard-library templates they share are instantiated and optimised once per library, not once per
# file. The flags do not change. Names private to a file (anonymous namespaces, static functions) must
# therefore be unique within their module; a file that cannot be merged is listed with
# set_source_files_properties(<file> PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON). -DOFREQ_UNITY_BUILD=OFF builds
# file by file (faster rebuilds of one edited file).
option(OFREQ_UNITY_BUILD "Compile each target's sources as one translation unit (a faster clean build)" ON)
set(CMAKE_UNITY_BUILD ${OFREQ_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

# ccache caches the users of a precompiled header only with this sloppiness (ccache's manual, "Precompiled
# headers"); ccache 4.7 takes it from the environment only, hence `cmake -E env`.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache$")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

# The headers parsed by most files: Eigen/Core (through core/Types.hpp) and the standard library. Only system
# headers: a precompiled header of the project's own would rebuild everything on each edit of it. The
# decompositions (Eigen/LU, Eigen/Eigenvalues, Eigen/Geometry) stay out, so that a file still includes what it
# uses (docs/developing.md).
set(OFREQ_PRECOMPILED
  <Eigen/Core> <algorithm> <array> <cmath> <complex> <cstddef> <cstdint> <cstdio> <cstring> <filesystem>
  <fstream> <functional> <iostream> <limits> <map> <memory> <optional> <set> <sstream> <stdexcept> <string>
  <string_view> <utility> <vector>)

# The GoogleTest programs are not shipped: their own code (the TEST bodies and gtest's macros) is compiled at
# -O0; the libraries they test keep the build type's flags.
set(OFREQ_TEST_OPTIMISATION -O0)

# Release builds at -O2, not CMake's -O3 (as Debian builds its packages): most of a clean build was -O3's code
# generation for Eigen's templates. The results do not change: without -ffast-math GCC reassociates no
# floating-point operation at any -O level, and contracts a*b+c into an FMA (only where -march gives one; x86-64's
# baseline has none) at -O2 as at -O3; ctest identity is byte-identical; a 4,000-frequency, 7-heading two-body run took the same time (2.5 s) at both levels.
string(REGEX REPLACE "(^| )-O3( |$)" "\\1-O2\\2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

# Every library and program reuses ofreqCore's precompiled header, every GoogleTest program testPrecompiled's
# (the same headers and <gtest/gtest.h>): REUSE_FROM needs the same compile flags, which every target has
# through ofreqBuildOptions; a target's own compile definitions (OFREQ_TEST_DATA, ...) appear in none of these
# headers. A new module or test is covered without any change here.
function(ofreq_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    ofreq_collect_targets(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(ofreq_precompile_all)
  target_precompile_headers(ofreqCore PRIVATE ${OFREQ_PRECOMPILED})
  ofreq_collect_targets(${PROJECT_SOURCE_DIR} targets)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(NOT type MATCHES "^(STATIC_LIBRARY|EXECUTABLE)$" OR target STREQUAL "ofreqCore")
      continue()
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    if("GTest::gtest" IN_LIST links)
      if(NOT TARGET testPrecompiled)
        # An empty object library, the owner of the tests' precompiled header (GTest's imported targets are
        # local to tests/, hence the find_package here).
        find_package(GTest REQUIRED)
        file(WRITE ${PROJECT_BINARY_DIR}/testPrecompiled.cpp "// owner of the tests' precompiled header\n")
        add_library(testPrecompiled OBJECT ${PROJECT_BINARY_DIR}/testPrecompiled.cpp)
        target_link_libraries(testPrecompiled PRIVATE ofreqCore GTest::gtest)
        target_compile_options(testPrecompiled PRIVATE ${OFREQ_TEST_OPTIMISATION})
        target_precompile_headers(testPrecompiled PRIVATE ${OFREQ_PRECOMPILED} <gtest/gtest.h>)
      endif()
      target_compile_options(${target} PRIVATE ${OFREQ_TEST_OPTIMISATION})
      target_precompile_headers(${target} REUSE_FROM testPrecompiled)
    else()
      target_precompile_headers(${target} REUSE_FROM ofreqCore)
    endif()
  endforeach()
endfunction()
