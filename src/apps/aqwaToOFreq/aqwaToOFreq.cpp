// aqwaToOFreq: imports an ANSYS AQWA-LINE listing (.LIS) into an oFreq case: the hydrodynamic database of the
// structure (constant/hydroData/<body>) and its mass properties (constant/bodies), both about its CoG.
#include <filesystem>
#include <iostream>
#include <string>

#include "core/Errors.hpp"
#include "core/Names.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/TextFile.hpp"
#include "importers/aqwa/AqwaImport.hpp"
#include "importers/aqwa/AqwaListing.hpp"

namespace {

const char* usage =
    "Usage: aqwaToOFreq [-case DIR] [-body NAME] [-symmetry xz] [-help] [-version] FILE.LIS\n"
    "\n"
    "Reads an ANSYS AQWA-LINE listing of one structure (hydrostatic stiffness, added mass and damping per\n"
    "frequency, total Froude-Krylov + diffraction excitation, mass and inertia, all with respect to the\n"
    "structure's CoG) and writes into the case DIR (default: the current directory):\n"
    "  constant/hydroData/NAME   the database, referencePoint = the CoG, in oFreq's conventions\n"
    "  constant/bodies           body NAME with the listing's mass properties, referencePoint = the CoG\n"
    "Conversions (docs/importers/aqwa.md): phases exp(-i omega t) -> exp(+i omega t) (X = A exp(-i phase)), phase\n"
    "reference from the CoG to the global origin; headings and SI units unchanged.\n"
    "Nothing is written when the listing cannot be read; exit status 1 then.\n"
    "\n"
    "  -case DIR   the case directory (must exist)\n"
    "  -body NAME  the body and database name (default: the listing's file name without extension)\n"
    "  -symmetry xz\n"
    "              declare the hull symmetric about the plane y = 0: writes `symmetry xz;` into the hydroData,\n"
    "              so that oFreq mirrors headings past the listing's (docs/hydro-data.md)\n"
    "  -help       print this message\n"
    "  -version    print the version\n";

int fail(const std::string& message) {
    std::cerr << "aqwaToOFreq: error: " << message << '\n';
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    using namespace ofreq;
    std::string caseDir = ".", body, listing;
    HydroSymmetry symmetry = HydroSymmetry::none;
    import::OptionsGivenOnce once;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        }
        if (a == "-version" || a == "--version") {
            std::cout << "aqwaToOFreq " << OFREQ_VERSION << '\n';
            return 0;
        }
        if ((a == "-case" || a == "-body" || a == "-symmetry") && i + 1 >= argc)
            return fail("found " + a + " without a value, expected " + a +
                        (a == "-case"   ? " DIR"
                         : a == "-body" ? " NAME"
                                        : " xz"));
        if (a == "-case" || a == "-body" || a == "-symmetry") {
            try {
                once.seen(a, argv[i + 1]);
            } catch (const InputError& e) {
                return fail(e.what());
            }
        }
        if (a == "-case") {
            caseDir = argv[++i];
        } else if (a == "-body") {
            body = argv[++i];
        } else if (a == "-symmetry") {
            try {
                symmetry = import::parseSymmetryOption(argv[++i]);
            } catch (const InputError& e) {
                return fail(e.what());
            }
        } else if (!a.empty() && a[0] == '-') {
            return fail("found the unknown option " + a +
                        ", expected -case, -body, -symmetry, -help or -version (aqwaToOFreq -help)");
        } else if (listing.empty()) {
            listing = a;
        } else {
            return fail("found a second listing " + a + ", expected one FILE.LIS");
        }
    }
    if (listing.empty()) return fail("found no listing, expected FILE.LIS (aqwaToOFreq -help)");
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        return fail("found no case directory " + caseDir + ", expected an existing directory (-case DIR)");
    const bool named = !body.empty();
    if (!named) body = fs::path(listing).stem().string();
    try {
        // The one rule for names that become paths (core/Names); the body's is also a keyword of constant/bodies.
        checkKeywordPathName(body, {"", 0, 0, named ? "-body" : ""}, "body");
    } catch (const InputError& e) {
        return fail(e.what() + std::string(named ? "" : " (the listing's file name: give -body NAME)"));
    }
    try {
        std::cout << "aqwaToOFreq " << OFREQ_VERSION << ": ANSYS AQWA-LINE listing -> oFreq case\n"
                  << "case: " << caseDir << "\n\nreading " << listing << '\n';
        const import::TextFile f(listing, listing);
        const import::aqwa::AqwaListing l = import::aqwa::readAqwaListing(f);
        import::aqwa::AqwaImport imp = import::aqwa::importAqwa(l, f, body, fs::path(listing).filename().string());
        for (const std::string& line : imp.log) std::cout << "    " << line << '\n';
        for (const std::string& line : import::declareSymmetry(imp.imported, symmetry))
            std::cout << "    " << line << '\n';
        std::cout << '\n';
        for (const char* rel : {"constant/bodies"})
            if (fs::exists(fs::path(caseDir) / rel, ec)) std::cout << "replacing " << rel << '\n';
        const auto written =
            import::writeImportedCase(caseDir, imp.imported, "Imported by aqwaToOFreq from " + listing);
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
