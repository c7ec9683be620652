# The NEMOH v3 run-directory reader, and nemohToOFreq over it.
ofreq_importer(nemohToOFreq ofreqNemoh
  NemohCal.cpp NemohTec.cpp NemohMatrix.cpp NemohConventions.cpp NemohImport.cpp)
# Outside the unity build (cmake/BuildSpeed.cmake): its own num and vec clash with NemohCal.cpp's
# in one translation unit.
set_source_files_properties(NemohImport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
