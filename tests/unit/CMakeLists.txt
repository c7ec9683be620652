# One GoogleTest executable per module. OFREQ_TEST_DATA points at tests/unit/data for file-based tests.
# Every test here also runs in CI's sanitizer build (ctest -L sanitize). A directory label, because
# gtest_discover_tests splits a label list into separate properties.
set_property(DIRECTORY APPEND PROPERTY LABELS sanitize)
function(ofreq_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ofreqSolver ofreqFunctionObjects GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OFREQ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 TEST_PREFIX "${name}."
    PROPERTIES LABELS unit)
endfunction()

ofreq_unit_test(coreTest CoreTest.cpp)
ofreq_unit_test(dictionaryTest DictionaryTest.cpp)
ofreq_unit_test(lookupTest LookupTest.cpp)
ofreq_unit_test(modelTest ModelTest.cpp)
ofreq_unit_test(hydroTest HydroTest.cpp)
ofreq_unit_test(assemblyTest AssemblyTest.cpp)
ofreq_unit_test(solverTest SolverTest.cpp)
ofreq_unit_test(writersTest WritersTest.cpp)
ofreq_unit_test(wavesTest WavesTest.cpp)
ofreq_unit_test(postprocessingTest PostprocessingTest.cpp)
target_link_libraries(wavesTest PRIVATE ofreqWaves)
