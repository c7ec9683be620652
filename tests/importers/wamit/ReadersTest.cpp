// The numeric-file readers and the conversion of one line of each kind, checked against the manual's
// formulas worked by hand: A = Abar rho L^k, B = Bbar rho omega L^k, X = Xbar rho g L^m, C = Cbar rho g L^k.
#include <gtest/gtest.h>

#include <cmath>

#include "WamitTestSupport.hpp"
#include "importers/wamit/BodySplit.hpp"
#include "importers/wamit/ExcitationFile.hpp"
#include "importers/wamit/FrequencyGrid.hpp"
#include "importers/wamit/HydrostaticFile.hpp"
#include "importers/wamit/RadiationFile.hpp"

using namespace ofreq;
using namespace ofreq::import::wamit;
using wamittest::inputError;

namespace {

// A one-body run at two periods, 2 s and 4 s (listed in that order, so decreasing frequency), one heading.
const char* const run1 =
    " -1.000000E+00     1     1  9.000000E+00\n"  // zero frequency: skipped
    "  0.000000E+00     1     1  8.000000E+00\n"  // infinite frequency: skipped
    "  2.000000E+00     1     1  2.000000E+00  5.000000E-01\n"
    "  2.000000E+00     3     5  1.500000E+00  2.500000E-01\n"
    "  2.000000E+00     6     6  0.000000E+00  0.000000E+00\n"
    "  4.000000E+00     1     1  3.000000E+00  1.000000E-01\n"
    "  4.000000E+00     3     5  1.000000E+00  2.000000E-01\n"
    "  4.000000E+00     6     6  0.000000E+00  0.000000E+00\n";
std::string rows3(double T) {
    std::string s;
    for (int i = 1; i <= 6; ++i) {
        const double re = i == 4 ? 0.3 : 0.01 * i * T, im = i == 4 ? -0.4 : 0;
        s += "  " + std::to_string(T) + "  3.000000E+01  " + std::to_string(i) + "  0 0  " + std::to_string(re) + "  " +
             std::to_string(im) + "\n";
    }
    return s;
}
std::string hst1() {
    std::string s;
    for (int i = 1; i <= 6; ++i)
        for (int j = 1; j <= 6; ++j)
            s += std::to_string(i) + " " + std::to_string(j) + " " + (i == 3 && j == 5 ? "0.75" : "0") + "\n";
    return s;
}

}  // namespace

TEST(RadiationFile, LimitsAreKeptApartAndUnwrittenPairsAreZero) {
    wamittest::TempDir d;
    const RadiationData r = readRadiationFile(d.file("b.1", run1), FrequencyColumn(1), 0);
    EXPECT_EQ(r.modes, 6);
    ASSERT_EQ(r.blocks.size(), 2u);
    ASSERT_EQ(r.limits.size(), 2u);
    EXPECT_EQ(r.pairs, 3u);
    EXPECT_EQ(r.blocks[0].abar(2, 4), 1.5);
    EXPECT_EQ(r.blocks[0].bbar(2, 4), 0.25);
    EXPECT_EQ(r.blocks[0].abar(4, 2), 0);  // not written: zero, not the transpose
    EXPECT_EQ(r.limits[0].abar(0, 0), 9);
    // A block with a pair the first does not have: a damaged file.
    const std::string extra = std::string(run1) + "  4.000000E+00     2     2  1.000000E+00  1.000000E+00\n";
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("a.1", extra), FrequencyColumn(1), 0); }),
                    "a.1:9: found (I,J) = (2,2) for period 4.000000E+00 s (lines 6-9), expected only the 3 of the "
                    "first period (lines 3-5)");
    // A truncated last block.
    const std::string cut = std::string(run1).substr(0, std::string(run1).rfind("  4.000000E+00     6     6"));
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("c.1", cut), FrequencyColumn(1), 0); }),
                    "c.1:7: found no (I,J) = (6,6) row for period 4.000000E+00 s (lines 6-7), expected the 3 of the "
                    "first period (lines 3-5) (a truncated or damaged file?)");
}

TEST(RadiationFile, ModeCountMustBeSixPerBody) {
    wamittest::TempDir d;
    const std::string five = "  2.0  1  1  1.0  1.0\n  2.0  5  5  1.0  1.0\n";
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("f.1", five), FrequencyColumn(1), 0); }),
                    "f.1:2: found modes up to 5, expected a multiple of 6");
    const std::string six = "  2.0  1  1  1.0  1.0\n  2.0  6  6  1.0  1.0\n";
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("g.1", six), FrequencyColumn(1), 12); }),
                    "g.1:2: found modes up to 6, expected 12 (6 per body for the 2 bodies of -bodies)");
}

