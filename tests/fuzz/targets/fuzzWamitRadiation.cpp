// libFuzzer target: WAMIT's added mass and damping file (PREFIX.1), periods in the first column.
#include "FuzzInput.hpp"
#include "importers/wamit/RadiationFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = ofreq::fuzz::inputFile(data, size, ".1");
    return ofreq::fuzz::expectOnlyInputErrors([&] {
        const ofreq::import::TextFile f(path, "fuzz.1");
        ofreq::import::wamit::readRadiationFile(f, ofreq::import::wamit::FrequencyColumn(1, "fuzz"), 0);
    });
}
