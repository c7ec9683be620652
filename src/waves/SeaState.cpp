#include "waves/SeaState.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/Names.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq::waves {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr const char* spectrumTypes = "JONSWAP, PiersonMoskowitz, Bretschneider, ITTC, custom";

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

// The keywords of every sea state, then those of its spectrum type.
std::vector<std::string> allowedKeywords(Spectrum::Type type) {
    std::vector<std::string> k = {"spectrum", "heading", "spreading", "duration"};
    switch (type) {
        case Spectrum::Type::JONSWAP:
            k.insert(k.end(), {"Hs", "Tp", "gamma", "sigmaA", "sigmaB"});
            break;
        case Spectrum::Type::PiersonMoskowitz:
            k.insert(k.end(), {"Hs", "Tp", "windSpeed", "g"});
            break;
        case Spectrum::Type::Bretschneider:
        case Spectrum::Type::ITTC:
            k.insert(k.end(), {"Hs", "Tp", "Tz", "T1"});
            break;
        case Spectrum::Type::custom:
            k.push_back("table");
            break;
    }
    return k;
}

Spectrum::Type readType(const dict::Entry& e) {
    const std::string w = dict::readWord(e);
    for (Spectrum::Type t : {Spectrum::Type::JONSWAP, Spectrum::Type::PiersonMoskowitz, Spectrum::Type::Bretschneider,
                             Spectrum::Type::ITTC, Spectrum::Type::custom})
        if (w == typeName(t)) return t;
    throw InputError(e.location(), "found the unknown spectrum type '" + w + "', expected one of: " + spectrumTypes);
}

// A keyword that the sea state must have, with a hint about its spectrum type.
const dict::Entry& required(const dict::Dictionary& d, const char* keyword, const std::string& hint) {
    if (const dict::Entry* e = d.find(keyword)) return *e;
    SourceLocation where = d.location();
    where.path.clear();
    throw InputError(where,
                     "keyword " + std::string(keyword) + " is undefined in dictionary " + d.path() + " (" + hint + ")");
}

// m0 = Hs^2/16 (m^2) must be a positive normal number: an Hs below ~1e-154 m underflows it to 0 (every statistic
// would be 0/0), one above ~1e154 m overflows it. `found` says what was given, `derived` how it gave this Hs.
void requireFiniteM0(double hs, const dict::Entry& e, const std::string& found, const std::string& derived,
                     const char* expected) {
    const double m0 = hs * hs / 16;
    if (!(m0 >= DBL_MIN) || !std::isfinite(m0))
        throw InputError(e.location(), "found " + found + ", " + derived + "m0 = Hs^2/16 = " + num(m0) +
                                           " m^2, expected " + expected + " whose m0 is a positive finite number");
}

double readHs(const dict::Dictionary& d, const std::string& hint) {
    const dict::Entry& e = required(d, "Hs", hint);
    const double hs = dict::readPositive(e, "significant wave height Hs (m)");
    requireFiniteM0(hs, e, "Hs " + std::string(e.tokens()[0].text), "whose ", "an Hs (about 1e-150 < Hs < 1e150 m)");
    return hs;
}

// A sigma of the JONSWAP peak width, in (0, 1].
double readSigma(const dict::Dictionary& d, const char* keyword, double fallback, std::vector<std::string>& notes) {
    const dict::Entry* e = d.find(keyword);
    if (!e) {
        notes.push_back(d.path() + ": " + keyword + " not given, using the default " + num(fallback));
        return fallback;
    }
    const double s = dict::readPositive(*e, "peak width (0 < sigma <= 1)");
    if (s > 1)
        throw InputError(e->location(), "found " + std::string(keyword) + " " + std::string(e->tokens()[0].text) +
                                            ", expected a peak width 0 < sigma <= 1 (DNV: sigmaA 0.07, sigmaB 0.09)");
    return s;
}

