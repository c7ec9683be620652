# The NEMOH v3 run-directory reader, and nemohToOFreq over it.
ofreq_importer(nemohToOFreq ofreqNemoh
  NemohCal.cpp NemohTec.cpp NemohMatrix.cpp NemohConventions.cpp NemohImport.cpp)
