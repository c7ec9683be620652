// wamitToOFreq: converts a WAMIT run's numeric output into oFreq's constant/hydroData (and, with -frc, into
// constant/bodies and constant/forces). A thin main over src/importers/wamit and importerMain.
#include "importers/ImporterMain.hpp"
#include "importers/wamit/WamitImport.hpp"

namespace {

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
    "  -case DIR                  the case directory (default: the current directory; created if missing)\n"
    "  -rho R                     water density, kg/m^3 (default: RHO of the -frc file, else the density the .out\n"
    "                             prints, else 1025)\n"
    "  -g G                       gravity, m/s^2 (default: the .out's, else 9.80665, WAMIT's)\n"
    "  -ulen L                    WAMIT's length scale ULEN, m (default: the .out's, else 1)\n"
    "  -bodies '(a b ...)'        the bodies' names, in WAMIT's body order (default body1 body2 ...); -body NAME\n"
    "                             for one body\n"
    "  -referencePoint '((x y z) ...)' or -referencePoint 'NAME (x y z)', repeated for each body\n"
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

}  // namespace

int main(int argc, char** argv) {
    using namespace ofreq::import;
    wamit::WamitOptions o;
    const auto ulen = [&o](const std::string& v) { o.ulen = parsePositiveOption("-ulen", v); };
    const ImporterSpec spec{"wamitToOFreq",
                            "WAMIT numeric output to oFreq hydroData",
                            usage,
                            "PREFIX",
                            "prefix",
                            "found no PREFIX, expected the WAMIT run's file prefix (PREFIX.1, ...)",
                            {"-rho", "-g", "-bodies", "-body", "-referencePoint"},
                            {{"-ulen", "L", ulen},
                             {"-frc", "FILE", [&o](const std::string& v) { o.frc = v; }},
                             {"-out", "FILE", [&o](const std::string& v) { o.out = v; }}}};
    return importerMain(argc, argv, spec,
                        [&o](const ImportRequest& r, ofreq::Log& log) { return wamit::importWamit(r, o, log); });
}