Spectrum readJonswap(const dict::Dictionary& d, std::vector<std::string>& notes) {
    const std::string hint = "a JONSWAP sea state needs Hs and Tp";
    const double hs = readHs(d, hint);
    const double tp = dict::readPositive(required(d, "Tp", hint), "peak period Tp (s)");
    double gamma = 3.3;
    if (const dict::Entry* e = d.find("gamma")) {
        gamma = dict::readNumber(*e);
        if (!(gamma >= 1 && gamma <= 100))
            throw InputError(e->location(), "found gamma " + std::string(e->tokens()[0].text) +
                                                ", expected a peak enhancement factor 1 <= gamma <= 100 (1 is "
                                                "Pierson-Moskowitz; DNV-RP-C205 gives 1 to 7, mean 3.3)");
    } else {
        notes.push_back(d.path() + ": gamma not given, using the default 3.3");
    }
    const double sigmaA = readSigma(d, "sigmaA", 0.07, notes);
    const double sigmaB = readSigma(d, "sigmaB", 0.09, notes);
    return Spectrum::jonswap(hs, tp, gamma, sigmaA, sigmaB);
}

Spectrum readPiersonMoskowitz(const dict::Dictionary& d, std::vector<std::string>& notes) {
    const dict::Entry* wind = d.find("windSpeed");
    if (!wind) {
        if (const dict::Entry* g = d.find("g"))
            throw InputError(g->location(),
                             "found g without windSpeed, expected g only with windSpeed (Hs and Tp "
                             "do not use it)");
        const std::string hint = "a PiersonMoskowitz sea state needs Hs and Tp, or windSpeed";
        const double hs = readHs(d, hint);
        return Spectrum::piersonMoskowitz(hs, dict::readPositive(required(d, "Tp", hint), "peak period Tp (s)"));
    }
    for (const char* k : {"Hs", "Tp"})
        if (const dict::Entry* e = d.find(k))
            throw InputError(e->location(), "found " + std::string(k) +
                                                " together with windSpeed, expected either Hs and Tp or windSpeed");
    const double u = dict::readPositive(*wind, "wind speed at 19.5 m (m/s)");
    double g = 9.81;
    if (const dict::Entry* e = d.find("g"))
        g = dict::readPositive(*e, "gravitational acceleration g (m/s^2)");
    else
        notes.push_back(d.path() + ": g not given, using the default 9.81");
    // The derived Hs = 0.21 U^2/g and omega_p = 0.877 g/U (Spectrum.hpp) must be finite and positive: the error
    // is at windSpeed, the keyword that gave them.
    const std::string found = "windSpeed " + std::string(wind->tokens()[0].text) + " m/s with g " + num(g) + " m/s^2";
    const double hs = 0.21 * u * u / g;
    requireFiniteM0(hs, *wind, found, "which gives Hs = 0.21 U^2/g = " + num(hs) + " m and ",
                    "a wind speed giving a finite Hs");
    const double omegaP = 0.877 * g / u;
    if (!(omegaP >= DBL_MIN) || !std::isfinite(omegaP) || !std::isfinite(2 * pi / omegaP))
        throw InputError(wind->location(), "found " + found + ", which gives omega_p = 0.877 g/U = " + num(omegaP) +
                                               " rad/s, expected a wind speed giving a finite peak period Tp");
    return Spectrum::piersonMoskowitzFromWind(u, g);
}

Spectrum readPmFamily(const dict::Dictionary& d, Spectrum::Type type) {
    const std::string name = typeName(type);
    const double hs = readHs(d, "a " + name + " sea state needs Hs and one of Tp, Tz, T1");
    const dict::Entry* given = nullptr;
    Spectrum::Period kind = Spectrum::Period::Tp;
    const std::pair<const char*, Spectrum::Period> periods[] = {
        {"Tp", Spectrum::Period::Tp}, {"Tz", Spectrum::Period::Tz}, {"T1", Spectrum::Period::T1}};
    for (const auto& [keyword, k] : periods) {
        const dict::Entry* e = d.find(keyword);
        if (!e) continue;
        if (given)
            throw InputError(e->location(), "found " + std::string(keyword) + " together with " + given->keyword() +
                                                ", expected exactly one of Tp, Tz or T1");
        given = e;
        kind = k;
    }
    if (!given) {
        SourceLocation where = d.location();
        where.path.clear();
        throw InputError(where, "keyword Tp is undefined in dictionary " + d.path() + " (a " + name +
                                    " sea state needs Hs and exactly one of Tp, Tz, T1)");
    }
    const char* what = kind == Spectrum::Period::Tp   ? "peak period Tp (s)"
                       : kind == Spectrum::Period::Tz ? "mean zero-upcrossing period Tz (s)"
                                                      : "mean period T1 (s)";
    const double period = dict::readPositive(*given, what);
    return type == Spectrum::Type::ITTC ? Spectrum::ittc(hs, kind, period) : Spectrum::bretschneider(hs, kind, period);
}

