#pragma once
// The hydrodynamic database of one body (constant/hydroData/<name>, layout in docs/hydro-data.md).
#include <string>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"
#include "dictionary/Dictionary.hpp"
#include "hydro/Symmetry.hpp"

namespace ofreq {

// Coupling of this database's modes to another database's modes.
struct HydroCrossBlock {
    std::string otherName;           // the other database (constant/hydroData/<otherName>)
    std::vector<MatrixX> addedMass;  // Nf matrices N x Nother, order 2
    std::vector<MatrixX> damping;    // Nf matrices N x Nother, order 1
    MatrixX stiffness;               // N x Nother, order 0, or empty
    MatrixX addedMassZero;           // N x Nother at omega = 0, or empty (present when the database's is)
    MatrixX addedMassInfinite;       // N x Nother as omega -> infinity, or empty
    SourceLocation where;            // the crossBody/<otherName> entry, for messages
};

struct HydroDatabase {
    std::string name;
    std::string file;       // relative to the case
    std::vector<Dof> dofs;  // N modes, the order of every array's rows and columns
    Vector3 referencePoint = Vector3::Zero();
    std::vector<double> frequencies;               // Nf, rad/s, strictly increasing
    std::vector<double> directions;                // Nd, degrees, strictly increasing
    MatrixX hydrostaticStiffness;                  // N x N: N/m, N, N m
    std::vector<MatrixX> addedMass;                // Nf x (N x N): kg, kg m, kg m^2
    std::vector<MatrixX> damping;                  // Nf x (N x N): N s/m, N s, N m s
    MatrixX addedMassZero;                         // N x N, A(0), or empty: extends the added mass down to omega = 0
    MatrixX addedMassInfinite;                     // N x N, A(infinity), or empty: kept, not interpolated towards
    std::vector<MatrixXc> excitation;              // Nd x (N x Nf): N/m, N m/m, per unit wave amplitude
    HydroSymmetry symmetry = HydroSymmetry::none;  // `symmetry xz;`: headings past the directions by mirroring
    std::vector<HydroCrossBlock> crossBody;
    std::vector<std::string> metadata;  // "key value" lines of the optional metadata dictionary
    SourceLocation frequenciesAt, directionsAt, referencePointAt, symmetryAt;
};

// Reads and checks one database: shapes, finiteness, strictly increasing grids, known DOF names, a symmetry
// about y = 0 only for a reference point on it.
HydroDatabase readHydroDatabase(const dict::Dictionary& d, const std::string& name);

// The shape of every cross-body block is checked once all databases are read (it needs the other's N).
void checkCrossBlockShapes(const HydroDatabase& owner, const HydroDatabase& other, const HydroCrossBlock& block);

}  // namespace ofreq
