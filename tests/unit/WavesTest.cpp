// Unit tests of the waves module: the spectra (against formulas written out here, this file's own quadrature and
// maximum search, and published relations), the direction weights of a sea state (hand values), and the reader of
// constant/waves with every keyword and error.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "TestSupport.hpp"
#include "dictionary/Parser.hpp"
#include "waves/SeaState.hpp"
#include "waves/Spectrum.hpp"
#include "waves/spectra/Custom.hpp"
#include "waves/spectra/Jonswap.hpp"
#include "waves/spectra/PiersonMoskowitz.hpp"
#include "waves/spectra/PmFamily.hpp"

using namespace ofreq;
using ofreq::waves::SeaState;
using ofreq::waves::Spectrum;
using testsupport::thrown;

namespace {

constexpr double pi = 3.14159265358979323846;

// ------------------------------------------------------------------ this file's own numerics

// Composite Simpson with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4 : 2);
    return sum * h / 3;
}

// m_k = int_0^inf omega^k S(omega) d omega of a spectrum with a Pierson-Moskowitz tail, peak near omegaRef:
// substituting omega = omegaRef / u turns the omega^-5 tail into u^3 near u = 0 and the low-frequency side into
// exp(-1.25 u^4), negligible beyond u = 4. 80000 intervals put u = 1 on a node and 5600 points across a JONSWAP
// peak width of 0.07.
double moment(const Spectrum& s, int k, double omegaRef) {
    auto f = [&](double u) {
        if (u <= 0) return 0.0;
        const double omega = omegaRef / u;
        return std::pow(omega, k) * s(omega) * omegaRef / (u * u);
    };
    return simpson(f, 0.0, 4.0, 80000);
}

// The frequency of the largest S: a scan over (0, 12] rad/s, then golden-section search around the best point.
double argMax(const Spectrum& s) {
    const int n = 120000;
    double best = 0, bestValue = -1;
    for (int i = 1; i <= n; ++i) {
        const double w = 12.0 * i / n;
        if (s(w) > bestValue) {
            bestValue = s(w);
            best = w;
        }
    }
    double a = std::max(best - 12.0 / n, 1e-9), b = best + 12.0 / n;
    const double r = (std::sqrt(5.0) - 1) / 2;
    double c = b - r * (b - a), d = a + r * (b - a);
    while (b - a > 1e-13 * b) {
        if (s(c) >= s(d))
            b = d;
        else
            a = c;
        c = b - r * (b - a);
        d = a + r * (b - a);
    }
    return 0.5 * (a + b);
}

// The Pierson-Moskowitz spectrum as DNV-RP-C205 section 3.5 writes it.
double pmFormula(double hs, double tp, double w) {
    const double wp = 2 * pi / tp;
    return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-5.0 / 4.0 * std::pow(w / wp, -4));
}

// JONSWAP as DNV-RP-C205 section 3.5 writes it, with the normalising factor c in the place of A_gamma.
double jonswapFormula(double hs, double tp, double gamma, double c, double w) {
    const double wp = 2 * pi / tp;
    const double sigma = w <= wp ? 0.07 : 0.09;
    return c * pmFormula(hs, tp, w) * std::pow(gamma, std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2)));
}

testing::AssertionResult relNear(double expected, double actual, double rtol) {
    if (std::abs(actual - expected) <= rtol * std::abs(expected)) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "expected " << expected << ", got " << actual << " (relative difference "
                                       << (actual - expected) / expected << ", tolerance " << rtol << ")";
}

std::vector<Spectrum> analyticSpectra() {
    std::vector<Spectrum> v;
    for (double hs : {0.5, 4.0, 14.0})
        for (double tp : {3.0, 10.0, 20.0}) {
            v.push_back(waves::piersonMoskowitz(hs, tp));
            v.push_back(waves::bretschneider(hs, waves::Period::Tz, 0.7 * tp));
            v.push_back(waves::ittc(hs, waves::Period::T1, 0.8 * tp));
            for (double gamma : {1.0, 2.0, 3.3, 7.0, 20.0, 100.0}) v.push_back(waves::jonswap(hs, tp, gamma));
        }
    v.push_back(waves::jonswap(4, 10, 3.3, 0.2, 0.3));
    v.push_back(waves::piersonMoskowitzFromWind(25));
    return v;
}

}  // namespace

// ------------------------------------------------------------------ spectra

TEST(Spectrum, EverySpectrumGivesBackItsHs) {
    for (const Spectrum& s : analyticSpectra()) {
        SCOPED_TRACE(s.describe());
        const double m0 = moment(s, 0, s.peakFrequency());
        EXPECT_TRUE(relNear(s.significantWaveHeight(), 4 * std::sqrt(m0), 1e-6));
    }
}

TEST(Spectrum, EverySpectrumPeaksAt2PiOverTp) {
    for (const Spectrum& s : analyticSpectra()) {
        SCOPED_TRACE(s.describe());
        const double found = argMax(s);
        EXPECT_TRUE(relNear(2 * pi / s.peakPeriod(), found, 1e-6));
        EXPECT_TRUE(relNear(s.peakFrequency(), found, 1e-6));
    }
    EXPECT_TRUE(relNear(2 * pi / 10, argMax(waves::jonswap(4, 10)), 1e-6));
    EXPECT_TRUE(relNear(2 * pi / 7, argMax(waves::piersonMoskowitz(2, 7)), 1e-6));
}

