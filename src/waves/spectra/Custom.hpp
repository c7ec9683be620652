#pragma once
// A custom table (`spectrum custom; table ((omega S) ...);`): linear between the points, zero outside them.
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

class CustomSpectrum : public SpectrumModel {
public:
    // From customSpectrum(), which checks the table; hs = 4 sqrt(m0) of the table, omegaP its peak.
    CustomSpectrum(std::vector<double> omega, std::vector<double> density, double hs, double omegaP,
                   std::string description)
        : SpectrumModel("custom", hs, omegaP, std::move(description)),
          omega_(std::move(omega)),
          density_(std::move(density)) {}
    double density(double omega) const override;

private:
    std::vector<double> omega_, density_;  // rad/s, m^2 s/rad
};

// omega strictly increasing, >= 0, at least two points; density >= 0, not all zero (std::invalid_argument
// otherwise). Hs = 4 sqrt(m0) of the table and the peak is the table point with the largest density (the first of
// equal ones).
Spectrum customSpectrum(std::vector<double> omega, std::vector<double> density);

// table ((omega S) ...): omega in rad/s, >= 0, strictly increasing; S in m^2 s/rad, >= 0.
Spectrum readCustom(const dict::Dictionary& d, Log& log);

}  // namespace ofreq::waves