// table ((omega S) ...): omega in rad/s, >= 0, strictly increasing; S in m^2 s/rad, >= 0.
Spectrum readCustom(const dict::Dictionary& d) {
    const dict::Entry& e = required(d, "table", "a custom sea state needs table ((omega S) ...)");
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
    // m0 of the piecewise-linear table (Spectrum::custom's): it and Hs = 4 sqrt(m0) must be finite, m0 normal.
    double m0 = 0;
    for (std::size_t i = 1; i < omega.size(); ++i)
        m0 += 0.5 * (omega[i] - omega[i - 1]) * (density[i] + density[i - 1]);
    if (!(m0 >= DBL_MIN) || !std::isfinite(m0))
        throw InputError(e.location(), "found a table whose m0 (the area under S) is " + num(m0) +
                                           " m^2, which gives Hs " + num(4 * std::sqrt(m0)) +
                                           " m, expected a finite, positive m0 and Hs");
    return Spectrum::custom(std::move(omega), std::move(density));
}

SeaState readSeaState(const dict::Entry& entry, std::vector<std::string>& notes) {
    checkPathName(entry.keyword(), entry.location(), "sea state");
    const dict::Dictionary& d = entry.dict();
    const Spectrum::Type type = readType(d.lookup("spectrum"));
    d.allowOnly(allowedKeywords(type));

    Spectrum spectrum = [&] {
        switch (type) {
            case Spectrum::Type::JONSWAP:
                return readJonswap(d, notes);
            case Spectrum::Type::PiersonMoskowitz:
                return readPiersonMoskowitz(d, notes);
            case Spectrum::Type::Bretschneider:
            case Spectrum::Type::ITTC:
                return readPmFamily(d, type);
            case Spectrum::Type::custom:
                break;
        }
        return readCustom(d);
    }();
    // The largest density, at the peak omega_p: finite, else every response spectrum would be inf or nan (a tiny
    // Tp with a large Hs: S(omega_p) = 5/16 Hs^2 / omega_p e^-1.25 for the Pierson-Moskowitz shape).
    if (const double peak = spectrum(spectrum.peakFrequency()); !std::isfinite(peak)) {
        SourceLocation where = d.location();
        where.path.clear();
        throw InputError(where, "found the sea state " + d.path() + " (" + spectrum.describe() +
                                    "), whose spectral density at its peak is " + num(peak) +
                                    " m^2 s/rad, expected Hs and period giving a finite spectrum");
    }
    SeaState s{entry.keyword(), std::move(spectrum)};
    s.where = d.location();
    s.headingWhere = d.location();
    if (const dict::Entry* e = d.find("heading")) {
        s.heading = dict::readNumber(*e);  // finite: nan and inf are errors
        s.headingWhere = e->location();
    } else {
        notes.push_back(d.path() + ": heading not given, using the default 0 degrees");
    }
    if (const dict::Entry* e = d.find("spreading"))
        s.spreading = dict::readNonNegative(*e, "spreading exponent s of cos^2s (0: long-crested)");
    else
        notes.push_back(d.path() + ": spreading not given, long-crested (spreading 0)");
    if (const dict::Entry* e = d.find("duration"))
        s.duration = dict::readPositive(*e, "duration (s)");
    else
        notes.push_back(d.path() + ": duration not given, no most probable maximum");
    return s;
}