TEST(Spectrum, PiersonMoskowitzMatchesTheFormulaWrittenOut) {
    const Spectrum s = waves::piersonMoskowitz(4, 10);
    EXPECT_EQ(s.type(), "PiersonMoskowitz");
    EXPECT_DOUBLE_EQ(s.significantWaveHeight(), 4);
    for (double w : {0.2, 0.4, 0.5, 2 * pi / 10, 0.8, 1.3, 3.0})
        EXPECT_TRUE(relNear(pmFormula(4, 10, w), s(w), 1e-13)) << "omega " << w;
    // At the peak: 5/16 Hs^2 / omega_p e^(-5/4), by hand 5 / 0.6283185 * 0.2865048 = 2.279933 m^2 s.
    EXPECT_TRUE(relNear(5.0 / 16.0 * 16 / (2 * pi / 10) * std::exp(-1.25), s(2 * pi / 10), 1e-14));
    EXPECT_NEAR(2.279933, s(2 * pi / 10), 1e-6);
}

TEST(Spectrum, JonswapMatchesTheFormulaWrittenOutWithExactNormalisation) {
    for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
        SCOPED_TRACE(gamma);
        const double hs = 3, tp = 8;
        // This file's normalisation: the integral of the unnormalised formula, by Simpson.
        const double unnormalised =
            moment(waves::jonswap(hs, tp, gamma), 0, 2 * pi / tp) / waves::jonswap(hs, tp, gamma).normalisation();
        const double c = hs * hs / 16 / unnormalised;
        const Spectrum s = waves::jonswap(hs, tp, gamma);
        EXPECT_TRUE(relNear(c, s.normalisation(), 1e-9));
        for (double w : {0.4, 0.7, 0.75, 2 * pi / tp, 0.8, 0.85, 1.0, 2.5})
            EXPECT_TRUE(relNear(jonswapFormula(hs, tp, gamma, c, w), s(w), 1e-9)) << "omega " << w;
    }
    // 1 / int 5 x^-5 exp(-1.25 x^-4) gamma^r dx computed independently with scipy.integrate.quad (rtol 1e-13).
    EXPECT_TRUE(relNear(0.6557598030897295, waves::jonswapNormalisation(3.3), 1e-12));
    EXPECT_TRUE(relNear(0.80281017653891, waves::jonswapNormalisation(2.0), 1e-12));
    EXPECT_TRUE(relNear(0.4494040201334246, waves::jonswapNormalisation(7.0), 1e-12));
    EXPECT_DOUBLE_EQ(1.0, waves::jonswapNormalisation(1.0));
    // DNV's A_gamma = 1 - 0.287 ln gamma is 0.24 % high at gamma 3.3 (Hs 0.12 % high), 1.8 % low at gamma 7.
    EXPECT_NEAR(0.6573442515484114, waves::dnvAGamma(3.3), 1e-15);
    EXPECT_NEAR(1.002416, waves::dnvAGamma(3.3) / waves::jonswapNormalisation(3.3), 1e-6);
    EXPECT_NEAR(0.98246, waves::dnvAGamma(7.0) / waves::jonswapNormalisation(7.0), 1e-5);
}

TEST(Spectrum, JonswapGammaOneIsPiersonMoskowitz) {
    const Spectrum j = waves::jonswap(2.5, 9, 1.0), pm = waves::piersonMoskowitz(2.5, 9);
    for (double w : {0.3, 0.6, 0.7, 1.1, 2.0}) EXPECT_TRUE(relNear(pm(w), j(w), 1e-14));
}

TEST(Spectrum, JonswapPeriodsAgreeWithTheDnvFits) {
    // DNV-RP-C205 section 3.5: Tz / Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3 and
    // T1 / Tp = 0.7303 + 0.04936 g - 0.006556 g^2 + 0.0003610 g^3, fits for 1 <= gamma < 7 (about 0.2 % good).
    for (double g : {1.0, 2.0, 3.3, 5.0}) {
        SCOPED_TRACE(g);
        const double tp = 11;
        const Spectrum s = waves::jonswap(2, tp, g);
        const double m0 = moment(s, 0, s.peakFrequency()), m1 = moment(s, 1, s.peakFrequency()),
                     m2 = moment(s, 2, s.peakFrequency());
        EXPECT_TRUE(relNear(0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g,
                            2 * pi * std::sqrt(m0 / m2) / tp, 3e-3));
        EXPECT_TRUE(
            relNear(0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g, 2 * pi * m0 / m1 / tp, 3e-3));
    }
}

TEST(Spectrum, PiersonMoskowitzPeriodRelations) {
    // The exact PM relations Tz = 0.710371 Tp and T1 = 0.771771 Tp (commonly rounded to Tp = 1.408 Tz,
    // T1 = 1.086 Tz), found here from this file's moments.
    const double tp = 12;
    const Spectrum s = waves::piersonMoskowitz(3, tp);
    const double m0 = moment(s, 0, s.peakFrequency()), m1 = moment(s, 1, s.peakFrequency()),
                 m2 = moment(s, 2, s.peakFrequency());
    const double tz = 2 * pi * std::sqrt(m0 / m2), t1 = 2 * pi * m0 / m1;
    EXPECT_NEAR(0.710371, tz / tp, 1e-6);
    EXPECT_NEAR(0.771771, t1 / tp, 1e-6);
    EXPECT_NEAR(1.408, tp / tz, 5e-4);
    EXPECT_NEAR(1.086, t1 / tz, 5e-4);
    EXPECT_TRUE(relNear(tp, waves::peakPeriodFromTz(tz), 1e-7));
    EXPECT_TRUE(relNear(tp, waves::peakPeriodFromT1(t1), 1e-7));
}

