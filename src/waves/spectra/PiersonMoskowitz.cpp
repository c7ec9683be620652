#include "waves/spectra/PiersonMoskowitz.hpp"

#include <cfloat>
#include <cmath>

#include "dictionary/Lookup.hpp"
#include "dictionary/ValueReader.hpp"
#include "waves/SpectrumReader.hpp"

namespace ofreq::waves {

using detail::num;
using detail::pi;
using detail::positive;
using detail::require;

// Written with u = omega_p / omega so that nothing overflows at small omega.
double piersonMoskowitzShape(double hs, double omegaP, double omega) {
    if (!(omega > 0)) return 0;
    const double u = omegaP / omega;
    const double u4 = u * u * u * u;
    if (u4 > 1e4) return 0;  // exp(-12500) is zero in double precision
    return 5.0 / 16.0 * hs * hs / omegaP * u4 * u * std::exp(-1.25 * u4);
}

namespace {

Spectrum pm(double hs, double tp, const std::string& description) {
    return Spectrum(std::make_shared<PiersonMoskowitzShape>("PiersonMoskowitz", hs, 2 * pi / tp, description));
}

}  // namespace

Spectrum piersonMoskowitz(double hs, double tp) {
    require(positive(hs), "Hs must be > 0");
    require(positive(tp), "Tp must be > 0");
    return pm(hs, tp,
              "PiersonMoskowitz: Hs " + num(hs) + " m, Tp " + num(tp) + " s (omega_p " + num(2 * pi / tp) + " rad/s)");
}

Spectrum piersonMoskowitzFromWind(double windSpeed, double g) {
    require(positive(windSpeed), "windSpeed must be > 0");
    require(positive(g), "g must be > 0");
    const double hs = 0.21 * windSpeed * windSpeed / g;
    const double omegaP = 0.877 * g / windSpeed;
    require(positive(hs), "Hs must be > 0");
    require(positive(2 * pi / omegaP), "Tp must be > 0");
    return pm(hs, 2 * pi / omegaP,
              "PiersonMoskowitz: windSpeed " + num(windSpeed) + " m/s at 19.5 m, g " + num(g) + " m/s^2 -> Hs " +
                  num(hs) + " m (0.21 U^2/g), Tp " + num(2 * pi / omegaP) + " s (omega_p " + num(omegaP) +
                  " rad/s = 0.877 g/U)");
}

Spectrum readPiersonMoskowitz(const dict::Dictionary& d, Log& log) {
    using reading::required;
    const dict::Entry* wind = d.find("windSpeed");
    if (!wind) {
        if (const dict::Entry* g = d.find("g"))
            throw InputError(g->location(),
                             "found g without windSpeed, expected g only with windSpeed (Hs and Tp "
                             "do not use it)");
        const std::string hint = "a PiersonMoskowitz sea state needs Hs and Tp, or windSpeed";
        const double hs = reading::readHs(d, hint);
        return piersonMoskowitz(hs, dict::readPositive(required(d, "Tp", hint), "peak period Tp (s)"));
    }
    for (const char* k : {"Hs", "Tp"})
        if (const dict::Entry* e = d.find(k))
            throw InputError(e->location(), "found " + std::string(k) +
                                                " together with windSpeed, expected either Hs and Tp or windSpeed");
    const double u = dict::readPositive(*wind, "wind speed at 19.5 m (m/s)");
    const double g = dict::lookupOrDefault(d, "g", standardGravity, log, [](const dict::Entry& e) {
        return dict::readPositive(e, "gravitational acceleration g (m/s^2)");
    });
    // The derived Hs = 0.21 U^2/g and omega_p = 0.877 g/U must be finite and positive: the error is at windSpeed,
    // the keyword that gave them.
    const std::string found =
        "windSpeed " + std::string(wind->tokens()[0].text) + " m/s with g " + reading::num(g) + " m/s^2";
    const double hs = 0.21 * u * u / g;
    reading::requireFiniteM0(hs, *wind, found, "which gives Hs = 0.21 U^2/g = " + reading::num(hs) + " m and ",
                             "a wind speed giving a finite Hs");
    const double omegaP = 0.877 * g / u;
    if (!(omegaP >= DBL_MIN) || !std::isfinite(omegaP) || !std::isfinite(2 * pi / omegaP))
        throw InputError(wind->location(), "found " + found +
                                               ", which gives omega_p = 0.877 g/U = " + reading::num(omegaP) +
                                               " rad/s, expected a wind speed giving a finite peak period Tp");
    return piersonMoskowitzFromWind(u, g);
}

}  // namespace ofreq::waves