std::string listOf(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + num(v[i]);
    return s + ")";
}

}  // namespace

std::vector<SeaState> readSeaStates(const dict::Dictionary& waves, std::vector<std::string>& notes) {
    waves.checkClass("dictionary");
    std::vector<SeaState> out;
    for (const dict::Entry& e : waves.entries()) {
        if (e.keyword() == "FoamFile") continue;
        out.push_back(readSeaState(e, notes));
    }
    if (out.empty())
        throw InputError(waves.location(),
                         "found no sea state, expected one sub-dictionary per sea state "
                         "(name { spectrum JONSWAP; Hs 4; Tp 10; })");
    return out;
}

std::vector<SeaState> readSeaStates(const dict::Dictionary& waves) {
    std::vector<std::string> notes;
    return readSeaStates(waves, notes);
}

double frequencyCoverage(const SeaState& s, double m0, const std::vector<double>& frequencies) {
    const double hs = s.spectrum.significantWaveHeight();
    if (!(m0 >= DBL_MIN) || !std::isfinite(m0)) {
        SourceLocation where = s.where;
        where.path.clear();
        throw InputError(where, "found the sea state " + s.name + " (" + s.spectrum.describe() +
                                    "), whose m0 over the " + "case's frequencies (" + num(frequencies.front()) +
                                    " to " + num(frequencies.back()) + " rad/s) is " + num(m0) + " m^2 of its " +
                                    num(hs * hs / 16) +
                                    ", expected frequencies in system/controlDict that span its energy");
    }
    return m0 / (hs * hs / 16);
}

std::vector<double> directionWeights(const SeaState& s, const std::vector<double>& directions) {
    std::vector<double> w(directions.size(), 0.0);
    // The heading difference in [-180, 180] degrees; std::remainder is exact.
    auto offset = [&](double beta) { return std::remainder(beta - s.heading, 360.0); };
    auto rejectSame = [&](std::size_t i, std::size_t j) {
        throw InputError(s.headingWhere, "found the case directions " + num(directions[i]) + " and " +
                                             num(directions[j]) +
                                             ", which are the same direction modulo 360, expected "
                                             "each direction of sea state " +
                                             s.name + " once");
    };

    if (s.spreading == 0) {
        std::size_t match = directions.size();
        for (std::size_t k = 0; k < directions.size(); ++k) {
            if (!(std::abs(offset(directions[k])) <= 1e-9)) continue;
            if (match != directions.size()) rejectSame(match, k);
            match = k;
        }
        if (match == directions.size())
            throw InputError(s.headingWhere, "found heading " + num(s.heading) +
                                                 " degrees for the long-crested sea state " + s.name +
                                                 ", expected one of the case's directions " + listOf(directions) +
                                                 ": add it to directions in system/controlDict, or give a spreading");
        w[match] = 1;
        return w;
    }

    // cos^2s in logarithms, scaled by the largest, so that a large s cannot underflow every weight.
    std::vector<double> logW(directions.size(), 0.0);
    std::vector<std::size_t> inside;
    for (std::size_t k = 0; k < directions.size(); ++k) {
        const double d = offset(directions[k]);
        const double c = std::cos(d * pi / 180);
        if (!(std::abs(d) < 90) || !(c > 0)) continue;
        for (std::size_t j : inside)
            if (std::abs(offset(directions[j]) - d) <= 1e-9) rejectSame(j, k);
        logW[k] = 2 * s.spreading * std::log(c);
        inside.push_back(k);
    }
    if (inside.empty())
        throw InputError(s.headingWhere, "found heading " + num(s.heading) +
                                             " degrees for the short-crested sea state " + s.name +
                                             ", expected at least one of the case's directions " + listOf(directions) +
                                             " within 90 degrees of it");
    double largest = logW[inside[0]];
    for (std::size_t k : inside) largest = std::max(largest, logW[k]);
    double sum = 0;
    for (std::size_t k : inside) sum += w[k] = std::exp(logW[k] - largest);
    for (std::size_t k : inside) w[k] /= sum;
    return w;
}

}  // namespace ofreq::waves
