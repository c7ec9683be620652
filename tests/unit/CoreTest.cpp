// core/: the Log every module reports to.
#include <gtest/gtest.h>

#include <sstream>

#include "core/Log.hpp"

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

}  // namespace
}  // namespace ofreq
