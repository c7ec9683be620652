cmake_minimum_required(VERSION 3.16)
project(oFreq VERSION 0.1.0 LANGUAGES CXX)
# CMake 3.22+: honour CXX_EXTENSIONS OFF although the compiler's default standard already satisfies cxx_std_17
# (g++ defaults to gnu++17), so that the build is -std=c++17 as before.
if(POLICY CMP0128)
  cmake_policy(SET CMP0128 NEW)
endif()

# ISO C++ (-std=c++17, not gnu++17): the default of every target's CXX_EXTENSIONS property, which an interface
# target cannot carry. The standard itself and the warnings are ofreqBuildOptions' (below).
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Every executable (oFreq, the importers, the test programs) in build/, where the tests, bin/tools/RunFunctions
# and tests/identity look for them; the libFuzzer targets choose build/fuzz themselves.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Unity build, precompiled headers, ccache's sloppiness for them (docs/developing.md, "Build time").
include(cmake/BuildSpeed.cmake)

# CI's second build: AddressSanitizer and UndefinedBehaviorSanitizer, undefined behaviour fatal. Run its unit,
# bad-input and fuzz tests with `ctest -L sanitize` (.ci/run does).
option(OFREQ_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(OFREQ_SANITIZE)
  # -O1 (after the build type's -O2): what the sanitizers' authors advise, and a faster build on CI's 2 cores.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz): clang++ only. Everything is built with coverage instrumentation and ASan/UBSan;
# only the fuzz targets link libFuzzer's main. Usually configured alone, with -DBUILD_TESTING=OFF.
option(OFREQ_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang++ and libFuzzer)" OFF)
if(OFREQ_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OFREQ_FUZZ needs clang++ (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The C++ standard and the warnings of everything built here, through ofreqCore (which every target links).
add_library(ofreqBuildOptions INTERFACE)
target_compile_features(ofreqBuildOptions INTERFACE cxx_std_17)
target_compile_options(ofreqBuildOptions INTERFACE -Wall -Wextra -Wpedantic)

# One library per module (docs/developing.md, "Module map"); each links PUBLIC exactly the modules it may
# include, and ctest includeGraph (tests/layering) fails on an #include outside that graph. Data flows one way:
# dictionary -> case model (hydro, model) -> assembly -> solver -> postprocessing -> writers.
# What every module uses: errors, aliases, DOFs, number formatting, quoting input in messages, reading input
# files at the trust boundary, the log, the one write transaction.
add_library(ofreqCore STATIC src/core/Text.cpp src/core/RegularFile.cpp src/core/Names.cpp src/core/CaseLock.cpp
  src/core/CaseTransaction.cpp src/core/Log.cpp src/core/Dofs.cpp src/core/NumberFormat.cpp src/core/FoamHeader.cpp)
target_include_directories(ofreqCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ofreqCore PUBLIC Eigen3::Eigen ofreqBuildOptions)
target_compile_definitions(ofreqCore PUBLIC OFREQ_VERSION="${PROJECT_VERSION}")

add_library(ofreqDictionary STATIC
  src/dictionary/Lexer.cpp src/dictionary/Dictionary.cpp src/dictionary/Parser.cpp
  src/dictionary/ValueReader.cpp src/dictionary/DofList.cpp src/dictionary/Lookup.cpp)
target_link_libraries(ofreqDictionary PUBLIC ofreqCore)

# The hydrodynamic database (constant/hydroData): reading, interpolation, symmetry.
add_library(ofreqHydro STATIC src/hydro/HydroDatabase.cpp src/hydro/HydroDatabaseWriter.cpp src/hydro/Interpolation.cpp
                              src/hydro/Symmetry.cpp)
target_link_libraries(ofreqHydro PUBLIC ofreqDictionary)

add_library(ofreqModel STATIC
  src/model/Quantity.cpp src/model/Control.cpp src/model/Bodies.cpp src/model/Forces.cpp src/model/CaseModel.cpp)
target_link_libraries(ofreqModel PUBLIC ofreqHydro)

add_library(ofreqWaves STATIC src/waves/Spectrum.cpp src/waves/SeaState.cpp src/waves/SpectrumReader.cpp
  src/waves/spectra/Jonswap.cpp src/waves/spectra/PiersonMoskowitz.cpp src/waves/spectra/PmFamily.cpp
  src/waves/spectra/Custom.cpp)
target_link_libraries(ofreqWaves PUBLIC ofreqDictionary)
# Outside the unity build (cmake/BuildSpeed.cmake): these bring detail::num and detail::pi into namespace
# ofreq, which the other files' own num and pi make ambiguous in one translation unit.
set_source_files_properties(src/waves/spectra/Jonswap.cpp src/waves/spectra/PiersonMoskowitz.cpp
  src/waves/spectra/PmFamily.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

add_library(ofreqAssembly STATIC
  src/assembly/MomentumMatrix.cpp src/assembly/UserForces.cpp src/assembly/HydroMatrices.cpp
  src/assembly/GlobalSystem.cpp src/assembly/ForceModels.cpp)
target_link_libraries(ofreqAssembly PUBLIC ofreqModel)

find_package(Threads REQUIRED)
add_library(ofreqSolver STATIC src/solver/Solver.cpp src/solver/FrequencySweep.cpp)
target_link_libraries(ofreqSolver PUBLIC ofreqAssembly Threads::Threads)

# Quantities derived from the solved motions: point motions, the force balance, power, statistics.
add_library(ofreqPost STATIC src/postprocessing/Points.cpp src/postprocessing/ForceBalance.cpp
  src/postprocessing/NaturalFrequencies.cpp src/postprocessing/Power.cpp src/postprocessing/Statistics.cpp)
target_link_libraries(ofreqPost PUBLIC ofreqAssembly ofreqWaves)

add_library(ofreqWriters STATIC src/writers/TimeName.cpp
  src/writers/ResponseWriter.cpp src/writers/CaseOutput.cpp src/writers/PostWriters.cpp src/writers/FiniteCheck.cpp)
target_link_libraries(ofreqWriters PUBLIC ofreqPost)

# The outputs as function objects (read, execute, write), selected by controlDict's outputs.
add_library(ofreqFunctionObjects STATIC src/functionObjects/FunctionObjects.cpp
  src/functionObjects/ResponsesFunction.cpp src/functionObjects/PointsFunction.cpp
  src/functionObjects/ForcesFunction.cpp src/functionObjects/PowerFunction.cpp
  src/functionObjects/StatisticsFunction.cpp src/functionObjects/NaturalFrequenciesFunction.cpp)
target_link_libraries(ofreqFunctionObjects PUBLIC ofreqWriters)

add_executable(oFreq src/apps/oFreq/oFreq.cpp src/apps/oFreq/CommandLine.cpp src/apps/oFreq/SolveLog.cpp)
target_link_libraries(oFreq PRIVATE ofreqSolver ofreqFunctionObjects)

add_executable(oFreqDiff src/apps/oFreqDiff/oFreqDiff.cpp src/apps/oFreqDiff/ResponseSet.cpp)
target_link_libraries(oFreqDiff PRIVATE ofreqDictionary)

# BEM importers: the shared front end (importerMain: ImportRequest, options, the one write through the case
# transaction), then one library and one thin application per BEM code, each declared by ofreq_importer in
# src/importers/<code>/CMakeLists.txt.
add_library(ofreqImport STATIC src/importers/ImportedCase.cpp src/importers/TextFile.cpp src/importers/ImporterMain.cpp)
target_link_libraries(ofreqImport PUBLIC ofreqHydro)
# ofreq_importer(<app> <library> <sources...>): the reader library (sources relative to the calling folder) and
# the application src/apps/<app>/<app>.cpp over it, built beside oFreq in build/ (the one runtime output
# directory; bin/tools/RunFunctions puts it on PATH).
function(ofreq_importer app library)
  add_library(${library} STATIC ${ARGN})
  target_link_libraries(${library} PUBLIC ofreqImport)
  add_executable(${app} ${PROJECT_SOURCE_DIR}/src/apps/${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE ${library})
endfunction()
foreach(code wamit capytaine nemoh aqwa)
  add_subdirectory(src/importers/${code})
endforeach()

# bench/parserBenchmark (Google Benchmark), where the library is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(OFREQ_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
ofreq_precompile_all()
