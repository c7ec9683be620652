# The Capytaine NetCDF reader and its conversion to oFreq's native case files (used by capytaineToOFreq and
# its tests), and capytaineToOFreq over it. Needs the netCDF C library: pkg-config's netcdf, else the header and library found directly;
# ofreqNetcdf carries whichever was found (the tests link it too, to write small datasets).
add_library(ofreqNetcdf INTERFACE)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
endif()
if(TARGET PkgConfig::NETCDF)
  target_link_libraries(ofreqNetcdf INTERFACE PkgConfig::NETCDF)
else()
  find_path(NETCDF_INCLUDE_DIR netcdf.h)
  find_library(NETCDF_LIBRARY netcdf)
  if(NOT NETCDF_INCLUDE_DIR OR NOT NETCDF_LIBRARY)
    message(FATAL_ERROR "capytaineToOFreq needs the netCDF C library (Debian: apt-get install libnetcdf-dev)")
  endif()
  target_include_directories(ofreqNetcdf INTERFACE ${NETCDF_INCLUDE_DIR})
  target_link_libraries(ofreqNetcdf INTERFACE ${NETCDF_LIBRARY})
endif()

ofreq_importer(capytaineToOFreq ofreqCapytaine
  NetcdfHeader.cpp IsolatedRead.cpp NetcdfFile.cpp LabelledArray.cpp BodyLayout.cpp MassMatrixSplit.cpp Conventions.cpp
  CapytaineDataset.cpp CapytaineImport.cpp)
target_link_libraries(ofreqCapytaine PRIVATE ofreqNetcdf)
# Outside the unity build (cmake/BuildSpeed.cmake): its own num clashes with MassMatrixSplit.cpp's
# in one translation unit.
set_source_files_properties(CapytaineImport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
