#include "waves/SeaState.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/Names.hpp"
#include "dictionary/Lookup.hpp"
#include "dictionary/ValueReader.hpp"
#include "waves/SpectrumReader.hpp"
#include "waves/spectra/Custom.hpp"
#include "waves/spectra/Jonswap.hpp"
#include "waves/spectra/PiersonMoskowitz.hpp"
#include "waves/spectra/PmFamily.hpp"

namespace ofreq::waves {

namespace {

constexpr double pi = 3.14159265358979323846;
using reading::num;

// The spectrum types: the `spectrum` keyword, the keywords its sea state may have besides spectrum, heading,
// spreading and duration, and its reader (waves/spectra/). A new spectrum is one file there and one line here.
struct SpectrumType {
    const char* name;
    std::vector<std::string> keywords;
    SpectrumReader read;
};
const SpectrumType spectrumTypes[] = {
    {"JONSWAP", {"Hs", "Tp", "gamma", "sigmaA", "sigmaB"}, readJonswap},
    {"PiersonMoskowitz", {"Hs", "Tp", "windSpeed", "g"}, readPiersonMoskowitz},
    {"Bretschneider", {"Hs", "Tp", "Tz", "T1"}, readBretschneider},
    {"ITTC", {"Hs", "Tp", "Tz", "T1"}, readIttc},
    {"custom", {"table"}, readCustom},
};

const SpectrumType& readType(const dict::Entry& e) {
    const std::string w = dict::readWord(e);
    std::string names;
    for (const SpectrumType& t : spectrumTypes) {
        if (w == t.name) return t;
        names += (names.empty() ? "" : ", ") + std::string(t.name);
    }
    throw InputError(e.location(), "found the unknown spectrum type '" + w + "', expected one of: " + names);
}

SeaState readSeaState(const dict::Entry& entry, Log& log) {
    checkPathName(entry.keyword(), entry.location(), "sea state");
    const dict::Dictionary& d = entry.dict();
    const SpectrumType& type = readType(d.lookup("spectrum"));
    std::vector<std::string> allowed = {"spectrum", "heading", "spreading", "duration"};
    allowed.insert(allowed.end(), type.keywords.begin(), type.keywords.end());
    d.allowOnly(allowed);
    Spectrum spectrum = type.read(d, log);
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
    s.heading = dict::lookupOrDefault(
        d, "heading", s.heading, log,
        [&](const dict::Entry& e) {
            s.headingWhere = e.location();
            return dict::readNumber(e);  // finite: nan and inf are errors
        },
        "degrees");
    if (const dict::Entry* e = d.find("spreading"))
        s.spreading = dict::readNonNegative(*e, "spreading exponent s of cos^2s (0: long-crested)");
    else
        log.note(d.path() + ": spreading not given, long-crested (spreading 0)");
    if (const dict::Entry* e = d.find("duration"))
        s.duration = dict::readPositive(*e, "duration (s)");
    else
        log.note(d.path() + ": duration not given, no most probable maximum");
    return s;
}

std::string listOf(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + num(v[i]);
    return s + ")";
}

}  // namespace

std::vector<SeaState> readSeaStates(const dict::Dictionary& waves, Log& log) {
    waves.checkClass("dictionary");
    std::vector<SeaState> out;
    for (const dict::Entry& e : waves.entries()) {
        if (e.keyword() == "FoamFile") continue;
        out.push_back(readSeaState(e, log));
    }
    if (out.empty())
        throw InputError(waves.location(),
                         "found no sea state, expected one sub-dictionary per sea state "
                         "(name { spectrum JONSWAP; Hs 4; Tp 10; })");
    return out;
}

std::vector<SeaState> readSeaStates(const dict::Dictionary& waves) {
    Log log;
    return readSeaStates(waves, log);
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