TEST(RadiationFile, ModeIndexBeyondWhatTheRowsCouldFillIsRefusedBeforeAllocating) {
    // Found by fuzzWamitRadiation: one row with I = 60000 asked for two 60000 x 60000 matrices (57 GB).
    wamittest::TempDir d;
    const std::string huge = " -0.  6000E+01       1  3.9 -0.5\n  2.0  6  6  1.0  1.0\n";
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("h.1", huge), FrequencyColumn(1), 0); }),
                    "h.1:1: found modes up to 60000 in 2 rows (60000^2 x 2 frequency blocks entries), expected at most "
                    "1048704 (2^20 plus 64 per row, at most 2^28)");
    // 6 x 70 = 420 modes: 420^2 = 176400 entries for one row fits the floor; at 2 blocks of 2 rows too.
    const std::string fits = "  2.0  1  1  1.0  1.0\n  2.0  420  420  1.0  1.0\n";
    EXPECT_EQ(readRadiationFile(d.file("i.1", fits), FrequencyColumn(1), 0).modes, 420);
    // 6 x 171 = 1026 modes: 1026^2 = 1052676 entries in one block is past 2^20 + 64 x 1.
    const std::string past = "  2.0  1026  1026  1.0  1.0\n";
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("j.1", past), FrequencyColumn(1), 0); }),
                    "j.1:1: found modes up to 1026 in 1 rows (1026^2 x 1 frequency blocks entries)");
}

TEST(RadiationFile, HeaderLineIsSkippedAndOnlyOne) {
    wamittest::TempDir d;
    const std::string data = "  2.0  1  1  1.5  0.5\n  2.0  6  6  2.5  0.25\n";
    const RadiationData plain = readRadiationFile(d.file("p.1", data), FrequencyColumn(1), 0);
    const RadiationData headed =
        readRadiationFile(d.file("h.1", " WAMIT Numeric Output -- Filename  h.1     06-Dec-2016  20:06:05\n" + data),
                          FrequencyColumn(1), 0);
    EXPECT_EQ(plain.headerLines, 0);
    EXPECT_EQ(headed.headerLines, 1);
    EXPECT_EQ(plain.blocks[0].abar, headed.blocks[0].abar);
    EXPECT_EQ(plain.blocks[0].bbar, headed.blocks[0].bbar);
    EXPECT_CONTAINS(
        inputError([&] { readRadiationFile(d.file("x.1", "header\nheader two\n" + data), FrequencyColumn(1), 0); }),
        "x.1:2: found 2 fields, expected 4 or 5");
}

TEST(RadiationFile, MalformedRowsNameTheirLine) {
    wamittest::TempDir d;
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("a.1", "  2.0  1  1  1.5\n"), FrequencyColumn(1), 0); }),
                    "a.1:1: found 4 fields, expected 5 (PER I J Abar(I,J) Bbar(I,J)): only the zero- and "
                    "infinite-frequency rows");
    EXPECT_CONTAINS(
        inputError([&] { readRadiationFile(d.file("b.1", "  2.0  1  1  nan  1\n"), FrequencyColumn(1), 0); }),
        "b.1:1: found 'nan' in field 4, expected a finite number");
    EXPECT_CONTAINS(
        inputError([&] { readRadiationFile(d.file("c.1", "  2.0  1.5  1  1  1\n"), FrequencyColumn(1), 0); }),
        "c.1:1: found 1.5 as I (field 2), expected an integer");
    EXPECT_CONTAINS(inputError([&] {
                        readRadiationFile(d.file("d.1", "2.0 6 6 1 1\n3.0 6 6 1 1\n2.0 6 6 1 1\n"), FrequencyColumn(1),
                                          0);
                    }),
                    "d.1:3: found period 2.0 s again (its rows began at line 1)");
    EXPECT_CONTAINS(inputError([&] { readRadiationFile(d.file("e.1", ""), FrequencyColumn(1), 0); }),
                    "e.1: found no data lines");
}

