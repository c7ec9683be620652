#pragma once
// A NEMOH run directory -> oFreq's native case files: one hydroData database per body (with the cross-body
// added mass, damping and, where nonzero, hydrostatic blocks towards every other body), and, when
// Mechanics/Inertia.dat is present, constant/bodies; Mechanics/Km.dat and Badd.dat become reactive user
// forces (stiffness, damping) listed by their body.
//   NEMOH_DIR/Nemoh.cal
//   NEMOH_DIR/results/RadiationCoefficients.tec, ExcitationForce.tec   (or Results/, as NEMOH v2 wrote)
//   NEMOH_DIR/Mechanics/Kh.dat                                         required
//   NEMOH_DIR/Mechanics/Inertia.dat, Km.dat, Badd.dat                  optional
#include "core/Log.hpp"
#include "importers/ImportRequest.hpp"
#include "importers/ImportedCase.hpp"

namespace ofreq::import::nemoh {

// nemohToOFreq has no options of its own: the run directory is the request's input, -bodies names the bodies
// (default: the mesh files' names, else body1, body2, ...), and -referencePoint gives the points of bodies
// without rotational DOFs (a body with rotations must give Nemoh.cal's rotation centre, if any).
struct NemohOptions {};

// Reads, checks everything against Nemoh.cal, and converts (NemohConventions). Files are named in messages
// from the run directory as the user gave it. Throws InputError naming the file and line.
ImportedCase importNemoh(const ImportRequest& request, const NemohOptions& options, Log& log);

}  // namespace ofreq::import::nemoh
