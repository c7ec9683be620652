// libFuzzer target: WAMIT's hydrostatic restoring file (PREFIX.hst) of a one-body run (6 modes).
#include "FuzzInput.hpp"
#include "importers/wamit/HydrostaticFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = ofreq::fuzz::inputFile(data, size, ".hst");
    return ofreq::fuzz::expectOnlyInputErrors([&] {
        const ofreq::import::TextFile f(path, "fuzz.hst");
        ofreq::import::wamit::readHydrostaticFile(f, 6, "6 modes");
    });
}
