#pragma once
// Nemoh.cal, the input file of a NEMOH run (v3 layout, also v2's: see docs/importers/nemoh.md), read by line
// position as NEMOH's own list-directed reads do; text after '!' on a line is a comment.
//   --- Environment ---        rho; g; depth (0: infinite); XEFF YEFF (wave measurement point)
//   --- Description of floating bodies ---   number of bodies, then per body:
//   --- Body i ---             mesh file; points panels; N motions + N lines "type nx ny nz x y z";
//                              N generalised forces + N such lines; N additional lines + those lines
//   --- Load cases to be solved ---          [freq type] Nw wmin wmax; Nbeta betamin betamax (degrees)
// A mode line "1 nx ny nz . . ." is a translation along n, "2 nx ny nz x y z" a rotation about the axis n through
// (x, y, z). oFreq's DOFs are the coordinate axes: n must be one of them.
#include <optional>
#include <string>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import::nemoh {

struct NemohMode {
    Dof dof = Dof::surge;
    Vector3 point = Vector3::Zero();  // on the rotation axis (rotations only)
    int line = 0;                     // in Nemoh.cal, from 1
};

struct NemohBody {
    std::string meshFile;                   // as written in Nemoh.cal
    std::vector<Dof> dofs;                  // the motions, in Nemoh.cal's order (= the generalised forces)
    std::optional<Vector3> rotationCentre;  // the point of its rotational modes; none without rotations
    int line = 0;                           // of the mesh file line
};

struct NemohCal {
    double rho = 0, g = 0;
    double depth = 0;           // m; 0 means infinite depth in NEMOH
    double xEff = 0, yEff = 0;  // m, where the incident wave has zero phase
    std::vector<NemohBody> bodies;
    int nDirections = 0;
    double directionMin = 0, directionMax = 0;  // degrees
    int directionsLine = 0;

    // Nbeta directions betamin + (betamax - betamin) k / (Nbeta - 1), in degrees, in Nemoh.cal's order.
    std::vector<double> directions() const;
    std::size_t totalDofs() const;
};

// Throws InputError naming the line for a field that is not what the layout expects there, a mode that is not
// along a coordinate axis, rotations of one body about different points, generalised forces that differ from
// the body's motions, or a DOF listed twice.
NemohCal readNemohCal(const TextFile& f);

}  // namespace ofreq::import::nemoh
