#pragma once
// JONSWAP (`spectrum JONSWAP;`), DNV-RP-C205 section 3.5: S = C S_PM gamma^r, normalised exactly
// (jonswapNormalisation) rather than with DNV's A_gamma.
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

// DNV-RP-C205's values, the defaults of a sea state that does not give them: the mean peak enhancement factor and
// the peak widths below and above omega_p.
struct JonswapShape {
    double gamma = 3.3, sigmaA = 0.07, sigmaB = 0.09;
};
inline constexpr JonswapShape jonswapDefaults{};

class Jonswap : public SpectrumModel {
public:
    // From jonswap(), which checks the parameters and computes norm = jonswapNormalisation(gamma, sigmaA, sigmaB).
    Jonswap(double hs, double omegaP, double gamma, double sigmaA, double sigmaB, double norm, std::string description)
        : SpectrumModel("JONSWAP", hs, omegaP, std::move(description)),
          gamma_(gamma),
          sigmaA_(sigmaA),
          sigmaB_(sigmaB),
          norm_(norm) {}
    double density(double omega) const override;
    double normalisation() const override { return norm_; }

private:
    double gamma_, sigmaA_, sigmaB_, norm_;
};

// Hs in m, Tp in s; gamma in [1, 100], sigmaA and sigmaB in (0, 1] (std::invalid_argument otherwise).
Spectrum jonswap(double hs, double tp, double gamma = jonswapDefaults.gamma, double sigmaA = jonswapDefaults.sigmaA,
                 double sigmaB = jonswapDefaults.sigmaB);

// 1 / I with I = int_0^inf 5 x^-5 exp(-5/4 x^-4) gamma^r(x) dx (x = omega / omega_p), the exact factor that makes
// 4 sqrt(m0) = Hs for JONSWAP; see docs/waves.md for how it is integrated.
double jonswapNormalisation(double gamma, double sigmaA = jonswapDefaults.sigmaA,
                            double sigmaB = jonswapDefaults.sigmaB);
// DNV-RP-C205's approximation of it, A_gamma = 1 - 0.287 ln(gamma).
double dnvAGamma(double gamma);

// Hs, Tp and optionally gamma, sigmaA, sigmaB.
Spectrum readJonswap(const dict::Dictionary& d, Log& log);

}  // namespace ofreq::waves