TEST(Spectrum, BretschneiderAndIttcWithTzOrT1AreTheSpectrumOfTheEquivalentTp) {
    const double hs = 5, tp = 9;
    const Spectrum ref = waves::piersonMoskowitz(hs, tp);
    const double m0 = moment(ref, 0, ref.peakFrequency()), m1 = moment(ref, 1, ref.peakFrequency()),
                 m2 = moment(ref, 2, ref.peakFrequency());
    const double tz = 2 * pi * std::sqrt(m0 / m2), t1 = 2 * pi * m0 / m1;  // this file's, from the moments
    using P = waves::Period;
    for (const Spectrum& s :
         {waves::bretschneider(hs, P::Tp, tp), waves::bretschneider(hs, P::Tz, tz), waves::bretschneider(hs, P::T1, t1),
          waves::ittc(hs, P::Tp, tp), waves::ittc(hs, P::Tz, tz), waves::ittc(hs, P::T1, t1)}) {
        SCOPED_TRACE(s.describe());
        EXPECT_TRUE(relNear(tp, s.peakPeriod(), 1e-7));
        for (double w : {0.4, 0.6, 0.7, 1.0, 2.0}) EXPECT_TRUE(relNear(ref(w), s(w), 1e-6)) << "omega " << w;
    }
    EXPECT_EQ(waves::ittc(hs, P::Tz, tz).type(), "ITTC");
    EXPECT_EQ(waves::bretschneider(hs, P::Tz, tz).type(), "Bretschneider");
}

TEST(Spectrum, IttcMatchesItsPublishedForms) {
    const double hs = 4;
    // ITTC with Tz: S = 4 pi^3 Hs^2 / Tz^4 omega^-5 exp(-16 pi^3 / (Tz^4 omega^4)) (exact PM).
    const double tz = 7.5;
    const Spectrum z = waves::ittc(hs, waves::Period::Tz, tz);
    for (double w : {0.4, 0.6, 0.8, 1.2, 2.0}) {
        const double expected = 4 * std::pow(pi, 3) * hs * hs / std::pow(tz, 4) * std::pow(w, -5) *
                                std::exp(-16 * std::pow(pi, 3) / (std::pow(tz, 4) * std::pow(w, 4)));
        EXPECT_TRUE(relNear(expected, z(w), 1e-12)) << "omega " << w;
    }
    // ITTC 1978 with T1: S = 173 Hs^2 / T1^4 omega^-5 exp(-691 / (T1^4 omega^4)), constants rounded (exact:
    // 172.79 and 691.17), so agreement to a few 1e-3.
    const double t1 = 8;
    const Spectrum one = waves::ittc(hs, waves::Period::T1, t1);
    for (double w : {0.6, 0.7, 0.8, 1.0, 1.5}) {
        const double expected =
            173 * hs * hs / std::pow(t1, 4) * std::pow(w, -5) * std::exp(-691 / (std::pow(t1, 4) * std::pow(w, 4)));
        EXPECT_TRUE(relNear(expected, one(w), 4e-3)) << "omega " << w;
    }
}

TEST(Spectrum, WindSpeedPiersonMoskowitz) {
    const double u = 20, g = 9.81;
    const Spectrum s = waves::piersonMoskowitzFromWind(u, g);
    EXPECT_EQ(s.type(), "PiersonMoskowitz");
    EXPECT_NEAR(8.56269113149847, s.significantWaveHeight(), 1e-12);  // 0.21 U^2 / g
    EXPECT_TRUE(relNear(0.21 * u * u / g, 4 * std::sqrt(moment(s, 0, s.peakFrequency())), 1e-6));
    EXPECT_NEAR(0.4301685, s.peakFrequency(), 1e-12);  // 0.877 g / U
    EXPECT_TRUE(relNear(0.877 * g / u, argMax(s), 1e-6));
    // Pierson and Moskowitz's own form alpha g^2 omega^-5 exp(-0.74 (g / (U omega))^4), alpha = 0.0081, whose
    // Hs = 0.2092 U^2/g and omega_p = 0.8772 g/U DNV rounds: within 1 % near the peak.
    for (double w : {0.35, 0.43, 0.5, 0.7}) {
        const double original = 0.0081 * g * g * std::pow(w, -5) * std::exp(-0.74 * std::pow(g / (u * w), 4));
        EXPECT_TRUE(relNear(original, s(w), 1e-2)) << "omega " << w;
    }
    // The default g is 9.81.
    EXPECT_DOUBLE_EQ(waves::piersonMoskowitzFromWind(u).significantWaveHeight(), s.significantWaveHeight());
}

