#pragma once
// The wave number of a linear water wave, from the dispersion relation omega^2 = g k tanh(k h).
// Header-only: both the AQWA importer (phases about the CoG) and the NEMOH importer (phases about the wave
// measurement point XEFF, YEFF) move an excitation phase to the global origin with it.
#include <cmath>
#include <limits>

namespace ofreq::import {

// k in rad/m for omega in rad/s, water depth h in m and gravity g in m/s^2. Deep water (k = omega^2 / g) when
// h <= 0 or h is infinite (NEMOH writes depth 0 for infinite depth), or when k h > 20 (tanh(20) = 1 - 8e-18).
// Otherwise Newton's method on x tanh(x) = omega^2 h / g (x = k h), from Eckart's approximation.
inline double waveNumber(double omega, double depth, double g) {
    const double kDeep = omega * omega / g;
    if (!(depth > 0) || !std::isfinite(depth) || kDeep * depth > 20) return kDeep;
    if (kDeep == 0) return 0;
    const double y = kDeep * depth;
    double x = y / std::sqrt(std::tanh(y));
    for (int it = 0; it < 100; ++it) {
        const double t = std::tanh(x);
        const double f = x * t - y;
        const double df = t + x * (1 - t * t);
        const double step = f / df;
        x -= step;
        if (std::abs(step) <= 1e-15 * x) break;
    }
    return x / depth;
}

}  // namespace ofreq::import
