cmake_minimum_required(VERSION 3.16)
project(oFreq VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# CI's second build: AddressSanitizer and UndefinedBehaviorSanitizer, undefined behaviour fatal. Run its unit,
# bad-input and fuzz tests with `ctest -L sanitize` (.ci/run does).
option(OFREQ_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(OFREQ_SANITIZE)
  # -O1 (after the build type's -O3): what the sanitizers' authors advise, and a faster build on CI's 2 cores.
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

# One library per module; data flows one way:
# dictionary -> model (with hydro) -> assembly -> solver -> writers.
# What every module uses: errors, aliases, quoting input in messages, reading input files at the trust boundary.
add_library(ofreqCore STATIC src/core/Text.cpp src/core/RegularFile.cpp src/core/Names.cpp src/core/CaseLock.cpp
  src/core/CaseTransaction.cpp src/core/Log.cpp)
target_include_directories(ofreqCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ofreqCore PUBLIC Eigen3::Eigen)
target_compile_definitions(ofreqCore PUBLIC OFREQ_VERSION="${PROJECT_VERSION}")

add_library(ofreqDictionary STATIC
  src/dictionary/Lexer.cpp src/dictionary/Dictionary.cpp src/dictionary/Parser.cpp
  src/dictionary/ValueReader.cpp)
target_link_libraries(ofreqDictionary PUBLIC ofreqCore)

add_library(ofreqModel STATIC
  src/model/Dofs.cpp src/model/Control.cpp src/model/Bodies.cpp src/model/Forces.cpp
  src/model/CaseModel.cpp src/hydro/HydroDatabase.cpp src/hydro/Interpolation.cpp src/hydro/Symmetry.cpp)
target_link_libraries(ofreqModel PUBLIC ofreqDictionary)

add_library(ofreqWaves STATIC src/waves/Spectrum.cpp src/waves/SeaState.cpp)
target_link_libraries(ofreqWaves PUBLIC ofreqDictionary)

add_library(ofreqAssembly STATIC
  src/assembly/MomentumMatrix.cpp src/assembly/UserForces.cpp src/assembly/HydroMatrices.cpp
  src/assembly/GlobalSystem.cpp)
target_link_libraries(ofreqAssembly PUBLIC ofreqModel)

find_package(Threads REQUIRED)
add_library(ofreqSolver STATIC src/solver/Solver.cpp src/solver/FrequencySweep.cpp)
target_link_libraries(ofreqSolver PUBLIC ofreqAssembly Threads::Threads)

# Quantities derived from the solved motions: point motions, the force balance, power, statistics.
add_library(ofreqPost STATIC src/postprocessing/Points.cpp src/postprocessing/ForceBalance.cpp
  src/postprocessing/NaturalFrequencies.cpp src/postprocessing/Power.cpp src/postprocessing/Statistics.cpp)
target_link_libraries(ofreqPost PUBLIC ofreqAssembly ofreqWaves)

add_library(ofreqWriters STATIC src/writers/TimeName.cpp src/writers/NumberFormat.cpp
  src/writers/ResponseWriter.cpp src/writers/CaseOutput.cpp src/writers/PostWriters.cpp)
target_link_libraries(ofreqWriters PUBLIC ofreqPost)

add_executable(oFreq src/apps/oFreq/oFreq.cpp)
target_link_libraries(oFreq PRIVATE ofreqSolver ofreqWriters)

add_executable(oFreqDiff src/apps/oFreqDiff/oFreqDiff.cpp src/apps/oFreqDiff/ResponseSet.cpp)
target_link_libraries(oFreqDiff PRIVATE ofreqDictionary)

# BEM importers: the shared front end (importerMain: ImportRequest, options, the one write through the case
# transaction), then one library and one thin application per BEM code, each declared by ofreq_importer in
# src/importers/<code>/CMakeLists.txt.
add_library(ofreqImport STATIC src/importers/ImportedCase.cpp src/importers/TextFile.cpp src/importers/ImporterMain.cpp)
target_link_libraries(ofreqImport PUBLIC ofreqAssembly ofreqWriters)
# ofreq_importer(<app> <library> <sources...>): the reader library (sources relative to the calling folder) and
# the application src/apps/<app>/<app>.cpp over it, built beside oFreq in build/ (bin/tools/RunFunctions puts it
# on PATH).
function(ofreq_importer app library)
  add_library(${library} STATIC ${ARGN})
  target_link_libraries(${library} PUBLIC ofreqImport)
  add_executable(${app} ${PROJECT_SOURCE_DIR}/src/apps/${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE ${library})
  set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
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
