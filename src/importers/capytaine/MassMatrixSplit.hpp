#pragma once
// A body's block of a dataset's inertia_matrix, on any subset of its rigid-body DOFs, split into what
// constant/bodies holds: mass, centre of mass and the inertia about the centre of mass (docs/importers/capytaine.md,
// "Bodies from inertia_matrix"). The block is the rows and columns of the body's DOFs of the rigid-body mass matrix
// about the reference point p (seed eq. 4.1 generalised, docs/mathematics.md), with r = G - p:
//   [[m I, -m S(r)], [m S(r), J]],   J = I_G - m S(r) S(r),   S(r) x = r x x
// so a translation t and a rotation about axis k (k != t) couple through m r_j, j the third axis:
//   (surge, pitch) = m r_z   (surge, yaw) = -m r_y   (sway, roll) = -m r_z
//   (sway, yaw)    = m r_x   (heave, roll) = m r_y   (heave, pitch) = -m r_x
// and J_kl = I_kl + m (|r|^2 delta_kl - r_k r_l). A subset determines the mass when it has a translation, the
// components of r that one of its couplings holds, and the components I_kl of the rotations k, l it keeps.
#include <array>
#include <string>
#include <vector>

#include "core/Dofs.hpp"
#include "core/Types.hpp"

namespace ofreq::import::capytaine {

struct MassSplit {
    double mass = 0;                                       // kg
    Vector3 centreOfMass = Vector3::Zero();                // m, global
    std::array<bool, 3> centreFound{false, false, false};  // x y z of centreOfMass found in the block
    Matrix3 inertia = Matrix3::Zero();  // about centreOfMass, kg m^2; components no kept rotation uses: 0
};

// `block`: n x n, kg (translation), kg m (coupling), kg m^2 (rotation), rows and columns in the order of `dofs`
// (n distinct rigid-body DOFs, at least one a translation), about `referencePoint`. A component of the centre of
// mass that no coupling of the block holds is taken from `otherwise` (and centreFound says so); the inertia is
// then about that point, so that the body rebuilds the block exactly. Throws std::runtime_error "found ...,
// expected ..." naming the entries by DOF, for `body`, when the block is not a rigid body's (to 1e-6 of its
// largest entry): not symmetric, a non-positive mass, different masses on the translational diagonal, a coupling
// that must be zero and is not, two couplings giving different centres of mass, an inertia about the centre of
// mass that is not positive semi-definite.
MassSplit splitMassMatrix(const MatrixX& block, const std::vector<Dof>& dofs, const Vector3& referencePoint,
                          const Vector3& otherwise, const std::string& body);

// The DOF pairs whose coupling holds component `axis` (0 x, 1 y, 2 z) of r, as text: "(sway, yaw) or (heave,
// pitch)" for x. For the log line of a component a subset does not determine.
std::string couplingsOf(int axis);

}  // namespace ofreq::import::capytaine
