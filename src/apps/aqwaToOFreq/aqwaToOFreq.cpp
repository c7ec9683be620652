// aqwaToOFreq: imports an ANSYS AQWA-LINE listing (.LIS) into an oFreq case: the hydrodynamic database of the
// structure (constant/hydroData/<body>) and its mass properties (constant/bodies), both about its CoG.
#include "importers/ImporterMain.hpp"
#include "importers/aqwa/AqwaImport.hpp"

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
    "  -case DIR   the case directory (created if missing)\n"
    "  -body NAME  the body and database name (default: the listing's file name without extension); also\n"
    "              spelt -bodies '(NAME)'\n"
    "  -symmetry xz\n"
    "              declare the hull symmetric about the plane y = 0: writes `symmetry xz;` into the hydroData,\n"
    "              so that oFreq mirrors headings past the listing's (docs/hydro-data.md)\n"
    "  -help       print this message\n"
    "  -version    print the version\n";

const std::vector<std::string> sharedOptions{"-body", "-bodies"};
const ofreq::import::ImporterSpec spec{"aqwaToOFreq", "ANSYS AQWA-LINE listing -> oFreq case", usage,         "listing",
                                       "listing",     "found no listing, expected FILE.LIS",   sharedOptions, {}};

}  // namespace

int main(int argc, char** argv) {
    return ofreq::import::importerMain(argc, argv, spec,
                                       ofreq::import::withDefaultOptions(ofreq::import::aqwa::importAqwa));
}
