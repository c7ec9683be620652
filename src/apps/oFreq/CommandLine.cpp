#include "apps/oFreq/CommandLine.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>

#include "core/Errors.hpp"
#include "solver/FrequencySweep.hpp"

namespace ofreq {

namespace {

const char* usage =
    "Usage: oFreq [-case DIR] [-threads N] [-help] [-version]\n"
    "\n"
    "Solves the frequency-domain equations of motion of the case in DIR (default: the current directory):\n"
    "reads system/controlDict, constant/bodies, constant/forces and constant/hydroData/*, and writes one folder\n"
    "per wave frequency (rad/s) with the responses listed in controlDict's outputs, plus\n"
    "postProcessing/<quantity>/<body>.dat. Time dependence exp(+i omega t). Exit status 0 on success, 1 on bad\n"
    "input or a singular system (nothing is written then).\n"
    "\n"
    "  -case DIR   the case directory\n"
    "  -threads N  solve the frequencies on N threads (default: the machine's cores); the results do not depend on N\n"
    "  -help       print this message\n"
    "  -version    print the version\n";

// The value of -threads, or nothing after its message.
std::optional<unsigned> threadCount(const std::string& v) {
    unsigned n = 0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
    if (r.ec == std::errc() && r.ptr == v.data() + v.size() && n >= 1 && n <= 1024) return n;
    std::cerr << "oFreq: error: found -threads " << v << ", expected a whole number from 1 to 1024\n";
    return std::nullopt;
}

}  // namespace

std::optional<Options> parseOptions(int argc, char** argv, int& status) {
    Options o;
    o.threads = defaultThreads();
    status = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h" || a == "-version" || a == "--version") {
            if (a == "-version" || a == "--version")
                std::cout << "oFreq " << OFREQ_VERSION << '\n';
            else
                std::cout << usage;
            status = 0;
            return std::nullopt;
        }
        if (a == "-case" && i + 1 < argc) {
            o.caseDir = argv[++i];
            continue;
        }
        if (a == "-threads" && i + 1 < argc) {
            const std::optional<unsigned> n = threadCount(argv[++i]);
            if (!n) return std::nullopt;
            o.threads = *n;
            continue;
        }
        std::cerr << "oFreq: error: "
                  << (a == "-case"      ? "-case needs a directory"
                      : a == "-threads" ? "-threads needs a number"
                                        : "unknown option " + a)
                  << " (oFreq -help lists the options)\n";
        return std::nullopt;
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(o.caseDir, ec)) {
        std::cerr << "oFreq: error: found no case directory " << o.caseDir
                  << ", expected a directory holding system/ and constant/\n";
        return std::nullopt;
    }
    return o;
}

int reportErrors(const std::function<int()>& run) {
    try {
        return run();
    } catch (const std::bad_alloc&) {
        std::cerr << "oFreq: error: out of memory\n";
    } catch (const std::exception& e) {  // InputError, SolveError, a failed write
        std::cerr << "oFreq: error: " << e.what() << '\n';
    }
    return 1;
}

}  // namespace ofreq
