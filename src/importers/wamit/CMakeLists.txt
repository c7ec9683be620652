# The WAMIT reader: one job per file (see each header), and wamitToOFreq over it.
ofreq_importer(wamitToOFreq ofreqWamit
  Nondimensional.cpp RunConfig.cpp FrequencyColumn.cpp NumericFile.cpp RadiationFile.cpp ExcitationFile.cpp
  HydrostaticFile.cpp ForceControlFile.cpp FrequencyGrid.cpp BodySplit.cpp MassProperties.cpp
  MassMatrixFile.cpp NumberText.cpp OutFile.cpp WamitImport.cpp)
