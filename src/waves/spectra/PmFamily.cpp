#include "waves/spectra/PmFamily.hpp"

#include <cmath>
#include <utility>

#include "dictionary/ValueReader.hpp"
#include "waves/SpectrumReader.hpp"
#include "waves/spectra/PiersonMoskowitz.hpp"

namespace ofreq::waves {

using detail::num;
using detail::pi;

double peakPeriodFromTz(double tz) {
    return tz * std::pow(5.0 * pi / 4.0, 0.25);
}
double peakPeriodFromT1(double t1) {
    return t1 * std::pow(1.25, 0.25) * std::tgamma(0.75);
}

namespace {

Spectrum pmFamily(const char* type, double hs, Period given, double period) {
    detail::require(detail::positive(period), "the period must be > 0");
    double tp = period;
    std::string from;
    if (given == Period::Tz) {
        tp = peakPeriodFromTz(period);
        from = "Tz " + num(period) + " s -> ";
    } else if (given == Period::T1) {
        tp = peakPeriodFromT1(period);
        from = "T1 " + num(period) + " s -> ";
    }
    const Spectrum pm = piersonMoskowitz(hs, tp);  // checks Hs and Tp
    return Spectrum(std::make_shared<PiersonMoskowitzShape>(
        type, hs, pm.peakFrequency(),
        std::string(type) + ": Hs " + num(hs) + " m, " + from + "Tp " + num(tp) + " s (omega_p " +
            num(pm.peakFrequency()) + " rad/s), Pierson-Moskowitz shape"));
}

Spectrum readPmFamily(const dict::Dictionary& d, const char* type) {
    const std::string name = type;
    const double hs = reading::readHs(d, "a " + name + " sea state needs Hs and one of Tp, Tz, T1");
    const dict::Entry* given = nullptr;
    Period kind = Period::Tp;
    const std::pair<const char*, Period> periods[] = {{"Tp", Period::Tp}, {"Tz", Period::Tz}, {"T1", Period::T1}};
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
    const char* what = kind == Period::Tp   ? "peak period Tp (s)"
                       : kind == Period::Tz ? "mean zero-upcrossing period Tz (s)"
                                            : "mean period T1 (s)";
    return pmFamily(type, hs, kind, dict::readPositive(*given, what));
}

}  // namespace

Spectrum bretschneider(double hs, Period given, double period) {
    return pmFamily("Bretschneider", hs, given, period);
}

Spectrum ittc(double hs, Period given, double period) {
    return pmFamily("ITTC", hs, given, period);
}

Spectrum readBretschneider(const dict::Dictionary& d, Log&) {
    return readPmFamily(d, "Bretschneider");
}

Spectrum readIttc(const dict::Dictionary& d, Log&) {
    return readPmFamily(d, "ITTC");
}

}  // namespace ofreq::waves
