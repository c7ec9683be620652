// nemohToOFreq: imports a NEMOH (v3) run directory into an oFreq case: one hydrodynamic database per body
// (constant/hydroData/<body>, with the cross-body blocks), and from Mechanics/ the bodies' mass properties
// (constant/bodies) and the additional stiffness and damping as reactive user forces (constant/forces).
#include <cctype>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/TextFile.hpp"
#include "importers/nemoh/NemohImport.hpp"

namespace {

const char* usage =
    "Usage: nemohToOFreq [-case DIR] [-bodies '(a b ...)'] [-referencePoint '((x y z) ...)'] [-symmetry xz]\n"
    "                    [-help] [-version] NEMOH_DIR\n"
    "\n"
    "Reads a NEMOH run directory: Nemoh.cal, results/RadiationCoefficients.tec, results/ExcitationForce.tec,\n"
    "Mechanics/Kh.dat and, when present, Mechanics/Inertia.dat, Km.dat and Badd.dat. Writes into the case DIR\n"
    "(default: the current directory):\n"
    "  constant/hydroData/<body>  one database per body of Nemoh.cal, about its rotation centre, with the\n"
    "                             cross-body blocks towards the other bodies\n"
    "  constant/bodies            with Inertia.dat: the bodies' mass properties (about the same point)\n"
    "  constant/forces            Km.dat -> reactive force <body>Km (order 0), Badd.dat -> <body>Badd (order 1)\n"
    "Conversions (docs/importers/nemoh.md): exp(-i omega t) -> exp(+i omega t) (F = |F| exp(-i angle)), the\n"
    "incident wave's phase from (XEFF, YEFF) to the origin, the frequency column (rad/s, Hz or s) to rad/s.\n"
    "Nothing is written when an input cannot be read; exit status 1 then.\n"
    "\n"
    "  -case DIR              the case directory (must exist)\n"
    "  -bodies '(a b ...)'    body names, one per body of Nemoh.cal (default: the mesh files' names)\n"
    "  -referencePoint P      the reference point of each body, '((x y z) ...)' ('(x y z)' for one body; the\n"
    "                         old spelling -referencePoints is accepted), for bodies without rotational DOFs:\n"
    "                         those with rotations are about Nemoh.cal's rotation centre, which their point\n"
    "                         must then equal\n"
    "  -symmetry xz           declare the hulls symmetric about the plane y = 0: writes `symmetry xz;` into every\n"
    "                         hydroData, so that oFreq mirrors headings past the run's (docs/hydro-data.md)\n"
    "  -help                  print this message\n"
    "  -version               print the version\n";

int fail(const std::string& message) {
    std::cerr << "nemohToOFreq: error: " << message << '\n';
    return 1;
}

// The words or numbers of a list option such as '(a b)' or '((0 0 -1) (0 0 -2))'.
std::vector<std::string> listItems(const std::string& s) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c)) || c == ',') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    using namespace ofreq;
    std::string caseDir = ".", nemohDir;
    import::nemoh::NemohOptions options;
    HydroSymmetry symmetry = HydroSymmetry::none;
    import::OptionsGivenOnce once;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        }
        if (a == "-version" || a == "--version") {
            std::cout << "nemohToOFreq " << OFREQ_VERSION << '\n';
            return 0;
        }
        const bool points = a == "-referencePoints" || a == "-referencePoint";
        if ((a == "-case" || a == "-bodies" || a == "-symmetry" || points) && i + 1 >= argc)
            return fail("found " + a + " without a value, expected " + a +
                        (a == "-case"       ? " DIR"
                         : a == "-bodies"   ? " '(a b ...)'"
                         : a == "-symmetry" ? " xz"
                                            : " '((x y z) ...)'"));
        if (a == "-case" || a == "-bodies" || a == "-symmetry" || points) {
            try {
                once.seen(points ? "-referencePoint" : a, argv[i + 1], points ? a : "");
            } catch (const InputError& e) {
                return fail(e.what());
            }
        }
        if (a == "-case") {
            caseDir = argv[++i];
        } else if (a == "-bodies") {
            options.bodyNames = listItems(argv[++i]);
            if (options.bodyNames.empty()) return fail("found -bodies with no names, expected -bodies '(a b ...)'");
        } else if (points) {
            if (a == "-referencePoints")
                std::cout << "note: -referencePoints is spelt -referencePoint now (one spelling in every importer); "
                             "the old spelling still works\n";
            const std::vector<std::string> items = listItems(argv[++i]);
            if (items.empty() || items.size() % 3 != 0)
                return fail("found " + std::to_string(items.size()) + " numbers in " + a +
                            ", expected x y z per body: '((x y z) ...)' or '(x y z)'");
            for (std::size_t k = 0; k < items.size(); k += 3) {
                Vector3 p;
                for (int c = 0; c < 3; ++c) {
                    double v = 0;
                    if (!import::parseNumber(items[k + c], v) || !std::isfinite(v))
                        return fail("found '" + items[k + c] + "' in " + a + ", expected a finite number");
                    p[c] = v;
                }
                options.referencePoints.push_back(p);
            }
        } else if (a == "-symmetry") {
            try {
                symmetry = import::parseSymmetryOption(argv[++i]);
            } catch (const InputError& e) {
                return fail(e.what());
            }
        } else if (!a.empty() && a[0] == '-') {
            return fail(
                "found the unknown option " + a +
                ", expected -case, -bodies, -referencePoint, -symmetry, -help or -version (nemohToOFreq -help)");
        } else if (nemohDir.empty()) {
            nemohDir = a;
        } else {
            return fail("found a second NEMOH directory " + a + ", expected one NEMOH_DIR");
        }
    }
    if (nemohDir.empty()) return fail("found no NEMOH directory, expected NEMOH_DIR (nemohToOFreq -help)");
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        return fail("found no case directory " + caseDir + ", expected an existing directory (-case DIR)");
    if (!fs::is_directory(nemohDir, ec))
        return fail("found no directory " + nemohDir + ", expected a NEMOH run directory holding Nemoh.cal");
    try {
        std::cout << "nemohToOFreq " << OFREQ_VERSION << ": NEMOH run -> oFreq case\n"
                  << "case: " << caseDir << "\n\nreading " << nemohDir << '\n';
        import::nemoh::NemohImport imp = import::nemoh::importNemoh(nemohDir, nemohDir, options);
        for (const std::string& line : imp.log) std::cout << "    " << line << '\n';
        for (const std::string& line : import::declareSymmetry(imp.imported, symmetry))
            std::cout << "    " << line << '\n';
        std::cout << '\n';
        if (!imp.imported.bodies.empty() && fs::exists(fs::path(caseDir) / "constant/bodies", ec))
            std::cout << "replacing constant/bodies\n";
        if (!imp.imported.forces.empty() && fs::exists(fs::path(caseDir) / "constant/forces", ec))
            std::cout << "replacing constant/forces\n";
        const auto written =
            import::writeImportedCase(caseDir, imp.imported, "Imported by nemohToOFreq from " + nemohDir);
        for (const std::string& w : written) std::cout << "wrote " << w << '\n';
        std::cout << import::controlDictLogLine(written) << '\n';
        std::cout << "End\n";
        return 0;
    } catch (const InputError& e) {
        return fail(e.what());
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}
