// wamitToOFreq: converts a WAMIT run's numeric output into oFreq's constant/hydroData (and, with -frc, into
// constant/bodies and constant/forces). A thin main over src/importers/wamit.
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/wamit/WamitImport.hpp"

int main(int argc, char** argv) {
    using namespace ofreq;
    const char* const self = "wamitToOFreq";
    try {
        const wamit::Options o = wamit::parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            std::cout << wamit::usage;
            return 0;
        }
        if (o.version) {
            std::cout << self << " " << OFREQ_VERSION << '\n';
            return 0;
        }
        std::error_code ec;
        if (!std::filesystem::is_directory(o.caseDir, ec)) {
            std::cerr << self << ": error: found no directory " << o.caseDir
                      << ", expected the case directory (-case DIR)\n";
            return 1;
        }
        std::cout << self << " " << OFREQ_VERSION << ": WAMIT numeric output to oFreq hydroData\n"
                  << "case: " << o.caseDir << "\nprefix: " << o.prefix << "\n\n";
        wamit::ImportResult r = wamit::importWamit(o, std::cout);
        for (const std::string& line : import::declareSymmetry(r.imported, o.symmetry)) std::cout << line << '\n';
        const std::vector<std::string> written = import::writeImportedCase(o.caseDir, r.imported, r.header);
        std::cout << '\n';
        for (const std::string& f : written) std::cout << "wrote " << f << '\n';
        if (!r.warnings.empty())
            std::cout << r.warnings.size() << (r.warnings.size() == 1 ? " warning" : " warnings") << '\n';
        std::cout << import::controlDictLogLine(written) << '\n';
        std::cout << "End\n";
        return 0;
    } catch (const wamit::CommandLineError& e) {
        std::cerr << self << ": error: " << e.what() << " (" << self << " -help lists the options)\n";
    } catch (const InputError& e) {
        std::cerr << self << ": error: " << e.what() << '\n';
    } catch (const std::bad_alloc&) {
        std::cerr << self << ": error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << self << ": error: " << e.what() << '\n';
    }
    return 1;
}