TEST(Spectrum, CustomTableIsInterpolatedLinearlyAndZeroOutside) {
    const Spectrum s = waves::customSpectrum({0.5, 1.0, 1.5}, {0, 2, 0});  // a triangle of area 1: m0 = 1, Hs = 4
    EXPECT_EQ(s.type(), "custom");
    EXPECT_DOUBLE_EQ(4.0, s.significantWaveHeight());
    EXPECT_DOUBLE_EQ(1.0, s.peakFrequency());
    EXPECT_DOUBLE_EQ(1.0, s(0.75));
    EXPECT_DOUBLE_EQ(2.0, s(1.0));
    EXPECT_DOUBLE_EQ(0.5, s(1.375));
    EXPECT_EQ(0.0, s(0.4));
    EXPECT_EQ(0.0, s(1.6));
    EXPECT_EQ(0.0, s(-1.0));
    EXPECT_TRUE(relNear(1.0, argMax(s), 1e-6));

    // An uneven table, non-zero at its ends: 4 sqrt(m0) against this file's Simpson on each segment.
    const std::vector<double> w = {0.2, 0.3, 0.55, 0.6, 0.9, 1.7, 2.5};
    const std::vector<double> d = {0.1, 0.8, 3.0, 2.9, 1.0, 0.2, 0.05};
    const Spectrum t = waves::customSpectrum(w, d);
    double m0 = 0;
    for (std::size_t i = 1; i < w.size(); ++i) m0 += simpson([&](double x) { return t(x); }, w[i - 1], w[i], 64);
    EXPECT_TRUE(relNear(4 * std::sqrt(m0), t.significantWaveHeight(), 1e-12));
    EXPECT_DOUBLE_EQ(0.55, t.peakFrequency());
    EXPECT_TRUE(relNear(0.55, argMax(t), 1e-6));
    EXPECT_DOUBLE_EQ(0.1, t(0.2));
    EXPECT_DOUBLE_EQ(0.05, t(2.5));
    EXPECT_EQ(0.0, t(2.5000001));
}

TEST(Spectrum, ZeroAtNonPositiveFrequenciesAndFiniteEverywhere) {
    for (const Spectrum& s : analyticSpectra()) {
        SCOPED_TRACE(s.describe());
        EXPECT_EQ(0.0, s(0.0));
        EXPECT_EQ(0.0, s(-2.0));
        EXPECT_EQ(0.0, s(1e-300));
        EXPECT_TRUE(std::isfinite(s(1e-3)));
        EXPECT_TRUE(std::isfinite(s(1e6)));
        EXPECT_GE(s(1e6), 0.0);
    }
}

