#pragma once
// Mean absorbed power of named user forces (a power take-off), per unit wave amplitude squared, and its capture
// width. constant/power names the absorbers.
#include <filesystem>
#include <string>
#include <vector>

#include "assembly/GlobalSystem.hpp"
#include "core/Log.hpp"

namespace ofreq {

struct Absorber {
    std::string name;
    std::vector<std::string> forces;  // reactive and crossBody user forces, wherever the bodies use them
};

struct PowerSettings {
    double rho = 1025;  // kg/m^3, for the wave energy flux
    double g = 9.81;    // m/s^2
    std::vector<Absorber> absorbers;
};

// constant/power: `rho R; g G; <name> { forces (f1 f2 ...); }`. InputError for an unknown force, a force of type
// active, or one that no body uses. `log` receives a note for each default taken (rho, g).
PowerSettings readPower(const std::filesystem::path& caseDir, const CaseModel& model, Log& log);

// P = -1/2 Re sum conj(V) . F over every body and every force of the absorber, F = -sum_v (i omega)^v K_v X the
// force it exerts (on the linked body's motion for a crossBody force) and V = i omega X the body's velocity:
// W per (m of wave amplitude)^2, one value per direction. A relative damper c between two heaves gives
// P = 1/2 c omega^2 |X1 - X2|^2.
VectorX absorbedPower(const CaseModel& model, const GlobalLayout& layout, const Absorber& a, double omega,
                      const MatrixXc& x);

// Deep-water energy flux of a regular wave of unit amplitude, J = rho g^2 / (4 omega) (W/m per m^2); the capture
// width is P / J (m).
double energyFlux(const PowerSettings& s, double omega);

}  // namespace ofreq
