#pragma once
// WAMIT's non-dimensional outputs and the factors that make them SI (WAMIT User Manual, "Definition of
// quantities": the numeric output files hold Abar, Bbar, Xbar, Cbar).
//
// Modes are WAMIT's indices, 1-based, six per body: mode 6 b + d (d = 1..6: surge sway heave roll pitch yaw)
// belongs to body b (0-based). A mode is rotational when d >= 4. With L = ULEN and n the number of rotational
// modes among the indices:
//   added mass   A_ij = Abar_ij rho L^k,           k = 3 + n(i, j)   (kg, kg m, kg m^2)
//   damping      B_ij = Bbar_ij rho omega L^k,     k = 3 + n(i, j)   (N s/m, N s, N m s)
//   excitation   X_i  = Xbar_i rho g L^m,          m = 2 + n(i)      (N/m, N m/m, per unit wave amplitude)
//   restoring    C_ij = Cbar_ij rho g L^k,         k = 2 + n(i, j)   (N/m, N, N m)
#include "core/Dofs.hpp"

namespace ofreq::import::wamit {

struct Scales {
    double rho = 1025;   // kg/m^3
    double g = 9.80665;  // m/s^2
    double ulen = 1;     // m, WAMIT's ULEN
};

// Body (0-based) and DOF of a WAMIT mode (1-based).
int bodyOfMode(int mode);
Dof dofOfMode(int mode);
bool isRotationalMode(int mode);

int addedMassExponent(int i, int j);  // k of A and B
int restoringExponent(int i, int j);  // k of C
int excitationExponent(int i);        // m of X

double addedMassFactor(const Scales& s, int i, int j);
double dampingFactor(const Scales& s, int i, int j, double omega);
double excitationFactor(const Scales& s, int i);
double restoringFactor(const Scales& s, int i, int j);

}  // namespace ofreq::import::wamit
