// core/: the Log every module reports to, the one number formatter and the one FoamFile header.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/FoamHeader.hpp"
#include "core/Log.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {
namespace {

TEST(Log, KeepsTheOrderInWhichThingsWereSaidAndMarksWarnings) {
    Log a;
    a.note("controlDict: directions not given, using the default (0)");
    a.warning("degrees expected; these look like radians");
    Log b;
    b.note("constant/power: rho not given, using 1025 kg/m^3");
    a.append(b);
    std::ostringstream out;
    a.print(out);
    EXPECT_EQ(out.str(),
              "controlDict: directions not given, using the default (0)\n"
              "warning: degrees expected; these look like radians\n"
              "constant/power: rho not given, using 1025 kg/m^3\n");
    EXPECT_EQ(a.notes().size(), 2u);
    ASSERT_EQ(a.warnings().size(), 1u);
    EXPECT_EQ(a.warnings()[0], "degrees expected; these look like radians");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(Log().empty());
}

// formatG and formatE replace the local snprintf formatters: the C library's printf is their specification.
TEST(NumberFormat, FormatGAndFormatEWriteWhatPrintfWrites) {
    const double values[] = {0.0,
                             -0.0,
                             1e-8,
                             1e8,
                             1e14,
                             1e-14,
                             0.1,
                             2.5e-5,
                             123456789012.0,
                             -3.14159265358979,
                             6.02214076e23,
                             1.0 / 3.0,
                             5e-324,
                             1.7976931348623157e308,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
    for (double x : values)
        for (int p : {2, 3, 4, 6, 10, 12, 17}) {
            char g[64], e[64], format[16];
            std::snprintf(format, sizeof format, "%%.%dg", p);
            std::snprintf(g, sizeof g, format, x);
            std::snprintf(format, sizeof format, "%%.%de", p);
            std::snprintf(e, sizeof e, format, x);
            EXPECT_EQ(formatG(x, p), g) << x << " %." << p << "g";
            EXPECT_EQ(formatE(x, p), e) << x << " %." << p << "e";
        }
    EXPECT_EQ(formatG(-0.0, 10), "-0");  // a message keeps the sign printf shows; an output file drops it
    EXPECT_EQ(formatNumber(-0.0, 10), "0");
}

TEST(NumberFormat, ShortestWritesALimitAsACaseFileWould) {
    EXPECT_EQ(formatShortest(1e-8), "1e-8");
    EXPECT_EQ(formatShortest(1e8), "1e8");
    EXPECT_EQ(formatShortest(1e14), "1e14");
    EXPECT_EQ(formatShortest(1.5e-14), "1.5e-14");
    EXPECT_EQ(formatShortest(1e-100), "1e-100");
    EXPECT_EQ(formatShortest(0.25), "0.25");
    EXPECT_EQ(formatShortest(250.0), "250");
    EXPECT_EQ(formatShortest(-2e-6), "-2e-6");
}

// The header of docs/output.md, written out by hand.
TEST(FoamHeader, WritesTheHeaderOfEveryOutputDictionaryAndRecognisesIt) {
    const std::string want =
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       bodyResponse;\n"
        "    location    \"0.5\";\n    object      motion;\n}\n";
    EXPECT_EQ(foamFileHeader("bodyResponse", "0.5", "motion"), want);
    std::string appended = "x";
    appendFoamFileHeader(appended, "bodyResponse", "0.5", "motion");
    EXPECT_EQ(appended, "x" + want);
    EXPECT_TRUE(startsWithFoamFileHeader(want + "frequency 0.5;\n", {"pointResponse", "bodyResponse"}, "0.5"));
    EXPECT_FALSE(startsWithFoamFileHeader(want, {"pointResponse"}, "0.5"));
    EXPECT_FALSE(startsWithFoamFileHeader(want, {"bodyResponse"}, "0.50"));
    EXPECT_FALSE(startsWithFoamFileHeader(want.substr(0, 40), {"bodyResponse"}, "0.5"));
    EXPECT_FALSE(startsWithFoamFileHeader("FoamFile {}", {"bodyResponse"}, "0.5"));
}

}  // namespace
}  // namespace ofreq
