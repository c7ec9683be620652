#pragma once
// Seed section 3: the hydrodynamic matrices of one body at one frequency, taken from its database.
#include <vector>

#include "hydro/HydroDatabase.hpp"
#include "hydro/Interpolation.hpp"
#include "hydro/Symmetry.hpp"

namespace ofreq {

// Rows and columns picked from the database by the body's DOFs (index[i] = database row of body DOF i).
struct HydroMatrices {
    MatrixX stiffness;    // eq. 3.2, order 0
    MatrixX damping;      // eq. 3.3, order 1
    MatrixX addedMass;    // eq. 3.4, order 2
    MatrixXc excitation;  // eq. 3.1, nDof x nDirections
};

// The directions' brackets depend only on the run, so they are found once: each heading directly in the
// database's directions or, with `symmetry xz`, mirrored (hydro/Symmetry.hpp).
std::vector<HeadingSource> directionBrackets(const HydroDatabase& db, const std::vector<double>& directions);

// Eq. 3.1-3.4 at omega, interpolated linearly in frequency (and in direction for the excitation). Below the
// lowest frequency, down to omega = 0, when the database has addedMassZero and no directions are asked for
// (the natural frequencies): A linear between A(0) and the lowest frequency's, B linear from 0.
void hydroMatrices(const HydroDatabase& db, const std::vector<Eigen::Index>& index, double omega,
                   const std::vector<HeadingSource>& directions, HydroMatrices& out);

// Eq. 3.5 at omega: the cross-body block per order 0..2 (order 0 is zero when the database has no stiffness).
void hydroCross(const HydroDatabase& owner, const HydroCrossBlock& block, const std::vector<Eigen::Index>& rows,
                const std::vector<Eigen::Index>& cols, double omega, MatrixX out[3]);

}  // namespace ofreq
