// libFuzzer target: WAMIT's excitation file (PREFIX.3) of a one-body run (6 modes), periods in the first column.
#include "FuzzInput.hpp"
#include "importers/wamit/ExcitationFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = ofreq::fuzz::inputFile(data, size, ".3");
    return ofreq::fuzz::expectOnlyInputErrors([&] {
        const ofreq::import::TextFile f(path, "fuzz.3");
        ofreq::import::wamit::readExcitationFile(f, ofreq::import::wamit::FrequencyColumn(1, "fuzz"), 6, "6 modes");
    });
}