TEST(Conversion, OneBodyLineByLineAgainstHandCalculation) {
    wamittest::TempDir d;
    const import::TextFile f1 = d.file("r.1", run1), f3 = d.file("r.3", rows3(2.0) + rows3(4.0)),
                           fh = d.file("r.hst", hst1());
    const FrequencyColumn col(1);
    const Scales s{1000, 9.8, 2};
    const RadiationData r = readRadiationFile(f1, col, 0);
    const ExcitationData x = readExcitationFile(f3, col, 6, "the 6 modes of r.1");
    const HydrostaticData h = readHydrostaticFile(fh, 6, "the 6 modes of r.1");
    const FrequencyGrid g = makeFrequencyGrid(f1, r, f3, x, col, s);
    ASSERT_EQ(g.omega.size(), 2u);
    EXPECT_TRUE(g.fileOrderDecreasing);
    EXPECT_DOUBLE_EQ(g.omega[0], M_PI / 2);  // T = 4 s first
    EXPECT_DOUBLE_EQ(g.omega[1], M_PI);
    const std::vector<HydroDatabase> db =
        splitIntoBodies(r, x, h, g, s, BodyLayout{{"box"}, {Vector3(1, 2, 3)}}, {"program WAMIT"});
    ASSERT_EQ(db.size(), 1u);
    const HydroDatabase& b = db[0];
    EXPECT_EQ(b.referencePoint, Vector3(1, 2, 3));
    EXPECT_EQ(b.directions, std::vector<double>{30});
    // T = 2 s (omega = pi, index 1): A11 = 2 * 1000 * 2^3, B11 = 0.5 * 1000 * pi * 2^3,
    // A35 = 1.5 * 1000 * 2^4 (heave-pitch: k = 4), B35 = 0.25 * 1000 * pi * 2^4.
    EXPECT_DOUBLE_EQ(b.addedMass[1](0, 0), 16000);
    EXPECT_DOUBLE_EQ(b.damping[1](0, 0), 4000 * M_PI);
    EXPECT_DOUBLE_EQ(b.addedMass[1](2, 4), 24000);
    EXPECT_DOUBLE_EQ(b.damping[1](2, 4), 4000 * M_PI);
    EXPECT_EQ(b.addedMass[1](4, 2), 0);
    // T = 4 s (omega = pi/2, index 0): A11 = 3 * 8000, B11 = 0.1 * 1000 * pi/2 * 8.
    EXPECT_DOUBLE_EQ(b.addedMass[0](0, 0), 24000);
    EXPECT_DOUBLE_EQ(b.damping[0](0, 0), 400 * M_PI);
    // Roll excitation Xbar = 0.3 - 0.4i: X4 = Xbar * 1000 * 9.8 * 2^3 = 23520 - 31360i N m/m (same at both periods).
    EXPECT_NEAR(b.excitation[0](3, 1).real(), 23520, 1e-9);
    EXPECT_NEAR(b.excitation[0](3, 1).imag(), -31360, 1e-9);
    // Surge at T = 4 s: Xbar = 0.04, X1 = 0.04 * 1000 * 9.8 * 2^2 = 1568 N/m.
    EXPECT_NEAR(b.excitation[0](0, 0).real(), 1568, 1e-9);
    // C35 = 0.75 * 1000 * 9.8 * 2^3 = 58800 N; every other entry zero.
    EXPECT_DOUBLE_EQ(b.hydrostaticStiffness(2, 4), 58800);
    EXPECT_EQ(b.hydrostaticStiffness.cwiseAbs().sum(), 58800);
    EXPECT_TRUE(b.crossBody.empty());
}

TEST(FrequencyGrid, NonMonotonicAndInconsistentGridsAreRefused) {
    wamittest::TempDir d;
    const FrequencyColumn col(1);
    const Scales s;
    const auto blocks = [](std::initializer_list<double> periods) {
        std::string t;
        for (double T : periods) t += std::to_string(T) + " 1 1 1 1\n" + std::to_string(T) + " 6 6 1 1\n";
        return t;
    };
    const auto rows = [&](std::initializer_list<double> periods) {
        std::string t;
        for (double T : periods) t += rows3(T);
        return t;
    };
    {
        const import::TextFile f1 = d.file("n.1", blocks({1, 2, 1.5})), f3 = d.file("n.3", rows({1, 2, 1.5}));
        const RadiationData r = readRadiationFile(f1, col, 0);
        const ExcitationData x = readExcitationFile(f3, col, 6, "the 6 modes");
        EXPECT_CONTAINS(inputError([&] { makeFrequencyGrid(f1, r, f3, x, col, s); }),
                        "n.1:5: found period 1.500000 s after 2.000000 and 1.000000, expected a monotonic grid");
    }
    {
        const import::TextFile f1 = d.file("i.1", blocks({1, 2, 3})), f3 = d.file("i.3", rows({1, 2.5, 3}));
        const RadiationData r = readRadiationFile(f1, col, 0);
        const ExcitationData x = readExcitationFile(f3, col, 6, "the 6 modes");
        EXPECT_CONTAINS(inputError([&] { makeFrequencyGrid(f1, r, f3, x, col, s); }),
                        "i.3:7: found period 2.500000 s as the 2nd period, expected 2.000000 as in i.1:3");
    }
    {
        const import::TextFile f1 = d.file("s.1", blocks({1, 2, 3})), f3 = d.file("s.3", rows({1, 2}));
        const RadiationData r = readRadiationFile(f1, col, 0);
        const ExcitationData x = readExcitationFile(f3, col, 6, "the 6 modes");
        EXPECT_CONTAINS(inputError([&] { makeFrequencyGrid(f1, r, f3, x, col, s); }),
                        "s.3:12: found 2 periods, expected the 3 of s.1");
    }
}

