# The WAMIT reader: one job per file (see each header), and wamitToOFreq over it.
ofreq_importer(wamitToOFreq ofreqWamit
  Nondimensional.cpp RunConfig.cpp FrequencyColumn.cpp NumericFile.cpp RadiationFile.cpp ExcitationFile.cpp
  HydrostaticFile.cpp ForceControlFile.cpp FrequencyGrid.cpp BodySplit.cpp MassProperties.cpp
  MassMatrixFile.cpp NumberText.cpp OutFile.cpp WamitImport.cpp)
# Outside the unity build (cmake/BuildSpeed.cmake): their own num and vec clash with BodySplit.cpp's
# in one translation unit.
set_source_files_properties(MassProperties.cpp WamitImport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
