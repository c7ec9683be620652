// Unit tests of dict::lookupOrDefault (dictionary/Lookup.hpp): a given value is read by its reader, a missing one
// is the default with exactly one note, written from the value the caller gets back.
#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "dictionary/Lookup.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"

using namespace ofreq;
using namespace ofreq::dict;
using testsupport::thrown;

namespace {

Dictionary parse(const std::string& text) {
    return parseString(text, "constant/waves", "waves");
}

double positive(const Entry& e) {
    return readPositive(e, "peak width");
}

}  // namespace

TEST(LookupOrDefault, AGivenValueIsReadAndNotNoted) {
    const Dictionary d = parse("storm { sigmaA 0.2; }\n");
    Log log;
    EXPECT_EQ(lookupOrDefault(d.lookup("storm").dict(), "sigmaA", 0.07, log, positive), 0.2);
    EXPECT_TRUE(log.empty());
}

TEST(LookupOrDefault, AMissingValueIsTheDefaultNotedOnce) {
    const Dictionary d = parse("storm { Hs 4; }\n");
    const Dictionary& storm = d.lookup("storm").dict();
    Log log;
    EXPECT_EQ(lookupOrDefault(storm, "sigmaA", 0.07, log, positive), 0.07);
    EXPECT_EQ(lookupOrDefault(storm, "heading", 0.0, log, readNumber, "degrees"), 0.0);
    EXPECT_EQ(lookupOrDefault(d, "writePrecision", 10, log, [](const Entry&) { return 3; }), 10);
    ASSERT_EQ(log.entries().size(), 3u);
    EXPECT_FALSE(log.entries()[0].warning);
    EXPECT_EQ(log.entries()[0].text, "waves/storm: sigmaA not given, using the default 0.07");
    EXPECT_EQ(log.entries()[1].text, "waves/storm: heading not given, using the default 0 degrees");
    EXPECT_EQ(log.entries()[2].text, "waves: writePrecision not given, using the default 10");
}

TEST(LookupOrDefault, TheNoteShowsTheValueUsedAtTenDigits) {
    const Dictionary d = parse("");
    Log log;
    const std::vector<double> fallback{0, 45.5, -90};
    EXPECT_EQ(lookupOrDefault(d, "directions", fallback, log, readNumberList), fallback);
    EXPECT_EQ(lookupOrDefault(d, "g", 9.81, log, readNumber, "m/s^2"), 9.81);
    EXPECT_EQ(lookupOrDefault(d, "x", 0.1234567890123, log, readNumber), 0.1234567890123);
    EXPECT_EQ(lookupOrDefault(d, "rho", 1025.0, log, readNumber), 1025.0);
    const std::vector<std::string> notes = log.notes();
    ASSERT_EQ(notes.size(), 4u);
    EXPECT_EQ(notes[0], "waves: directions not given, using the default (0 45.5 -90)");
    EXPECT_EQ(notes[1], "waves: g not given, using the default 9.81 m/s^2");
    EXPECT_EQ(notes[2], "waves: x not given, using the default 0.123456789");
    EXPECT_EQ(notes[3], "waves: rho not given, using the default 1025");
}

TEST(LookupOrDefault, AGivenBadValueIsTheReadersErrorAndNoNote) {
    const Dictionary d = parse("\nstorm\n{\n    sigmaA -1;\n}\n");
    Log log;
    const InputError e =
        thrown<InputError>([&] { lookupOrDefault(d.lookup("storm").dict(), "sigmaA", 0.07, log, positive); });
    EXPECT_EQ(e.where().file, "constant/waves");
    EXPECT_EQ(e.where().firstLine, 4);
    EXPECT_EQ(e.where().path, "waves/storm/sigmaA");
    EXPECT_NE(std::string(e.what()).find("peak width"), std::string::npos) << e.what();
    EXPECT_TRUE(log.empty());
}