TEST(ExcitationFile, TruncatedAndInconsistentBlocks) {
    wamittest::TempDir d;
    const FrequencyColumn col(1);
    std::string two = rows3(2.0) + rows3(4.0);
    const std::string cut = two.substr(0, two.rfind("  4.0"));  // the last period loses mode 6
    EXPECT_CONTAINS(inputError([&] { readExcitationFile(d.file("t.3", cut), col, 6, "the 6 modes of t.1"); }),
                    "t.3:11: found no mode 6 for period 4.000000 s heading 3.000000E+01");
    EXPECT_CONTAINS(inputError([&] { readExcitationFile(d.file("m.3", rows3(2.0)), col, 12, "the 12 modes of m.1"); }),
                    "m.3:6: found modes up to 6, expected the 12 modes of m.1");
    std::string later = rows3(4.0);
    for (std::size_t at; (at = later.find("3.000000E+01")) != std::string::npos;) later.replace(at, 12, "6.000000E+01");
    EXPECT_CONTAINS(inputError([&] { readExcitationFile(d.file("h.3", rows3(2.0) + later), col, 6, "the 6 modes"); }),
                    "h.3:7: found heading 6.000000E+01 for period 4.000000 s, expected heading 3.000000E+01, the "
                    "headings of the first period in the same order");
}

TEST(ExcitationFile, ModeCountBeyondWhatTheRowsCouldFillIsRefusedBeforeAllocating) {
    // 6000 modes in 200 one-row (period, heading) blocks: 1.2e6 entries > 2^20 + 64 x 200 = 1061376.
    wamittest::TempDir d;
    std::string rows;
    for (int h = 0; h < 200; ++h) rows += "  2.0  " + std::to_string(h) + "  6000  1 0 1 0\n";
    EXPECT_CONTAINS(inputError([&] { readExcitationFile(d.file("x.3", rows), FrequencyColumn(1), 6000, "6000"); }),
                    "x.3:1: found modes up to 6000 in 200 rows (6000 x 200 period-heading blocks entries), expected "
                    "at most 1061376");
    // 100 blocks (6e5 entries) are allowed.
    rows.clear();
    for (int h = 0; h < 100; ++h) rows += "  2.0  " + std::to_string(h) + "  6000  1 0 1 0\n";
    EXPECT_EQ(readExcitationFile(d.file("y.3", rows), FrequencyColumn(1), 6000, "6000").headings.size(), 100u);
}

TEST(HydrostaticFile, EveryPairOnceAndFinite) {
    wamittest::TempDir d;
    const HydrostaticData h =
        readHydrostaticFile(d.file("a.hst", " WAMIT -- Force Output File -- a.hst\n" + hst1()), 6, "6");
    EXPECT_EQ(h.headerLines, 1);
    EXPECT_EQ(h.cbar(2, 4), 0.75);
    std::string t = hst1();
    const std::string truncated = t.substr(0, t.rfind("6 6"));
    EXPECT_CONTAINS(inputError([&] { readHydrostaticFile(d.file("b.hst", truncated), 6, "the 6 modes of b.1"); }),
                    "b.hst:35: found no (I,J) = (6,6) row, expected all 36 mode pairs of the 6 modes of b.1");
    std::string withNan = t;
    withNan.replace(withNan.find("0.75"), 4, "NaN");
    EXPECT_CONTAINS(inputError([&] { readHydrostaticFile(d.file("c.hst", withNan), 6, "6"); }),
                    "c.hst:17: found 'NaN' in field 3, expected a finite number");
    EXPECT_CONTAINS(inputError([&] { readHydrostaticFile(d.file("e.hst", t + "7 1 0\n"), 6, "the 6 modes of e.1"); }),
                    "e.hst:37: found mode 7, expected at most the 6 modes of e.1");
}
