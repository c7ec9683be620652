# capytaineToOFreq: GoogleTest unit and bad-input tests (they write small NetCDF files with the netCDF C
# library), and the validation against Capytaine's own RAOs on the datasets in data/ (Python, numpy only).
add_executable(capytaineImportTest CapytaineImportTest.cpp)
target_link_libraries(capytaineImportTest PRIVATE ofreqCapytaine ofreqNetcdf GTest::gtest GTest::gtest_main)
target_compile_definitions(capytaineImportTest PRIVATE
  CAPYTAINE_TO_OFREQ="$<TARGET_FILE:capytaineToOFreq>" OFREQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(capytaineImportTest capytaineToOFreq)
gtest_discover_tests(capytaineImportTest TEST_PREFIX "capytaineImportTest." DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS sanitize)  # one label: gtest_discover_tests splits lists

# sphere, barge, two cylinders with a spring and a damper, and the RM3 dataset with its PTO: import, solve with
# oFreq, compare with conj(capytaine.post_pro.rao).
add_test(NAME capytaineValidation
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_capytaine.py --bin $<TARGET_FILE_DIR:oFreq>)

# A DOF-subset dataset (the barge with surge, heave, pitch only): constant/bodies against numpy's split of its
# inertia_matrix, the RAOs against Capytaine's and against the full 6-DOF barge at heading 0.
add_test(NAME capytaineSubsetValidation
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_subset.py --bin $<TARGET_FILE_DIR:oFreq>)

# `symmetry xz` (docs/hydro-data.md): half.nc (0..180 degrees) with -symmetry xz against full.nc (0..330), one
# Capytaine 2.3.1 computation of a hull symmetric about y = 0 (symmetry/README.md); its errors and warnings.
add_test(NAME capytaineSymmetry
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/symmetry/test_symmetry.py --bin $<TARGET_FILE_DIR:oFreq>)
