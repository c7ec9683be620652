// capytaineToOFreq: imports a Capytaine NetCDF dataset into an oFreq case (constant/hydroData/<body> for each
// body, constant/bodies from inertia_matrix). Conversions in docs/importers/capytaine.md.
#include "importers/ImporterMain.hpp"
#include "importers/capytaine/CapytaineImport.hpp"

namespace {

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
    "                         for each body, or give one list '((x y z) ...)' in the dataset's body order.\n"
    "                         Where the dataset has rotation_center, a point given must equal it.\n"
    "  -hydroOnly             write only constant/hydroData (keep the case's own constant/bodies)\n"
    "  -symmetry xz           declare the hull symmetric about the plane y = 0: writes `symmetry xz;` into every\n"
    "                         hydroData, so that oFreq mirrors headings past the dataset's (docs/hydro-data.md)\n"
    "  -help                  print this message\n"
    "  -version               print the version\n";

}  // namespace

int main(int argc, char** argv) {
    using namespace ofreq::import;
    capytaine::CapytaineOptions o;
    const ImporterSpec spec{"capytaineToOFreq",
                            "Capytaine NetCDF dataset -> oFreq case",
                            usage,
                            "file",
                            "file",
                            "found no dataset file, expected capytaineToOFreq [-case DIR] FILE.nc",
                            {"-body", "-bodies", "-referencePoint"},
                            {{"-hydroOnly", "", [&o](const std::string&) { o.hydroOnly = true; }}}};
    return importerMain(argc, argv, spec, [&o](const ImportRequest& r, ofreq::Log& log) {
        return capytaine::importCapytaine(r, o, log);
    });
}
