# The ANSYS AQWA-LINE listing reader, and aqwaToOFreq over it.
ofreq_importer(aqwaToOFreq ofreqAqwa AqwaListing.cpp AqwaConventions.cpp AqwaImport.cpp)
