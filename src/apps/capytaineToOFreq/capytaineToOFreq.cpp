// capytaineToOFreq: imports a Capytaine NetCDF dataset into an oFreq case (constant/hydroData/<body> for each
// body, constant/bodies from inertia_matrix). Conversions in docs/importers/capytaine.md.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/capytaine/CapytaineDataset.hpp"
#include "importers/capytaine/CapytaineImport.hpp"
#include "importers/capytaine/NetcdfFile.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ofreq::import::capytaine;

const char* usage =
    "Usage: capytaineToOFreq [-case DIR] FILE.nc [-body NAME | -bodies '(a b ...)']\n"
    "                        [-referencePoint '[NAME] (x y z)']... [-hydroOnly] [-symmetry xz] [-help]\n"
    "                        [-version]\n"
    "\n"
    "Imports a Capytaine NetCDF dataset (Capytaine 2.x or 3.x, complex values split into a complex dimension)\n"
    "into the oFreq case DIR (default: the current directory). Writes constant/hydroData/<body> for each body,\n"
    "with the cross-body blocks of a multi-body dataset (DOF names body__Dof), and constant/bodies from the\n"
    "dataset's inertia_matrix. Converts Capytaine's exp(-i omega t) to oFreq's exp(+i omega t) (the excitation\n"
    "is conjugated), wave directions from radians to degrees, and sorts the frequencies. Nothing is written when\n"
    "anything is wrong; exit status 1 then.\n"
    "\n"
    "  -case DIR              the case directory (created if missing)\n"
    "  -body NAME             the body's name in a single-body dataset (default: the file's stem)\n"
    "  -bodies '(a b ...)'    names for the bodies of a multi-body dataset, in the dataset's order\n"
    "                         (default: the names in its DOF names)\n"
    "  -referencePoint '[NAME] (x y z)'\n"
    "                         the point (m) the dataset's rotations and moments are about, for each body, when\n"
    "                         the dataset has no rotation_center (Capytaine 2.x); NAME may be the dataset's or\n"
    "                         the case's name of the body, and may be left out for a single body. Repeat it\n"
    "                         for each body. Where the dataset has rotation_center, a point given must equal it.\n"
    "  -hydroOnly             write only constant/hydroData (keep the case's own constant/bodies)\n"
    "  -symmetry xz           declare the hull symmetric about the plane y = 0: writes `symmetry xz;` into every\n"
    "                         hydroData, so that oFreq mirrors headings past the dataset's (docs/hydro-data.md)\n"
    "  -help                  print this message\n"
    "  -version               print the version\n";

[[noreturn]] void usageError(const std::string& message) {
    throw ofreq::InputError({"", 0, 0, ""}, message + " (capytaineToOFreq -help lists the options)");
}

// The words and numbers of an option value such as "(a b c)" or "float (0 0 -0.72)": parentheses are separators.
std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::string w;
    for (char c : text) {
        if (c == '(' || c == ')' || c == ' ' || c == '\t' || c == '\n') {
            if (!w.empty()) out.push_back(w);
            w.clear();
        } else {
            w += c;
        }
    }
    if (!w.empty()) out.push_back(w);
    return out;
}

bool number(const std::string& s, double& x) {
    const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(b, s.data() + s.size(), x);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(x);
}

std::pair<std::string, ofreq::Vector3> referencePoint(const std::string& text) {
    std::vector<std::string> w = words(text);
    std::string name;
    double x = 0;
    if (!w.empty() && !number(w[0], x)) {
        name = w[0];
        w.erase(w.begin());
    }
    ofreq::Vector3 p;
    if (w.size() != 3 || !number(w[0], p.x()) || !number(w[1], p.y()) || !number(w[2], p.z()))
        throw ofreq::InputError({"", 0, 0, "-referencePoint"}, "found '" + text + "', expected '[NAME] (x y z)' in m");
    return {name, p};
}

