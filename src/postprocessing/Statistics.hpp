#pragma once
// Response statistics in a sea state: the response spectrum S_x = sum_k w_k |RAO(omega, beta_k)|^2 S(omega) over
// the case's directions with the sea state's weights, its spectral moments by the trapezoidal rule over the case's
// own frequencies, and the short-term statistics (Rayleigh) they give.
#include <vector>

#include "core/Types.hpp"

namespace ofreq {

struct SpectralMoments {
    double m0 = 0, m1 = 0, m2 = 0, m4 = 0;  // int omega^n S_x d omega
};

struct ResponseStatistics {
    SpectralMoments m;
    double rms = 0;                         // sqrt(m0)
    double significantAmplitude = 0;        // 2 sqrt(m0)
    double significantDoubleAmplitude = 0;  // 4 sqrt(m0)
    double tz = 0;                          // 2 pi sqrt(m0 / m2), s (0 when m2 = 0)
    double mostProbableMaximum = 0;         // sqrt(2 m0 ln(duration / Tz)); 0 without a duration or when duration <= Tz
};

// The trapezoidal moments of a spectrum given at the frequencies `omega` (any order: sorted here).
SpectralMoments spectralMoments(const std::vector<double>& omega, const std::vector<double>& s);

// rms, significant (double) amplitude, Tz and the most probable maximum over `duration` s (0: none).
ResponseStatistics responseStatistics(const SpectralMoments& m, double duration);

// S_x(omega) = sum_k w_k |x(omega, beta_k)|^2 S(omega), with x given per direction (one row per frequency).
double responseSpectrum(const Eigen::Ref<const VectorXc>& perDirection, const std::vector<double>& weights,
                        double waveSpectrum);

}  // namespace ofreq
