#include "waves/spectra/Jonswap.hpp"

#include <algorithm>
#include <cmath>

#include "dictionary/Lookup.hpp"
#include "dictionary/ValueReader.hpp"
#include "waves/SpectrumReader.hpp"
#include "waves/spectra/PiersonMoskowitz.hpp"

namespace ofreq::waves {

using detail::num;
using detail::pi;
using detail::positive;
using detail::require;

namespace {

// Adaptive Simpson with Richardson extrapolation on [a, b] (fa, fm, fb at a, midpoint, b; whole is the Simpson
// value there). Converges fast for the smooth integrands it is used on.
template <class F>
double adaptiveSimpson(const F& f, double a, double b, double fa, double fm, double fb, double whole, double tol,
                       int depth) {
    const double m = 0.5 * (a + b);
    const double flm = f(0.5 * (a + m)), frm = f(0.5 * (m + b));
    const double left = (m - a) / 6 * (fa + 4 * flm + fm);
    const double right = (b - m) / 6 * (fm + 4 * frm + fb);
    const double delta = left + right - whole;
    // Stop at the tolerance, or at round-off, where halving cannot improve the estimate any further.
    if (depth <= 0 || std::abs(delta) <= 15 * tol || std::abs(delta) <= 1e-15 * std::abs(left + right))
        return left + right + delta / 15;
    return adaptiveSimpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) +
           adaptiveSimpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
}

// The integral over [a, b] cut into `pieces` equal parts, each refined to `tol` / pieces.
template <class F>
double integrate(const F& f, double a, double b, int pieces, double tol) {
    double sum = 0;
    const double h = (b - a) / pieces;
    for (int k = 0; k < pieces; ++k) {
        const double lo = a + k * h, hi = k + 1 == pieces ? b : a + (k + 1) * h;
        const double flo = f(lo), fmid = f(0.5 * (lo + hi)), fhi = f(hi);
        const double whole = (hi - lo) / 6 * (flo + 4 * fmid + fhi);
        sum += adaptiveSimpson(f, lo, hi, flo, fmid, fhi, whole, tol / pieces, 30);
    }
    return sum;
}

// The peak enhancement exponent r of DNV-RP-C205 section 3.5 (JONSWAP) at x = omega / omega_p.
double enhancementExponent(double x, double sigmaA, double sigmaB) {
    const double sigma = x <= 1 ? sigmaA : sigmaB;
    const double d = (x - 1) / sigma;
    return std::exp(-0.5 * d * d);
}

// A sigma of the JONSWAP peak width, in (0, 1].
double readSigma(const dict::Entry& e) {
    const double s = dict::readPositive(e, "peak width (0 < sigma <= 1)");
    if (s > 1)
        throw InputError(e.location(), "found " + e.keyword() + " " + std::string(e.tokens()[0].text) +
                                           ", expected a peak width 0 < sigma <= 1 (DNV: sigmaA 0.07, sigmaB 0.09)");
    return s;
}

// The peak enhancement factor, in [1, 100].
double readGamma(const dict::Entry& e) {
    const double gamma = dict::readNumber(e);
    if (!(gamma >= 1 && gamma <= 100))
        throw InputError(e.location(), "found gamma " + std::string(e.tokens()[0].text) +
                                           ", expected a peak enhancement factor 1 <= gamma <= 100 (1 is "
                                           "Pierson-Moskowitz; DNV-RP-C205 gives 1 to 7, mean 3.3)");
    return gamma;
}

}  // namespace

double dnvAGamma(double gamma) {
    return 1 - 0.287 * std::log(gamma);
}

double jonswapNormalisation(double gamma, double sigmaA, double sigmaB) {
    require(gamma >= 1 && gamma <= 100, "gamma must be in [1, 100]");
    require(positive(sigmaA) && sigmaA <= 1 && positive(sigmaB) && sigmaB <= 1, "sigmaA, sigmaB must be in (0, 1]");
    if (gamma == 1) return 1;
    // I = int 5 x^-5 exp(-5/4 x^-4) gamma^r dx = 1 + int 5 x^-5 exp(-5/4 x^-4) (gamma^r - 1) dx: the first part is
    // exact (substitute t = 5/4 x^-4), the second is confined to the peak, where r > 1e-31 only within 12 sigma of
    // x = 1. It is integrated on each side of x = 1 (where sigma changes) by adaptive Simpson to ~1e-14 relative.
    const double lnGamma = std::log(gamma);
    auto excess = [&](double x) {
        if (!(x > 0)) return 0.0;
        const double x4 = x * x * x * x;
        if (1.25 / x4 > 745) return 0.0;
        return 5 / (x4 * x) * std::exp(-1.25 / x4) * std::expm1(enhancementExponent(x, sigmaA, sigmaB) * lnGamma);
    };
    const double lo = std::max(1 - 12 * sigmaA, 0.05), hi = 1 + 12 * sigmaB;  // below 0.05 the PM factor is 0
    // The tolerance is relative to a first estimate (Simpson on 16 intervals per side).
    const double scale = std::abs(integrate(excess, lo, 1.0, 16, INFINITY) + integrate(excess, 1.0, hi, 16, INFINITY));
    const double excessIntegral =
        integrate(excess, lo, 1.0, 24, 1e-14 * scale) + integrate(excess, 1.0, hi, 24, 1e-14 * scale);
    return 1 / (1 + excessIntegral);
}

double Jonswap::density(double omega) const {
    return norm_ * piersonMoskowitzShape(hs, omegaP, omega) *
           std::pow(gamma_, enhancementExponent(omega / omegaP, sigmaA_, sigmaB_));
}

Spectrum jonswap(double hs, double tp, double gamma, double sigmaA, double sigmaB) {
    require(positive(hs), "Hs must be > 0");
    require(positive(tp), "Tp must be > 0");
    const double omegaP = 2 * pi / tp;
    const double norm = jonswapNormalisation(gamma, sigmaA, sigmaB);
    return Spectrum(std::make_shared<Jonswap>(hs, omegaP, gamma, sigmaA, sigmaB, norm,
                                              "JONSWAP: Hs " + num(hs) + " m, Tp " + num(tp) + " s (omega_p " +
                                                  num(omegaP) + " rad/s), gamma " + num(gamma) + ", sigmaA " +
                                                  num(sigmaA) + ", sigmaB " + num(sigmaB) + ", normalised by " +
                                                  num(norm) + " (DNV A_gamma " + num(dnvAGamma(gamma)) + ")"));
}

Spectrum readJonswap(const dict::Dictionary& d, Log& log) {
    const std::string hint = "a JONSWAP sea state needs Hs and Tp";
    const double hs = reading::readHs(d, hint);
    const double tp = dict::readPositive(reading::required(d, "Tp", hint), "peak period Tp (s)");
    const double gamma = dict::lookupOrDefault(d, "gamma", jonswapDefaults.gamma, log, readGamma);
    const double sigmaA = dict::lookupOrDefault(d, "sigmaA", jonswapDefaults.sigmaA, log, readSigma);
    const double sigmaB = dict::lookupOrDefault(d, "sigmaB", jonswapDefaults.sigmaB, log, readSigma);
    return jonswap(hs, tp, gamma, sigmaA, sigmaB);
}

}  // namespace ofreq::waves
