#pragma once
// wamitToOFreq's command line:
//   wamitToOFreq [-case DIR] PREFIX [-rho R] [-g G] [-ulen L] [-bodies '(a b ...)']
//                [-referencePoint '((x y z) ...)'] [-frc FILE] [-out FILE] [-symmetry xz] [-help] [-version]
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "hydro/Symmetry.hpp"

namespace ofreq::wamit {

class CommandLineError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Options {
    std::string caseDir = ".";
    std::string prefix;                    // PREFIX as given (relative to the current directory)
    std::optional<double> rho, g, ulen;    // unset: the defaults (or RHO of the .frc)
    std::vector<std::string> bodies;       // empty: body1 body2 ...
    std::vector<Vector3> referencePoints;  // empty: (0 0 0) for every body
    std::string frc;                       // empty: no Force Control File
    std::vector<std::string> notes;        // for the log (an old option spelling)
    std::string out;                       // empty: PREFIX.out when it is there
    HydroSymmetry symmetry = HydroSymmetry::none;  // -symmetry xz: written into every hydroData
    bool help = false;
    bool version = false;
};

extern const char* const usage;

// Throws CommandLineError with a message of the form "found X, expected Y".
Options parseCommandLine(const std::vector<std::string>& args);

// '(a b c)' -> names; '((x y z) (x y z))' -> points (also '(x y z)' for one). Exposed for tests.
std::vector<std::string> parseNameList(const std::string& text, const std::string& option);
std::vector<Vector3> parsePointList(const std::string& text, const std::string& option);

}  // namespace ofreq::wamit
