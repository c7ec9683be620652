# The ANSYS AQWA-LINE listing reader, and aqwaToOFreq over it.
ofreq_importer(aqwaToOFreq ofreqAqwa AqwaListing.cpp AqwaConventions.cpp AqwaImport.cpp)
# Outside the unity build (cmake/BuildSpeed.cmake): its own num clashes with AqwaListing.cpp's
# in one translation unit.
set_source_files_properties(AqwaImport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
