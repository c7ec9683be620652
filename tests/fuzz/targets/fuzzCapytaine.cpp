// libFuzzer target: a Capytaine NetCDF dataset opened as capytaineToOFreq opens it: the header checks in this
// process (NetcdfHeader.hpp), the netCDF library's reading in an isolated child, then the dataset's checks.
#include "FuzzInput.hpp"
#include "importers/capytaine/CapytaineDataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = ofreq::fuzz::inputFile(data, size, ".nc");
    return ofreq::fuzz::expectOnlyInputErrors([&] { ofreq::import::capytaine::readCapytaineDataset(path, "fuzz.nc"); });
}