TEST(Spectrum, FactoriesRejectBadArguments) {
    using P = waves::Period;
    EXPECT_THROW(waves::jonswap(0, 10), std::invalid_argument);
    EXPECT_THROW(waves::jonswap(4, -1), std::invalid_argument);
    EXPECT_THROW(waves::jonswap(4, 10, 0.99), std::invalid_argument);
    EXPECT_THROW(waves::jonswap(4, 10, 100.5), std::invalid_argument);
    EXPECT_THROW(waves::jonswap(4, 10, 3.3, 0), std::invalid_argument);
    EXPECT_THROW(waves::jonswap(4, 10, 3.3, 0.07, 1.5), std::invalid_argument);
    EXPECT_THROW(waves::piersonMoskowitz(std::nan(""), 10), std::invalid_argument);
    EXPECT_THROW(waves::piersonMoskowitz(4, INFINITY), std::invalid_argument);
    EXPECT_THROW(waves::piersonMoskowitzFromWind(0), std::invalid_argument);
    EXPECT_THROW(waves::piersonMoskowitzFromWind(10, -9.81), std::invalid_argument);
    EXPECT_THROW(waves::ittc(4, P::Tz, 0), std::invalid_argument);
    EXPECT_THROW(waves::bretschneider(-4, P::T1, 8), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({0.5}, {1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({0.5, 1}, {1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({1, 0.5}, {1, 1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({0.5, 0.5}, {1, 1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({-0.5, 0.5}, {1, 1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({0.5, 1}, {1, -1}), std::invalid_argument);
    EXPECT_THROW(waves::customSpectrum({0.5, 1}, {0, 0}), std::invalid_argument);
}

namespace {
// A spectrum type written here, as a new one would be (docs/waves.md "Adding a spectrum"): S = a on [w1, w2].
class BoxSpectrum : public waves::SpectrumModel {
public:
    BoxSpectrum(double a, double w1, double w2)
        : SpectrumModel("box", 4 * std::sqrt(a * (w2 - w1)), 0.5 * (w1 + w2), "box: S " + std::to_string(a)),
          a_(a),
          w1_(w1),
          w2_(w2) {}
    double density(double omega) const override { return omega >= w1_ && omega <= w2_ ? a_ : 0; }

private:
    double a_, w1_, w2_;
};
}  // namespace

TEST(Spectrum, ASpectrumTypeIsOneClassBehindTheSpectrumValue) {
    // S = 0.25 m^2 s/rad on [-1, 3] rad/s: m0 over omega > 0 is 0.75, but the Hs it was built for is 4 sqrt(1) = 4.
    const Spectrum s(std::make_shared<BoxSpectrum>(0.25, -1.0, 3.0));
    EXPECT_EQ(s.type(), "box");
    EXPECT_EQ(s(2.0), 0.25);
    EXPECT_EQ(s(3.5), 0.0);
    EXPECT_EQ(s(0.0), 0.0);  // a one-sided spectrum: nothing at omega <= 0, whatever the density says
    EXPECT_EQ(s(-0.5), 0.0);
    EXPECT_EQ(s(std::nan("")), 0.0);
    EXPECT_EQ(s.significantWaveHeight(), 4.0);
    EXPECT_EQ(s.peakFrequency(), 1.0);
    EXPECT_DOUBLE_EQ(s.peakPeriod(), 2 * pi);
    EXPECT_EQ(s.normalisation(), 1.0);
    EXPECT_EQ(s.describe(), "box: S 0.250000");
    const Spectrum copy = s;  // a value: copies evaluate the same spectrum
    EXPECT_EQ(copy(1.5), 0.25);
}

TEST(Spectrum, DescribeNamesTheTypeAndParameters) {
    EXPECT_CONTAINS(waves::jonswap(4, 10).describe(), "JONSWAP: Hs 4 m, Tp 10 s");
    EXPECT_CONTAINS(waves::jonswap(4, 10).describe(), "gamma 3.3, sigmaA 0.07, sigmaB 0.09");
    EXPECT_CONTAINS(waves::jonswap(4, 10).describe(), "normalised by 0.65576 (DNV A_gamma 0.657344)");
    EXPECT_CONTAINS(waves::piersonMoskowitz(2, 8).describe(), "PiersonMoskowitz: Hs 2 m, Tp 8 s");
    EXPECT_CONTAINS(waves::piersonMoskowitzFromWind(20).describe(), "windSpeed 20 m/s");
    EXPECT_CONTAINS(waves::piersonMoskowitzFromWind(20).describe(), "Hs 8.56269 m");
    EXPECT_CONTAINS(waves::ittc(3, waves::Period::Tz, 7).describe(), "ITTC: Hs 3 m, Tz 7 s -> Tp 9.8540");
    EXPECT_CONTAINS(waves::bretschneider(3, waves::Period::T1, 7).describe(), "Bretschneider: Hs 3 m, T1 7 s");
    EXPECT_CONTAINS(waves::customSpectrum({0.5, 1.0, 1.5}, {0, 2, 0}).describe(), "custom: 3 points");
    EXPECT_EQ(waves::jonswap(4, 10).type(), "JONSWAP");
}

// ------------------------------------------------------------------ direction weights

namespace {
SeaState seaState(double heading, double spreading) {
    SeaState s{"test", waves::piersonMoskowitz(1, 10)};
    s.heading = heading;
    s.spreading = spreading;
    s.headingWhere = {"constant/waves", 7, 7, "waves/test/heading"};
    return s;
}

void expectWeights(const std::vector<double>& expected, const std::vector<double>& actual) {
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(expected[k], actual[k], 1e-14) << "direction " << k;
}
}  // namespace

TEST(DirectionWeights, LongCrestedPutsEverythingOnTheHeading) {
    const std::vector<double> dirs = {0, 45, 90};
    expectWeights({0, 1, 0}, waves::directionWeights(seaState(45, 0), dirs));
    expectWeights({1, 0, 0}, waves::directionWeights(seaState(0, 0), dirs));
    expectWeights({0, 1, 0}, waves::directionWeights(seaState(45 + 1e-10, 0), dirs));  // within 1e-9 degrees
    expectWeights({0, 1, 0}, waves::directionWeights(seaState(405, 0), dirs));         // modulo 360
    expectWeights({0, 0, 1}, waves::directionWeights(seaState(-270, 0), dirs));
    expectWeights({1, 0}, waves::directionWeights(seaState(350, 0), {-10, 0}));
}

TEST(DirectionWeights, LongCrestedWithoutItsHeadingIsAnErrorAtTheHeading) {
    const InputError e = thrown<InputError>([] { waves::directionWeights(seaState(30, 0), {0, 45, 90}); });
    EXPECT_EQ("constant/waves", e.where().file);
    EXPECT_EQ(7, e.where().firstLine);
    EXPECT_EQ("waves/test/heading", e.where().path);
    EXPECT_CONTAINS(e.message(), "found heading 30 degrees for the long-crested sea state test");
    EXPECT_CONTAINS(e.message(), "expected one of the case's directions (0 45 90)");
    thrown<InputError>([] { waves::directionWeights(seaState(45 + 1e-8, 0), {0, 45, 90}); });
    thrown<InputError>([] { waves::directionWeights(seaState(0, 0), {}); });
}

TEST(DirectionWeights, CosineSquaredWithSOne) {
    // cos^2 at -60 -30 0 30 60: 1/4 3/4 1 3/4 1/4, sum 3; 90 degrees off gets nothing.
    expectWeights({1.0 / 12, 1.0 / 4, 1.0 / 3, 1.0 / 4, 1.0 / 12, 0},
                  waves::directionWeights(seaState(0, 1), {-60, -30, 0, 30, 60, 90}));
    // The same about heading 90, directions given in another order and beyond 360.
    expectWeights({1.0 / 3, 1.0 / 4, 1.0 / 4, 1.0 / 12, 1.0 / 12, 0},
                  waves::directionWeights(seaState(90, 1), {90, 60, 480, 390, 150, 270}));
    expectWeights({1, 0, 0, 0}, waves::directionWeights(seaState(0, 1), {0, 90, 180, 270}));
}

TEST(DirectionWeights, CosineSquaredWithSTwo) {
    // cos^4 at -60 -30 0 30 60: 1/16 9/16 1 9/16 1/16, sum 9/4.
    expectWeights({1.0 / 36, 1.0 / 4, 4.0 / 9, 1.0 / 4, 1.0 / 36},
                  waves::directionWeights(seaState(0, 2), {-60, -30, 0, 30, 60}));
    // A heading between directions: cos^4 of 15 and 45 degrees, ((1 + cos 30) / 2)^2 = (7 + 4 sqrt 3) / 16 and 1/4.
    const double c15 = (7 + 4 * std::sqrt(3.0)) / 16;
    expectWeights({c15 / (c15 + 0.25), 0.25 / (c15 + 0.25)}, waves::directionWeights(seaState(15, 2), {0, 60}));
}

TEST(DirectionWeights, AnglesWrapModulo360) {
    expectWeights({0.5, 0.5}, waves::directionWeights(seaState(350, 1), {0, 340}));
    expectWeights({0.5, 0.5, 0}, waves::directionWeights(seaState(350, 1), {0, 340, 180}));
    expectWeights({0.5, 0.5}, waves::directionWeights(seaState(-10, 1), {0, 340}));
    // cos^2(10) / (cos^2(10) + cos^2(30)) = 0.5639145222059765.
    expectWeights({0.5639145222059765, 0.4360854777940236}, waves::directionWeights(seaState(350, 1), {0, 320}));
}

TEST(DirectionWeights, LargeSpreadingDoesNotUnderflow) {
    const std::vector<double> w = waves::directionWeights(seaState(0, 1e8), {0, 1, -2});
    expectWeights({1, 0, 0}, w);
    const std::vector<double> v = waves::directionWeights(seaState(0.5, 1e8), {0, 1});
    expectWeights({0.5, 0.5}, v);
}

TEST(DirectionWeights, ShortCrestedErrors) {
    const InputError e = thrown<InputError>([] { waves::directionWeights(seaState(0, 2), {90, 180, 270}); });
    EXPECT_EQ("waves/test/heading", e.where().path);
    EXPECT_CONTAINS(e.message(), "found heading 0 degrees for the short-crested sea state test");
    EXPECT_CONTAINS(e.message(), "within 90 degrees");
    const InputError same = thrown<InputError>([] { waves::directionWeights(seaState(10, 1), {0, 360, 180}); });
    EXPECT_CONTAINS(same.message(), "found the case directions 0 and 360, which are the same direction modulo 360");
    thrown<InputError>([] { waves::directionWeights(seaState(0, 0), {0, 360}); });
    // 0 and 360 with heading 180 contribute nothing and are not an error.
    expectWeights({0, 0, 1}, waves::directionWeights(seaState(180, 1), {0, 360, 180}));
}

// ------------------------------------------------------------------ constant/waves

namespace {
const char* wavesHeader =
    "FoamFile { version 2.0; format ascii; class dictionary; location \"constant\"; object waves; }\n";

std::vector<SeaState> read(const std::string& body, std::vector<std::string>* notes = nullptr) {
    Log log;
    std::vector<SeaState> s =
        waves::readSeaStates(dict::parseString(wavesHeader + body, "constant/waves", "waves"), log);
    if (notes) *notes = log.notes();
    return s;
}

InputError readError(const std::string& body) {
    return thrown<InputError>([&] { read(body); });
}
}  // namespace

TEST(ReadSeaStates, EveryKeyword) {
    // line 2 onwards (line 1 is the header)
    std::vector<std::string> notes;
    const std::vector<SeaState> s = read(
        "storm\n"                                                                  // 2
        "{\n"                                                                      // 3
        "    spectrum   JONSWAP;\n"                                                // 4
        "    Hs         4.0;\n"                                                    // 5
        "    Tp         10.0;\n"                                                   // 6
        "    gamma      2.5;\n"                                                    // 7
        "    sigmaA     0.06;\n"                                                   // 8
        "    sigmaB     0.1;\n"                                                    // 9
        "    heading    30;\n"                                                     // 10
        "    spreading  2;\n"                                                      // 11
        "    duration   10800;\n"                                                  // 12
        "}\n"                                                                      // 13
        "swell { spectrum PiersonMoskowitz; Hs 1.5; Tp 14; heading -45; }\n"       // 14
        "wind { spectrum PiersonMoskowitz; windSpeed 20; g 9.80665; }\n"           // 15
        "bret { spectrum Bretschneider; Hs 3; Tz 7; }\n"                           // 16
        "ittc { spectrum ITTC; Hs 3; T1 7; duration 3600; }\n"                     // 17
        "ittcTp { spectrum ITTC; Hs 3; Tp 9; }\n"                                  // 18
        "tab { spectrum custom; table ((0.5 0) (1 2) (1.5 0)); spreading 0; }\n",  // 19
        &notes);
    ASSERT_EQ(7u, s.size());
    EXPECT_EQ("storm", s[0].name);
    EXPECT_EQ("JONSWAP", s[0].spectrum.type());
    EXPECT_DOUBLE_EQ(4.0, s[0].spectrum.significantWaveHeight());
    EXPECT_DOUBLE_EQ(2 * pi / 10, s[0].spectrum.peakFrequency());
    EXPECT_TRUE(relNear(waves::jonswapNormalisation(2.5, 0.06, 0.1), s[0].spectrum.normalisation(), 1e-15));
    EXPECT_DOUBLE_EQ(30, s[0].heading);
    EXPECT_DOUBLE_EQ(2, s[0].spreading);
    EXPECT_DOUBLE_EQ(10800, s[0].duration);
    EXPECT_EQ("constant/waves", s[0].where.file);
    EXPECT_EQ("waves/storm", s[0].where.path);
    EXPECT_EQ(10, s[0].headingWhere.firstLine);
    EXPECT_EQ("waves/storm/heading", s[0].headingWhere.path);
    // The JONSWAP of the file is the one built directly.
    const Spectrum direct = waves::jonswap(4, 10, 2.5, 0.06, 0.1);
    for (double w : {0.5, 0.6, 0.7}) EXPECT_DOUBLE_EQ(direct(w), s[0].spectrum(w));

    EXPECT_EQ("PiersonMoskowitz", s[1].spectrum.type());
    EXPECT_DOUBLE_EQ(1.5, s[1].spectrum.significantWaveHeight());
    EXPECT_DOUBLE_EQ(14, s[1].spectrum.peakPeriod());
    EXPECT_DOUBLE_EQ(-45, s[1].heading);
    EXPECT_EQ(0, s[1].spreading);
    EXPECT_EQ(0, s[1].duration);

    EXPECT_DOUBLE_EQ(0.21 * 400 / 9.80665, s[2].spectrum.significantWaveHeight());
    EXPECT_DOUBLE_EQ(0.877 * 9.80665 / 20, s[2].spectrum.peakFrequency());
    EXPECT_EQ(0, s[2].heading);
    EXPECT_EQ(14, s[1].headingWhere.firstLine);
    EXPECT_EQ(15, s[2].headingWhere.firstLine);  // not given: the dictionary

    EXPECT_EQ("Bretschneider", s[3].spectrum.type());
    EXPECT_DOUBLE_EQ(waves::peakPeriodFromTz(7), s[3].spectrum.peakPeriod());
    EXPECT_EQ("ITTC", s[4].spectrum.type());
    EXPECT_DOUBLE_EQ(waves::peakPeriodFromT1(7), s[4].spectrum.peakPeriod());
    EXPECT_DOUBLE_EQ(3600, s[4].duration);
    EXPECT_DOUBLE_EQ(9, s[5].spectrum.peakPeriod());

    EXPECT_EQ("custom", s[6].spectrum.type());
    EXPECT_DOUBLE_EQ(4, s[6].spectrum.significantWaveHeight());
    EXPECT_DOUBLE_EQ(1, s[6].spectrum(0.75));

    // Every default is noted; what was given is not.
    std::string all;
    for (const std::string& n : notes) all += n + "\n";
    EXPECT_CONTAINS(all, "waves/swell: spreading not given, long-crested (spreading 0)");
    EXPECT_CONTAINS(all, "waves/swell: duration not given, no most probable maximum");
    EXPECT_CONTAINS(all, "waves/wind: heading not given, using the default 0 degrees");
    EXPECT_EQ(std::string::npos, all.find("waves/storm"));
    EXPECT_EQ(std::string::npos, all.find("waves/wind: g"));
}

TEST(ReadSeaStates, DefaultsAreNoted) {
    std::vector<std::string> notes;
    const std::vector<SeaState> s = read(
        "storm { spectrum JONSWAP; Hs 4; Tp 10; }\n"
        "breeze { spectrum PiersonMoskowitz; windSpeed 10; }\n",
        &notes);
    ASSERT_EQ(2u, s.size());
    for (double w : {0.5, 0.63, 0.7}) EXPECT_DOUBLE_EQ(waves::jonswap(4, 10)(w), s[0].spectrum(w));
    EXPECT_DOUBLE_EQ(waves::piersonMoskowitzFromWind(10, 9.81).significantWaveHeight(),
                     s[1].spectrum.significantWaveHeight());
    std::string all;
    for (const std::string& n : notes) all += n + "\n";
    for (const char* expected : {"waves/storm: gamma not given, using the default 3.3",
                                 "waves/storm: sigmaA not given, using the default 0.07",
                                 "waves/storm: sigmaB not given, using the default 0.09",
                                 "waves/storm: heading not given, using the default 0 degrees",
                                 "waves/storm: spreading not given, long-crested", "waves/storm: duration not given",
                                 "waves/breeze: g not given, using the default 9.81"})
        EXPECT_CONTAINS(all, expected);
    // The overload without notes reads the same.
    EXPECT_EQ(2u, waves::readSeaStates(dict::parseString(std::string(wavesHeader) +
                                                             "storm { spectrum JONSWAP; Hs 4; "
                                                             "Tp 10; }\nb { spectrum ITTC; Hs 1; Tz 5; }\n",
                                                         "constant/waves", "waves"))
                      .size());
}

TEST(ReadSeaStates, Errors) {
    struct Case {
        const char* body;
        int line;
        const char* path;
        const char* message;
    };
    // Line 1 is the header; each body starts on line 2.
    const Case cases[] = {
        {"storm { spectrum JONSWAP; Tp 10; }\n", 2, "", "keyword Hs is undefined in dictionary waves/storm"},
        {"storm { spectrum JONSWAP; Hs 4; }\n", 2, "", "keyword Tp is undefined in dictionary waves/storm"},
        {"storm { spectrum PiersonMoskowitz; Tp 10; }\n", 2, "",
         "keyword Hs is undefined in dictionary waves/storm (a PiersonMoskowitz sea state needs Hs and Tp, or "
         "windSpeed)"},
        {"storm { spectrum ITTC; Hs 3; }\n", 2, "",
         "keyword Tp is undefined in dictionary waves/storm (a ITTC sea state needs Hs and exactly one of Tp, Tz, T1)"},
        {"storm { Hs 4; Tp 10; }\n", 2, "", "keyword spectrum is undefined in dictionary waves/storm"},
        {"storm\n{\n    spectrum JONSWAP;\n    Hs 4;\n    Tp -10;\n}\n", 6, "waves/storm/Tp",
         "found -10, expected a positive peak period Tp (s)"},
        {"storm { spectrum JONSWAP; Hs 0; Tp 10; }\n", 2, "waves/storm/Hs",
         "found 0, expected a positive significant wave height Hs (m)"},
        {"storm { spectrum JONSWAP; Hs nan; Tp 10; }\n", 2, "waves/storm/Hs", "found nan, expected a positive"},
        {"s { spectrum Bretschneider; Hs 2;\n Tz -7; }\n", 3, "waves/s/Tz",
         "found -7, expected a positive mean zero-upcrossing period Tz (s)"},
        {"s { spectrum ITTC; Hs 2; T1 0; }\n", 2, "waves/s/T1", "found 0, expected a positive mean period T1 (s)"},
        {"s { spectrum ITTC; Hs 2; Tp 9;\n Tz 7; }\n", 3, "waves/s/Tz",
         "found Tz together with Tp, expected exactly one of Tp, Tz or T1"},
        {"storm { spectrum Jonswap; Hs 4; Tp 10; }\n", 2, "waves/storm/spectrum",
         "found the unknown spectrum type 'Jonswap', expected one of: JONSWAP, PiersonMoskowitz, Bretschneider, ITTC, "
         "custom"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10;\n Hz 4; }\n", 3, "waves/storm/Hz",
         "found the unknown keyword Hz, expected one of: spectrum, heading, spreading, duration, Hs, Tp, gamma, "
         "sigmaA, sigmaB"},
        {"storm { spectrum PiersonMoskowitz; Hs 4; Tp 10;\n gamma 3.3; }\n", 3, "waves/storm/gamma",
         "found the unknown keyword gamma, expected one of: spectrum, heading, spreading, duration, Hs, Tp, "
         "windSpeed, g"},
        {"storm { spectrum custom; Hs 4; table ((1 1) (2 1)); }\n", 2, "waves/storm/Hs",
         "found the unknown keyword Hs"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10;\n gamma 0.9; }\n", 3, "waves/storm/gamma",
         "found gamma 0.9, expected a peak enhancement factor 1 <= gamma <= 100"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; gamma 101; }\n", 2, "waves/storm/gamma", "found gamma 101, expected"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; sigmaA 0; }\n", 2, "waves/storm/sigmaA",
         "found 0, expected a positive"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; sigmaB 2; }\n", 2, "waves/storm/sigmaB",
         "found sigmaB 2, expected a peak width 0 < sigma <= 1"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; heading inf; }\n", 2, "waves/storm/heading",
         "found inf, expected a number (finite)"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; spreading -1; }\n", 2, "waves/storm/spreading",
         "found -1, expected a non-negative spreading exponent"},
        {"storm { spectrum JONSWAP; Hs 4; Tp 10; duration 0; }\n", 2, "waves/storm/duration",
         "found 0, expected a positive duration (s)"},
        {"w { spectrum PiersonMoskowitz; windSpeed 20; Hs 4; }\n", 2, "waves/w/Hs",
         "found Hs together with windSpeed, expected either Hs and Tp or windSpeed"},
        {"w { spectrum PiersonMoskowitz; Hs 4; Tp 8; g 9.8; }\n", 2, "waves/w/g", "found g without windSpeed"},
        {"w { spectrum PiersonMoskowitz; windSpeed -3; }\n", 2, "waves/w/windSpeed",
         "found -3, expected a positive wind speed at 19.5 m (m/s)"},
        {"tab { spectrum custom;\n table ((0.5 0)\n (1 2)\n (0.8 1)); }\n", 5, "waves/tab/table[2][0]",
         "found omega 0.8 after 1, expected strictly increasing frequencies"},
        {"tab { spectrum custom; table ((0.5 0) (0.5 1)); }\n", 2, "waves/tab/table[1][0]",
         "expected strictly increasing frequencies"},
        {"tab { spectrum custom; table ((-0.5 0) (0.5 1)); }\n", 2, "waves/tab/table[0][0]",
         "found -0.5, expected a frequency omega >= 0 rad/s"},
        {"tab { spectrum custom; table ((0.5 0) (1 -2)); }\n", 2, "waves/tab/table[1][1]",
         "found -2, expected a spectral density S >= 0 m^2 s/rad"},
        {"tab { spectrum custom; table ((0.5 0 1) (1 2)); }\n", 2, "waves/tab/table[0][2]",
         "expected ')' to close the table row (omega S)"},
        {"tab { spectrum custom; table ((0.5 1)); }\n", 2, "waves/tab/table",
         "found a table of 1 rows, expected at least two rows (omega S)"},
        {"tab { spectrum custom; table ((0.5 0) (1 0)); }\n", 2, "waves/tab/table",
         "found a table with S = 0 everywhere"},
        {"tab { spectrum custom; }\n", 2, "", "keyword table is undefined in dictionary waves/tab"},
        {"storm 4;\n", 2, "waves/storm", "expected a sub-dictionary { ... }"},
        {"", 1, "waves", "found no sea state, expected one sub-dictionary per sea state"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.body);
        const InputError e = readError(c.body);
        EXPECT_EQ("constant/waves", e.where().file);
        EXPECT_EQ(c.line, e.where().firstLine);
        EXPECT_EQ(c.path, e.where().path);
        EXPECT_CONTAINS(e.message(), c.message);
    }
}

TEST(ReadSeaStates, NameMustBeAFolderName) {
    const InputError e =
        readError("ok { spectrum JONSWAP; Hs 4; Tp 10; }\nbad/name { spectrum JONSWAP; Hs 4; Tp 10; }\n");
    EXPECT_EQ(3, e.where().firstLine);
    EXPECT_CONTAINS(e.message(), "found the sea state name 'bad/name', expected letters, digits");
    thrown<InputError>([] { read(".hidden { spectrum JONSWAP; Hs 4; Tp 10; }\n"); });
    EXPECT_EQ("North-Sea_1.5", read("North-Sea_1.5 { spectrum JONSWAP; Hs 4; Tp 10; }\n")[0].name);
}

TEST(ReadSeaStates, HeaderClassIsChecked) {
    const InputError e = thrown<InputError>([] {
        waves::readSeaStates(
            dict::parseString("FoamFile { version 2.0; format ascii; class bodies; object waves; }\nstorm { spectrum "
                              "JONSWAP; Hs 4; Tp 10; }\n",
                              "constant/waves", "waves"));
    });
    EXPECT_CONTAINS(e.message(), "found class bodies, expected class dictionary");
}
