add_executable(importCommonTest ImportCommonTest.cpp)
target_link_libraries(importCommonTest PRIVATE ofreqImport GTest::gtest GTest::gtest_main)
gtest_discover_tests(importCommonTest TEST_PREFIX "importCommonTest." DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS sanitize)  # one label: gtest_discover_tests splits lists

# Every importer reads only regular files of bounded size and quotes input safely; a WAMIT period of -5 is an
# error (test_file_access.py, sharing importer_runs.py with the mutation test fuzz_importers.py).
# Under OFREQ_SANITIZE the address-space limits are off (ASan reserves terabytes of shadow memory).
set(importerSanitized "")
if(OFREQ_SANITIZE)
  set(importerSanitized --sanitized)
endif()
add_test(NAME importerFileAccess
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_file_access.py
          --bin $<TARGET_FILE_DIR:wamitToOFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/fileAccess ${importerSanitized})
set_tests_properties(importerFileAccess PROPERTIES LABELS "badInput;sanitize")

# Mutation fuzzing of each importer: 300 mutants of a seed run (fixed seed), under a 90 s budget each.
foreach(code wamit nemoh aqwa capytaine)
  add_test(NAME importerFuzz.${code}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_importers.py --importer ${code}
            --bin $<TARGET_FILE_DIR:wamitToOFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz.${code}
            --count 300 --seed 11 --budget 90 ${importerSanitized})
  set_tests_properties(importerFuzz.${code} PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 300)
endforeach()

# The starter system/controlDict: written into an empty case (oFreq then solves on the database's grid), never
# over the user's.
add_test(NAME importStarterControlDict
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_starter_control.py
          --wamit $<TARGET_FILE:wamitToOFreq> --aqwa $<TARGET_FILE:aqwaToOFreq> --nemoh $<TARGET_FILE:nemohToOFreq>
          --ofreq $<TARGET_FILE:oFreq> --data ${PROJECT_SOURCE_DIR}/tests/importers
          --work ${CMAKE_CURRENT_BINARY_DIR}/starterControl)

# Every importer's text files: a UTF-8 byte-order mark skipped, LF, CRLF and CR line ends alike, line numbers
# the editor's (each text input of a WAMIT, NEMOH and AQWA run in two variants against the plain import).
add_test(NAME importerLineEnds
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_line_ends.py
          --bin $<TARGET_FILE_DIR:wamitToOFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/lineEnds)
set_tests_properties(importerLineEnds PROPERTIES LABELS "badInput;sanitize")

# The one -case rule (a missing case folder is created, and removed again when the write fails) and the one
# all-or-nothing write of every importer (test_case_rule.py).
add_test(NAME importerCaseRule
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_case_rule.py
          --bin $<TARGET_FILE_DIR:wamitToOFreq> --work ${CMAKE_CURRENT_BINARY_DIR}/caseRule)
