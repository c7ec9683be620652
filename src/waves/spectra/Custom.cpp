#include "waves/spectra/Custom.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "dictionary/ValueReader.hpp"
#include "waves/SpectrumReader.hpp"

namespace ofreq::waves {

using detail::require;

namespace {

// m0, exact for the piecewise-linear interpolant.
double tableM0(const std::vector<double>& omega, const std::vector<double>& density) {
    double m0 = 0;
    for (std::size_t i = 1; i < omega.size(); ++i)
        m0 += 0.5 * (omega[i] - omega[i - 1]) * (density[i] + density[i - 1]);
    return m0;
}

}  // namespace

double CustomSpectrum::density(double omega) const {
    if (omega < omega_.front() || omega > omega_.back()) return 0;
    const auto it = std::upper_bound(omega_.begin(), omega_.end(), omega);
    if (it == omega_.end()) return density_.back();
    const std::size_t i = static_cast<std::size_t>(it - omega_.begin());
    const double t = (omega - omega_[i - 1]) / (omega_[i] - omega_[i - 1]);
    return density_[i - 1] + t * (density_[i] - density_[i - 1]);
}

Spectrum customSpectrum(std::vector<double> omega, std::vector<double> density) {
    require(omega.size() == density.size(), "omega and density must have the same size");
    require(omega.size() >= 2, "a custom table needs at least two points");
    for (std::size_t i = 0; i < omega.size(); ++i) {
        require(std::isfinite(omega[i]) && omega[i] >= 0, "table frequencies must be finite and >= 0");
        require(i == 0 || omega[i] > omega[i - 1], "table frequencies must be strictly increasing");
        require(std::isfinite(density[i]) && density[i] >= 0, "table densities must be finite and >= 0");
    }
    const double m0 = tableM0(omega, density);
    require(m0 > 0, "a custom table must have some energy (m0 > 0)");
    const std::size_t peak =
        static_cast<std::size_t>(std::max_element(density.begin(), density.end()) - density.begin());
    using detail::num;
    const double hs = 4 * std::sqrt(m0), omegaP = omega[peak];
    std::string description = "custom: " + std::to_string(omega.size()) + " points, omega " + num(omega.front()) +
                              " to " + num(omega.back()) + " rad/s, Hs " + num(hs) +
                              " m (4 sqrt(m0) of the table), peak at " + num(omegaP) + " rad/s";
    return Spectrum(
        std::make_shared<CustomSpectrum>(std::move(omega), std::move(density), hs, omegaP, std::move(description)));
}

Spectrum readCustom(const dict::Dictionary& d, Log&) {
    using reading::num;
    const dict::Entry& e = reading::required(d, "table", "a custom sea state needs table ((omega S) ...)");
    dict::ValueReader r(e);
    r.open("the table ((omega S) ...)");
    std::vector<double> omega, density;
    while (!r.closeIfNext()) {
        r.open("a table row (omega S), omega in rad/s and S in m^2 s/rad");
        const dict::Token& tw = r.peek();
        const double w = r.number("a frequency omega in rad/s");
        if (w < 0) r.fail(tw, "found " + std::string(tw.text) + ", expected a frequency omega >= 0 rad/s");
        if (!omega.empty() && !(w > omega.back()))
            r.fail(tw, "found omega " + std::string(tw.text) + " after " + num(omega.back()) +
                           ", expected strictly increasing frequencies");
        const dict::Token& ts = r.peek();
        const double s = r.number("a spectral density S in m^2 s/rad");
        if (s < 0) r.fail(ts, "found " + std::string(ts.text) + ", expected a spectral density S >= 0 m^2 s/rad");
        if (!r.closeIfNext()) r.failFound(r.peek(), "')' to close the table row (omega S)");
        omega.push_back(w);
        density.push_back(s);
    }
    r.finish();
    if (omega.size() < 2)
        throw InputError(e.location(), "found a table of " + std::to_string(omega.size()) +
                                           " rows, expected at least two rows (omega S)");
    if (std::all_of(density.begin(), density.end(), [](double s) { return s == 0; }))
        throw InputError(e.location(), "found a table with S = 0 everywhere, expected some wave energy (m0 > 0)");
    // It and Hs = 4 sqrt(m0) must be finite, m0 normal.
    const double m0 = tableM0(omega, density);
    if (!(m0 >= DBL_MIN) || !std::isfinite(m0))
        throw InputError(e.location(), "found a table whose m0 (the area under S) is " + num(m0) +
                                           " m^2, which gives Hs " + num(4 * std::sqrt(m0)) +
                                           " m, expected a finite, positive m0 and Hs");
    return customSpectrum(std::move(omega), std::move(density));
}

}  // namespace ofreq::waves
