#include "importers/wamit/CommandLine.hpp"

#include <cctype>
#include <cmath>

#include "core/Errors.hpp"
#include "core/Names.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::wamit {

const char* const usage =
    "Usage: wamitToOFreq [-case DIR] PREFIX [-rho R] [-g G] [-ulen L] [-bodies '(a b ...)']\n"
    "                    [-referencePoint '((x y z) ...)'] [-frc FILE] [-out FILE] [-symmetry xz] [-help]\n"
    "                    [-version]\n"
    "\n"
    "Converts WAMIT's non-dimensional numeric output PREFIX.1 (added mass, damping), PREFIX.3 (or PREFIX.2:\n"
    "excitation) and PREFIX.hst (hydrostatic and gravitational restoring) into constant/hydroData/<body>, one\n"
    "database per body of a multi-body run (NBODY bodies, 6 NBODY modes), with the cross-body blocks. PREFIX is a\n"
    "path from the current directory (wamit/rm3 reads wamit/rm3.1, ...). PREFIX.cfg and config.wam, where\n"
    "present, say whether the first column holds periods or frequencies (IPEROUT, IPERIO; default periods).\n"
    "Nothing is written unless every file reads without error. Details: docs/importers/wamit.md.\n"
    "\n"
    "  -case DIR                  the case directory (default: the current directory)\n"
    "  -rho R                     water density, kg/m^3 (default: RHO of the -frc file, else the density the .out\n"
    "                             prints, else 1025)\n"
    "  -g G                       gravity, m/s^2 (default: the .out's, else 9.80665, WAMIT's)\n"
    "  -ulen L                    WAMIT's length scale ULEN, m (default: the .out's, else 1)\n"
    "  -bodies '(a b ...)'        the bodies' names, in WAMIT's body order (default body1 body2 ...)\n"
    "  -referencePoint '((x y z) ...)'\n"
    "                             each body's XBODY origin in global coordinates, m: the point its modes are\n"
    "                             about (default: XBODY of the .out, else (0 0 0) for every body). The old\n"
    "                             spelling -referencePoints is accepted\n"
    "  -frc FILE                  a Force Control File in alternative form 2 (IALTFRC=2): also writes\n"
    "                             constant/bodies (from EXMASS) and constant/forces (EXDAMP, EXSTIF); in form 1,\n"
    "                             with the mass matrix of the .mmx file WAMIT wrote beside it, or without it\n"
    "                             the mass rho VOLX from the .out\n"
    "  -out FILE                  WAMIT's run log (default PREFIX.out, read when it is there): g, ULEN, water\n"
    "                             depth, density, XBODY and the displaced volumes; an option that contradicts\n"
    "                             it is a warning\n"
    "  -symmetry xz               declare the hulls symmetric about the plane y = 0: writes `symmetry xz;` into\n"
    "                             every hydroData, so that oFreq mirrors headings past the run's (docs/hydro-data.md)\n"
    "  -help                      print this message\n"
    "  -version                   print the version\n";

namespace {

double positive(const std::string& option, const std::string& text) {
    double v = 0;
    if (!import::parseNumber(text, v) || !std::isfinite(v) || !(v > 0))
        throw CommandLineError(option + ": found '" + text + "', expected a positive number");
    return v;
}

// Splits '( ... )' style text into tokens: '(' ')' and words.
std::vector<std::string> listTokens(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
            if (!cur.empty()) out.push_back(cur), cur.clear();
            if (c == '(' || c == ')') out.emplace_back(1, c);
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

}  // namespace

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
    std::vector<std::string> t = listTokens(text);
    if (!t.empty() && t.front() == "(") {
        if (t.back() != ")") throw CommandLineError(option + ": found '" + text + "', expected a list '(a b ...)'");
        t = std::vector<std::string>(t.begin() + 1, t.end() - 1);
    }
    if (t.empty()) throw CommandLineError(option + ": found an empty list, expected at least one name");
    for (std::size_t i = 0; i < t.size(); ++i) {
        // The one name rule of every importer (core/Names): a body name becomes constant/hydroData/<name> and a
        // keyword of constant/bodies.
        try {
            checkKeywordPathName(t[i], {"", 0, 0, option}, "body");
        } catch (const InputError& e) {
            throw CommandLineError(option + ": " + e.message());
        }
        for (std::size_t j = 0; j < i; ++j)
            if (t[j] == t[i]) throw CommandLineError(option + ": found " + t[i] + " twice, expected distinct names");
    }
    return t;
}

