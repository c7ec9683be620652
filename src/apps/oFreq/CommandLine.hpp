#pragma once
// oFreq's command line (argList style) and the one place its errors are printed.
#include <functional>
#include <optional>
#include <string>

namespace ofreq {

struct Options {
    std::string caseDir = ".";
    unsigned threads = 1;
};

// -case DIR, -threads N, -help, -version. Nothing when the program ends here, with its exit status in `status`:
// 0 after -help or -version, 1 after the message of a bad option or a case directory that is not one.
std::optional<Options> parseOptions(int argc, char** argv, int& status);

// Runs `run` and returns its status; an exception it throws is printed as "oFreq: error: ..." and gives 1.
int reportErrors(const std::function<int()>& run);

}  // namespace ofreq
