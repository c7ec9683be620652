#include "postprocessing/Statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ofreq {

SpectralMoments spectralMoments(const std::vector<double>& omega, const std::vector<double>& s) {
    std::vector<std::size_t> order(omega.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return omega[a] < omega[b]; });
    SpectralMoments m;
    for (std::size_t k = 1; k < order.size(); ++k) {
        const double w0 = omega[order[k - 1]], w1 = omega[order[k]];
        const double s0 = s[order[k - 1]], s1 = s[order[k]];
        const double h = 0.5 * (w1 - w0);
        m.m0 += h * (s0 + s1);
        m.m1 += h * (w0 * s0 + w1 * s1);
        m.m2 += h * (w0 * w0 * s0 + w1 * w1 * s1);
        m.m4 += h * (w0 * w0 * w0 * w0 * s0 + w1 * w1 * w1 * w1 * s1);
    }
    return m;
}

ResponseStatistics responseStatistics(const SpectralMoments& m, double duration) {
    ResponseStatistics r;
    r.m = m;
    r.rms = std::sqrt(std::max(0.0, m.m0));
    r.significantAmplitude = 2 * r.rms;
    r.significantDoubleAmplitude = 4 * r.rms;
    r.tz = m.m2 > 0 ? 2 * std::acos(-1.0) * std::sqrt(m.m0 / m.m2) : 0.0;
    if (duration > 0 && r.tz > 0 && duration > r.tz)
        r.mostProbableMaximum = std::sqrt(2 * m.m0 * std::log(duration / r.tz));
    return r;
}

double responseSpectrum(const Eigen::Ref<const VectorXc>& perDirection, const std::vector<double>& weights,
                        double waveSpectrum) {
    double sum = 0;
    for (std::size_t k = 0; k < weights.size(); ++k)
        sum += weights[k] * std::norm(perDirection(static_cast<Eigen::Index>(k)));
    return sum * waveSpectrum;
}

}  // namespace ofreq
