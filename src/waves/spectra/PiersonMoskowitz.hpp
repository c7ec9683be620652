#pragma once
// The Pierson-Moskowitz spectrum of DNV-RP-C205 section 3.5, from Hs and Tp or from the wind speed
// (`spectrum PiersonMoskowitz;`), and its shape, which JONSWAP, Bretschneider and ITTC share.
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

// S = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p / omega)^4); 0 at omega <= 0.
double piersonMoskowitzShape(double hs, double omegaP, double omega);

// A spectrum of the Pierson-Moskowitz shape, under the name of its type.
class PiersonMoskowitzShape : public SpectrumModel {
public:
    PiersonMoskowitzShape(std::string type, double hs, double omegaP, std::string description)
        : SpectrumModel(std::move(type), hs, omegaP, std::move(description)) {}
    double density(double omega) const override { return piersonMoskowitzShape(hs, omegaP, omega); }
};

// m/s^2: the g of a wind-speed spectrum that does not give one.
inline constexpr double standardGravity = 9.81;

// Hs in m, Tp in s.
Spectrum piersonMoskowitz(double hs, double tp);
// Fully developed sea from the wind speed U at 19.5 m (m/s): Hs = 0.21 U^2 / g, omega_p = 0.877 g / U.
Spectrum piersonMoskowitzFromWind(double windSpeed, double g = standardGravity);

// Hs and Tp, or windSpeed and optionally g.
Spectrum readPiersonMoskowitz(const dict::Dictionary& d, Log& log);

}  // namespace ofreq::waves