int run(const std::string& caseDir, const std::string& file, const ImportOptions& options,
        ofreq::HydroSymmetry symmetry) {
    std::cout << "capytaineToOFreq " << OFREQ_VERSION << ": Capytaine NetCDF dataset -> oFreq case\n"
              << "case: " << caseDir << "\nfile: " << file << "\n\n";
    std::error_code ec;
    if (fs::exists(caseDir, ec) && !fs::is_directory(caseDir, ec))
        throw ofreq::InputError({"", 0, 0, "-case"}, "found the file " + caseDir + ", expected a case directory");
    const CapytaineDataset ds = readCapytaineDataset(file, file);
    ImportResult r = convertCapytaineDataset(ds, options);
    for (const std::string& line : r.log) std::cout << line << '\n';
    for (const std::string& line : ofreq::import::declareSymmetry(r.imported, symmetry)) std::cout << line << '\n';
    std::string read, ignored;
    for (const std::string& v : ds.read) read += (read.empty() ? "" : " ") + v;
    for (const std::string& v : ds.ignored) ignored += (ignored.empty() ? "" : " ") + v;
    std::cout << "variables read: " << read << "\nvariables not used: " << (ignored.empty() ? "none" : ignored)
              << "\n\n";

    const bool created = !fs::exists(caseDir, ec);
    const bool replacesBodies = !r.imported.bodies.empty() && fs::exists(fs::path(caseDir) / "constant/bodies", ec);
    const std::vector<std::string> written =
        ofreq::import::writeImportedCase(caseDir, r.imported, "Written by capytaineToOFreq from " + file);
    if (created) std::cout << "created the case directory " << caseDir << '\n';
    for (const std::string& w : written)
        std::cout << "wrote " << w << (w == "constant/bodies" && replacesBodies ? " (replacing the previous one)" : "")
                  << '\n';
    std::cout << ofreq::import::controlDictLogLine(written) << '\n';
    std::cout << "End\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string caseDir = ".";
    std::string file;
    ImportOptions options;
    ofreq::HydroSymmetry symmetry = ofreq::HydroSymmetry::none;
    ofreq::import::OptionsGivenOnce once;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) usageError(a + " needs a value");
                // -referencePoint is given once per body (the same body twice is convertCapytaineDataset's error).
                if (a != "-referencePoint") once.seen(a, argv[i + 1]);
                return argv[++i];
            };
            if (a == "-help" || a == "--help" || a == "-h") {
                std::cout << usage;
                return 0;
            } else if (a == "-version" || a == "--version") {
                std::cout << "capytaineToOFreq " << OFREQ_VERSION << '\n';
                return 0;
            } else if (a == "-case") {
                caseDir = value();
            } else if (a == "-body") {
                options.body = value();
            } else if (a == "-bodies") {
                options.bodies = words(value());
                if (options.bodies.empty()) usageError("-bodies needs at least one name, as '(a b ...)'");
            } else if (a == "-referencePoint") {
                options.referencePoints.push_back(referencePoint(value()));
            } else if (a == "-symmetry") {
                symmetry = ofreq::import::parseSymmetryOption(value());
            } else if (a == "-hydroOnly") {
                once.seen(a, "");
                options.hydroOnly = true;
            } else if (!a.empty() && a[0] == '-') {
                usageError("unknown option " + a);
            } else if (!file.empty()) {
                usageError("found a second file " + a + ", expected one Capytaine dataset");
            } else {
                file = a;
            }
        }
        if (file.empty()) usageError("found no dataset file, expected capytaineToOFreq [-case DIR] FILE.nc");
        options.defaultName = fs::path(file).stem().string();
        return run(caseDir, file, options, symmetry);
    } catch (const ofreq::InputError& e) {
        std::cerr << "capytaineToOFreq: error: " << e.what() << '\n';
    } catch (const std::bad_alloc&) {
        std::cerr << "capytaineToOFreq: error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "capytaineToOFreq: error: " << e.what() << '\n';
    }
    return 1;
}
