// nemohToOFreq: imports a NEMOH (v3) run directory into an oFreq case: one hydrodynamic database per body
// (constant/hydroData/<body>, with the cross-body blocks), and from Mechanics/ the bodies' mass properties
// (constant/bodies) and the additional stiffness and damping as reactive user forces (constant/forces).
#include "importers/ImporterMain.hpp"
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
    "  -case DIR              the case directory (created if missing)\n"
    "  -bodies '(a b ...)'    body names, one per body of Nemoh.cal (default: the mesh files' names)\n"
    "  -referencePoint P      the reference point of each body, '((x y z) ...)' ('(x y z)' for one body, or\n"
    "                         'NAME (x y z)' repeated for each body; the\n"
    "                         old spelling -referencePoints is accepted), for bodies without rotational DOFs:\n"
    "                         those with rotations are about Nemoh.cal's rotation centre, which their point\n"
    "                         must then equal\n"
    "  -symmetry xz           declare the hulls symmetric about the plane y = 0: writes `symmetry xz;` into every\n"
    "                         hydroData, so that oFreq mirrors headings past the run's (docs/hydro-data.md)\n"
    "  -help                  print this message\n"
    "  -version               print the version\n";

const std::vector<std::string> sharedOptions{"-bodies", "-body", "-referencePoint"};
const ofreq::import::ImporterSpec spec{"nemohToOFreq", "NEMOH run -> oFreq case",
                                       usage,          "NEMOH_DIR",
                                       "NEMOH run",    "found no NEMOH directory, expected NEMOH_DIR",
                                       sharedOptions,  {}};

}  // namespace

int main(int argc, char** argv) {
    return ofreq::import::importerMain(argc, argv, spec,
                                       ofreq::import::withDefaultOptions(ofreq::import::nemoh::importNemoh));
}