std::vector<Vector3> parsePointList(const std::string& text, const std::string& option) {
    const std::vector<std::string> t = listTokens(text);
    const auto bad = [&](const std::string& found) {
        return CommandLineError(option + ": found " + found + ", expected a list of points '((x y z) (x y z) ...)'");
    };
    std::size_t k = 0;
    const auto point = [&]() {
        if (k >= t.size() || t[k] != "(") throw bad(k < t.size() ? "'" + t[k] + "'" : "the end");
        ++k;
        Vector3 p;
        for (int c = 0; c < 3; ++c) {
            double v = 0;
            if (k >= t.size() || !import::parseNumber(t[k], v) || !std::isfinite(v))
                throw bad(k < t.size() ? "'" + t[k] + "'" : "the end");
            p(c) = v;
            ++k;
        }
        if (k >= t.size() || t[k] != ")") throw bad(k < t.size() ? "'" + t[k] + "'" : "the end");
        ++k;
        return p;
    };
    std::vector<Vector3> out;
    if (t.size() == 5) {  // one point: (x y z)
        out.push_back(point());
        return out;
    }
    if (t.size() < 2 || t.front() != "(" || t.back() != ")") throw bad("'" + text + "'");
    k = 1;
    while (k + 1 < t.size()) out.push_back(point());
    if (out.empty()) throw bad("an empty list");
    return out;
}

Options parseCommandLine(const std::vector<std::string>& args) {
    Options o;
    import::OptionsGivenOnce once;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            o.help = true;
            return o;
        }
        if (a == "-version" || a == "--version") {
            o.version = true;
            return o;
        }
        const auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw CommandLineError(a + ": found nothing after it, expected its value");
            const bool point = a == "-referencePoint" || a == "-referencePoints";
            once.seen(point ? "-referencePoint" : a, args[i + 1], point ? a : "");
            return args[++i];
        };
        if (a == "-case")
            o.caseDir = value();
        else if (a == "-rho")
            o.rho = positive(a, value());
        else if (a == "-g")
            o.g = positive(a, value());
        else if (a == "-ulen")
            o.ulen = positive(a, value());
        else if (a == "-bodies")
            o.bodies = parseNameList(value(), a);
        else if (a == "-referencePoint" || a == "-referencePoints") {
            if (a == "-referencePoints")
                o.notes.push_back(
                    "-referencePoints is spelt -referencePoint now (one spelling in every importer); the old spelling "
                    "still works");
            o.referencePoints = parsePointList(value(), "-referencePoint");
        } else if (a == "-frc")
            o.frc = value();
        else if (a == "-out")
            o.out = value();
        else if (a == "-symmetry")
            o.symmetry = import::parseSymmetryOption(value());
        else if (!a.empty() && a[0] == '-' && a.size() > 1)
            throw CommandLineError("found the option " + a +
                                   ", expected one of -case -rho -g -ulen -bodies "
                                   "-referencePoint -frc -out -symmetry -help -version");
        else if (!o.prefix.empty())
            throw CommandLineError("found a second PREFIX '" + a + "' after '" + o.prefix + "', expected one");
        else
            o.prefix = a;
    }
    if (o.prefix.empty())
        throw CommandLineError("found no PREFIX, expected the WAMIT run's file prefix (PREFIX.1, ...)");
    if (!o.bodies.empty() && !o.referencePoints.empty() && o.bodies.size() != o.referencePoints.size())
        throw CommandLineError("-referencePoint: found " + std::to_string(o.referencePoints.size()) +
                               " points, expected one per body of -bodies (" + std::to_string(o.bodies.size()) + ")");
    return o;
}

}  // namespace ofreq::wamit
