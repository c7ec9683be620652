// The manual's non-dimensionalisation and the first column's conversion, with numbers worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "WamitTestSupport.hpp"
#include "importers/wamit/FrequencyColumn.hpp"
#include "importers/wamit/Nondimensional.hpp"
#include "importers/wamit/RunConfig.hpp"

using namespace ofreq;
using namespace ofreq::import::wamit;

TEST(Modes, SixPerBodyRotationsFourToSix) {
    EXPECT_EQ(bodyOfMode(1), 0);
    EXPECT_EQ(bodyOfMode(6), 0);
    EXPECT_EQ(bodyOfMode(7), 1);
    EXPECT_EQ(dofOfMode(9), Dof::heave);  // body 2 heave
    EXPECT_EQ(dofOfMode(11), Dof::pitch);
    EXPECT_FALSE(isRotationalMode(3));
    EXPECT_TRUE(isRotationalMode(4));
    EXPECT_TRUE(isRotationalMode(12));
    EXPECT_FALSE(isRotationalMode(7));
}

TEST(Nondimensional, ExponentsCountTheRotationalModes) {
    // Added mass and damping: k = 3, 4, 5; restoring: 2, 3, 4; excitation: m = 2, 3 (WAMIT manual).
    EXPECT_EQ(addedMassExponent(1, 1), 3);
    EXPECT_EQ(addedMassExponent(1, 5), 4);
    EXPECT_EQ(addedMassExponent(6, 2), 4);
    EXPECT_EQ(addedMassExponent(4, 6), 5);
    EXPECT_EQ(addedMassExponent(3, 11), 4);  // body 1 heave with body 2 pitch
    EXPECT_EQ(restoringExponent(3, 3), 2);
    EXPECT_EQ(restoringExponent(3, 5), 3);
    EXPECT_EQ(restoringExponent(5, 5), 4);
    EXPECT_EQ(excitationExponent(3), 2);
    EXPECT_EQ(excitationExponent(4), 3);
    EXPECT_EQ(excitationExponent(10), 3);
}

TEST(Nondimensional, FactorsWithRhoGAndULen) {
    const Scales s{1000, 10, 2};
    EXPECT_DOUBLE_EQ(addedMassFactor(s, 1, 1), 8000);      // 1000 * 2^3
    EXPECT_DOUBLE_EQ(addedMassFactor(s, 4, 4), 32000);     // 1000 * 2^5
    EXPECT_DOUBLE_EQ(dampingFactor(s, 4, 4, 0.5), 16000);  // 1000 * 0.5 * 2^5
    EXPECT_DOUBLE_EQ(dampingFactor(s, 2, 6, 3.0), 48000);  // 1000 * 3 * 2^4
    EXPECT_DOUBLE_EQ(excitationFactor(s, 1), 40000);       // 1000 * 10 * 2^2
    EXPECT_DOUBLE_EQ(excitationFactor(s, 5), 80000);       // 1000 * 10 * 2^3
    EXPECT_DOUBLE_EQ(restoringFactor(s, 3, 3), 40000);     // 1000 * 10 * 2^2
    EXPECT_DOUBLE_EQ(restoringFactor(s, 3, 5), 80000);     // 1000 * 10 * 2^3
    EXPECT_DOUBLE_EQ(restoringFactor(s, 4, 4), 160000);    // 1000 * 10 * 2^4
}

TEST(FrequencyColumn, PeriodFrequencyAndWavenumber) {
    const Scales s{1025, 9.8, 2};
    EXPECT_DOUBLE_EQ(FrequencyColumn(1).omega(2.0, s), M_PI);  // 2 pi / T
    EXPECT_DOUBLE_EQ(FrequencyColumn(1).omega(8.0, s), M_PI / 4);
    EXPECT_DOUBLE_EQ(FrequencyColumn(2).omega(0.7, s), 0.7);
    // K L = 0.5 with L = 2: K = 0.25 1/m, omega = sqrt(g K) = sqrt(2.45).
    EXPECT_DOUBLE_EQ(FrequencyColumn(3).omega(0.5, s), std::sqrt(2.45));
}

TEST(RunConfig, KeysValuesAndComments) {
    RunConfig c;
    parseRunConfig(
        "rm3.cfg header line\n IPERIN=2     (input frequencies in radians per second)\n"
        "ipEROUT = 2\nUSERID_PATH=c:\\WAMITv63\nIRR(1)=1\nnot a setting\n",
        "x.cfg", c);
    EXPECT_EQ(c.integer("IPERIN"), 2);
    EXPECT_EQ(c.integer("IPEROUT"), 2);
    EXPECT_EQ(c.integer("IRR(1)"), 1);
    EXPECT_FALSE(c.integer("IALTFRC"));
    EXPECT_EQ(c.values.at("USERID_PATH").text, "c:\\WAMITv63");
    EXPECT_EQ(c.values.at("IPEROUT").line, 3);
    RunConfig bad;
    parseRunConfig("\nIPEROUT=two\n", "y.cfg", bad);
    const std::string e = wamittest::inputError([&] { bad.integer("IPEROUT"); });
    EXPECT_CONTAINS(e, "y.cfg:2: found IPEROUT=two, expected an integer");
}

TEST(FrequencyColumn, IperoutThenIperioThenPeriods) {
    RunConfig both, v6, none, inOnly, four;
    parseRunConfig("IPERIO=1\nIPEROUT=2\n", "a.cfg", both);
    parseRunConfig("IPERIO=2\n", "b.cfg", v6);
    parseRunConfig("IPERIN=2\n", "c.cfg", inOnly);  // IPERIN alone: the outputs are still periods (rm3.cfg)
    parseRunConfig("IPEROUT=4\n", "d.cfg", four);
    EXPECT_EQ(frequencyColumn(both).iperout(), 2);
    EXPECT_EQ(frequencyColumn(v6).iperout(), 2);
    EXPECT_EQ(frequencyColumn(none).iperout(), 1);
    EXPECT_EQ(frequencyColumn(inOnly).iperout(), 1);
    EXPECT_CONTAINS(wamittest::inputError([&] { frequencyColumn(four); }), "d.cfg:1: found IPEROUT=4");
}
