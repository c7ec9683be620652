# Unit tests (GoogleTest), one executable per module, mirroring src/.
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(unit)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Bad input: every broken case gives one clear message, exit status 1 and no output.
add_test(NAME badInput
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/errors/test_bad_input.py
          --bin $<TARGET_FILE_DIR:oFreq>)

# The independent numpy implementation against oFreq on random cases.
add_test(NAME randomCases
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/random_cases.py
          --ofreq $<TARGET_FILE:oFreq> --count 200 --seed 2026)

set_tests_properties(badInput PROPERTIES LABELS "badInput;sanitize")

# The module graph of docs/developing.md: no #include in src/ climbs or crosses outside it; the self-test plants
# such includes in a copy of src/ and expects each reported.
add_test(NAME includeGraph COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.py)
add_test(NAME includeGraphSelftest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.py --selftest)

# Issue 8's code shape: function size (lizard) and runs of six lines that stand twice in src/.
add_test(NAME codeShape COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality/check_code_shape.py)
add_test(NAME codeShapeSelftest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality/check_code_shape.py --selftest)
# Every C++ file of src/, tests/ and bench/ formatted as .clang-format says (clang-format 14); the self-test
# proves the check can fail.
add_test(NAME clangFormat
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality/check_format.py ${PROJECT_SOURCE_DIR})
add_test(NAME clangFormatSelftest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality/check_format.py --selftest)

# Reference cases in cases/, listed with their tolerances in tests/regression.yaml.
add_test(NAME regression
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression.py
          --bin $<TARGET_FILE_DIR:oFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/regression)

# Issue 8's byte-identity check: every tutorial, reference case and importer run writes the bytes it wrote on
# the main the refactor started from (tests/identity/identity.yaml, manifest.json; tag issue8-base).
add_test(NAME identity
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/identity/check_identity.py
          --bin $<TARGET_FILE_DIR:oFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/identity)

# Mutation fuzzing of the tutorials' inputs: no input may crash oFreq or leave output behind.
add_test(NAME fuzzInputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.py
          --bin $<TARGET_FILE_DIR:oFreq> --count 1000 --seed 7)
set_tests_properties(fuzzInputs PROPERTIES LABELS "fuzz;sanitize")

# The Python tooling's own checks: the numpy reference against analytic answers, the parser, the generator,
# and that deliberately wrong solvers are caught.
add_test(NAME pythonTools
  COMMAND ${Python3_EXECUTABLE} -m unittest test_python_tools
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
add_test(NAME eomReferenceSelftest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/eom_reference.py --selftest
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)

# Importer tests, one folder per BEM code.
foreach(code common wamit capytaine nemoh aqwa rm3)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/importers/${code}/CMakeLists.txt)
    add_subdirectory(importers/${code})
  endif()
endforeach()

# Derived outputs (derivative orders, points, the force balance) against independent computations.
add_test(NAME derivedOutputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_derived_outputs.py --ofreq $<TARGET_FILE:oFreq>)
add_test(NAME naturalFrequencies
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_natural_frequencies.py --ofreq $<TARGET_FILE:oFreq>)
add_test(NAME naturalModes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_natural_modes.py --ofreq $<TARGET_FILE:oFreq>
          --wamit $<TARGET_FILE:wamitToOFreq>)
add_test(NAME absorbedPower
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_power.py --ofreq $<TARGET_FILE:oFreq>)
add_test(NAME seaStateStatistics
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_statistics.py --ofreq $<TARGET_FILE:oFreq>)
# Attacks on the output function objects: bad outputs, points, power and waves files, edge runs, a re-run with
# another output set, SIGKILL and SIGTERM during the write of each output kind.
add_test(NAME functionObjectAttack
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_function_object_attack.py
          --bin $<TARGET_FILE_DIR:oFreq>)

# oFreqPlot writes its figures for a real case (tests/plot).
add_subdirectory(plot)

# The frequency sweep gives the same bytes on any number of threads.
add_test(NAME threads
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_threads.py --ofreq $<TARGET_FILE:oFreq>)

# What the solver reports: non-finite results and coefficients (naming their inputs), resonance (the
# componentwise condition against numpy), the ill-conditioning warning and the backward error.
add_test(NAME solverDiagnostics
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_solver_diagnostics.py --ofreq $<TARGET_FILE:oFreq>)
# Natural mode shapes and damping ratios with unequal, coupled masses against numpy's generalised eigenproblem.
add_test(NAME naturalModesUnequalMasses
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_unequal_masses.py --ofreq $<TARGET_FILE:oFreq>)
# Writes are one transaction (docs/output.md): kill -9 at random instants of a 25-body write, stale outputs of an
# earlier run, two runs on one case, dead runs' staging folders, a full disk, a read-only case, a failed import.
foreach(t kill stale lock staging journal recovery signal symlink disk room)
  add_test(NAME transaction_${t}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/transaction/test_transaction.py
            --bin $<TARGET_FILE_DIR:oFreq> --source ${PROJECT_SOURCE_DIR} ${t})
  set_tests_properties(transaction_${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
# The kill test writes the issue's 25 bodies x 2000 frequencies 80 times: 15 minutes wall under a load of 10.
set_tests_properties(transaction_kill PROPERTIES TIMEOUT 3600 COST 10000)  # started first by ctest -j
# Names that become paths (bodies, hydroBody, sea states, points, absorbers) stay plain names.
add_test(NAME pathNames
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/errors/test_path_names.py --bin $<TARGET_FILE_DIR:oFreq>)

# Every dictionary input is bounded: nesting, #include fan-out, $macro expansion, special files, headers,
# byte-order marks and line ends.
add_test(NAME inputLimits
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/errors/test_input_limits.py --bin $<TARGET_FILE_DIR:oFreq>)

# Reading a case stays linear in its size (a ratio of CPU times, not an absolute time).
add_test(NAME parseScaling
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/errors/test_parse_scaling.py --bin $<TARGET_FILE_DIR:oFreq>)
