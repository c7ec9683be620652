#include "importers/wamit/Nondimensional.hpp"

#include <cmath>

namespace ofreq::import::wamit {

int bodyOfMode(int mode) {
    return (mode - 1) / 6;
}
Dof dofOfMode(int mode) {
    return static_cast<Dof>((mode - 1) % 6);
}
bool isRotationalMode(int mode) {
    return isRotation(dofOfMode(mode));
}

namespace {
int rotations(int i, int j) {
    return (isRotationalMode(i) ? 1 : 0) + (isRotationalMode(j) ? 1 : 0);
}
}  // namespace

int addedMassExponent(int i, int j) {
    return 3 + rotations(i, j);
}
int restoringExponent(int i, int j) {
    return 2 + rotations(i, j);
}
int excitationExponent(int i) {
    return 2 + (isRotationalMode(i) ? 1 : 0);
}

double addedMassFactor(const Scales& s, int i, int j) {
    return s.rho * std::pow(s.ulen, addedMassExponent(i, j));
}
double dampingFactor(const Scales& s, int i, int j, double omega) {
    return addedMassFactor(s, i, j) * omega;
}
double excitationFactor(const Scales& s, int i) {
    return s.rho * s.g * std::pow(s.ulen, excitationExponent(i));
}
double restoringFactor(const Scales& s, int i, int j) {
    return s.rho * s.g * std::pow(s.ulen, restoringExponent(i, j));
}

}  // namespace ofreq::import::wamit
