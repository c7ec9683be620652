#pragma once
// The forces on each body by category, at one frequency: what each term of the equation of motion exerts.
// Every reactive term sits on the left-hand side, so the force it exerts is -sum_v (i omega)^v K_v X; the
// inertial (d'Alembert) force is -M a = omega^2 M X. The categories sum to zero, to round-off.
#include <string>
#include <vector>

#include "assembly/GlobalSystem.hpp"

namespace ofreq {

struct NamedForce {
    std::string name;
    std::string linkedBody;  // a cross-body force's linked body; empty for a reactive force
    MatrixXc value;          // nDof x nDirections
};

struct BodyForces {
    MatrixXc userActive;                   // eq. 2.6
    std::vector<NamedForce> userReactive;  // per named reactive force, eq. 2.3
    std::vector<NamedForce> crossBody;     // per named cross-body force and linked body, eq. 2.5
    MatrixXc excitation;                   // eq. 3.1
    MatrixXc radiation;                    // -(i omega B - omega^2 A) X, with the hydrodynamic cross-body terms
    MatrixXc hydrostatic;                  // -C X, with the hydrodynamic cross-body stiffness
    MatrixXc inertial;                     // omega^2 M X
    MatrixXc sum;                          // all of the above: zero to round-off
};

// The force a reactive or cross-body coefficient set exerts on the motion x it multiplies:
// -sum_v (i omega)^v K_v x (rows: the owner's DOFs).
MatrixXc reactiveForce(const std::vector<OrderMatrix>& orders, double omega, const MatrixXc& x);

// The forces on body b at omega, given the global motion x (nGlobal x nDirections) that the solver found.
BodyForces bodyForces(const CaseModel& model, const GlobalLayout& layout, std::size_t b, double omega,
                      const MatrixXc& x);

}  // namespace ofreq
