// The importers' shared pieces: the rigid-body split of a mass matrix and the native hydroData writer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "core/CrossProduct.hpp"
#include "core/Errors.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"
#include "hydro/HydroDatabaseWriter.hpp"
#include "importers/ImportText.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/ImporterMain.hpp"
#include "importers/TextFile.hpp"

using namespace ofreq;

TEST(RigidBodyFromMassMatrix, RecoversMassCentreAndInertiaOfAHandBuiltMatrix) {
    // m = 2, r = (1, 0, 0) from the reference point, I_G = diag(3, 4, 5).
    // About the reference point (written out by hand):
    //   -m S(r) = -2 [[0 0 0] [0 0 -1] [0 1 0]] = [[0 0 0] [0 0 2] [0 -2 0]]
    //   I_G - m S S = diag(3, 4, 5) + 2 diag(0, 1, 1) = diag(3, 6, 7)
    Matrix6 m = Matrix6::Zero();
    m.topLeftCorner<3, 3>() = 2 * Matrix3::Identity();
    m(1, 5) = 2;
    m(2, 4) = -2;
    m(5, 1) = 2;
    m(4, 2) = -2;
    m(3, 3) = 3;
    m(4, 4) = 6;
    m(5, 5) = 7;
    const import::ImportedBody b = import::rigidBodyFromMassMatrix(m, Vector3(0, 0, 10), "test");
    EXPECT_DOUBLE_EQ(b.mass, 2);
    EXPECT_NEAR((b.centreOfMass - Vector3(1, 0, 10)).norm(), 0, 1e-14);
    EXPECT_NEAR((b.inertia - Vector3(3, 4, 5).asDiagonal().toDenseMatrix()).norm(), 0, 1e-13);
}

TEST(RigidBodyFromMassMatrix, RejectsAMatrixThatIsNotRigidBodyShaped) {
    Matrix6 m = Matrix6::Identity();
    m(0, 0) = 2;  // M11 != M22
    EXPECT_THROW(import::rigidBodyFromMassMatrix(m, Vector3::Zero(), "test"), std::runtime_error);
}

TEST(HydroDataText, ReadsBackExactly) {
    HydroDatabase db;
    db.name = "box";
    db.dofs = {Dof::heave, Dof::pitch};
    db.referencePoint = Vector3(0.1, -0.2, 0.3);
    db.frequencies = {0.5, 1.0 / 3.0};
    db.frequencies[1] = 1.25;
    db.directions = {0, 0.1 + 0.2};
    db.hydrostaticStiffness = (MatrixX(2, 2) << 1, 2, 2, 1.0 / 7.0).finished();
    db.addedMass = {(MatrixX(2, 2) << 3, 4, 5, 6).finished(), (MatrixX(2, 2) << 7, 8, 9, 10).finished()};
    db.damping = {(MatrixX(2, 2) << 11, 12, 13, 14).finished(), (MatrixX(2, 2) << 15, 16, 17, 18).finished()};
    db.excitation = {MatrixXc::Constant(2, 2, Complex(1, -2)), MatrixXc::Constant(2, 2, Complex(-3, 4e-300))};
    db.metadata = {"program test", "rho 1025"};
    db.addedMassZero = (MatrixX(2, 2) << 1.0 / 3.0, 2, 3, 4e-300).finished();
    db.addedMassInfinite = (MatrixX(2, 2) << -1, 0.1, 0.7, 1e300).finished();
    const auto tmp = std::filesystem::temp_directory_path() / "ofreq-import-common";
    std::filesystem::create_directories(tmp);
    std::ofstream(tmp / "box") << hydroDataText(db);
    const HydroDatabase back = readHydroDatabase(dict::parseFile(tmp, "box", "hydroData/box"), "box");
    EXPECT_EQ(back.dofs, db.dofs);
    EXPECT_EQ(back.referencePoint, db.referencePoint);
    EXPECT_EQ(back.frequencies, db.frequencies);
    EXPECT_EQ(back.directions, db.directions);  // 0.30000000000000004 survives 17 digits
    EXPECT_EQ(back.hydrostaticStiffness, db.hydrostaticStiffness);
    for (int k = 0; k < 2; ++k) {
        EXPECT_EQ(back.addedMass[k], db.addedMass[k]);
        EXPECT_EQ(back.damping[k], db.damping[k]);
        EXPECT_EQ(back.excitation[k], db.excitation[k]);
    }
    EXPECT_EQ(back.addedMassZero, db.addedMassZero);
    EXPECT_EQ(back.addedMassInfinite, db.addedMassInfinite);
    EXPECT_EQ(back.metadata.size(), 2u);
}

// The common writer's last guard (review finding 4): a non-finite number anywhere is an error naming the file to be
// written, the keyword and the entry, and nothing is written.
TEST(WriteImportedCase, RefusesANonFiniteNumberNamingTheKeywordAndEntry) {
    HydroDatabase db;
    db.name = "box";
    db.dofs = {Dof::heave};
    db.frequencies = {0.5, 1.0};
    db.directions = {0};
    db.hydrostaticStiffness = MatrixX::Constant(1, 1, 1);
    db.addedMass = {MatrixX::Constant(1, 1, 2), MatrixX::Constant(1, 1, 3)};
    db.damping = db.addedMass;
    db.excitation = {MatrixXc::Constant(1, 2, Complex(1, 0))};
    import::ImportedCase c;
    c.databases = {db};
    const auto dir = std::filesystem::temp_directory_path() / "ofreq-import-finite";
    std::filesystem::remove_all(dir);
    const auto expectRefused = [&](const import::ImportedCase& bad, const std::string& message) {
        try {
            import::writeImportedCase(dir, bad, "test", [](const std::string&){});
            ADD_FAILURE() << "no error for " << message;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), message);
        }
        EXPECT_FALSE(std::filesystem::exists(dir));
    };
    const std::string tail =
        " to a non-finite number, expected a finite one (nothing was written: check the BEM "
        "files and -rho, -g, -ulen)";
    import::ImportedCase bad = c;
    bad.databases[0].addedMass[1](0, 0) = HUGE_VAL;
    expectRefused(bad, "constant/hydroData/box: addedMass: the import converted entry (1 1) of frequency 2" + tail);
    bad = c;
    bad.databases[0].excitation[0](0, 1) = Complex(0, -HUGE_VAL);
    expectRefused(bad, "constant/hydroData/box: excitation: the import converted entry (1 2) of direction 1" + tail);
    bad = c;
    bad.databases[0].directions[0] = NAN;
    expectRefused(bad, "constant/hydroData/box: directions: the import converted entry (1 1)" + tail);
    bad = c;
    import::ImportedBody body;
    body.name = "box";
    body.mass = 1;
    body.inertia(2, 2) = HUGE_VAL;
    bad.bodies = {body};
    expectRefused(bad, "constant/bodies: box/inertia: the import converted entry (3 3)" + tail);
}

TEST(TextFile, ParsesFortranNumbersAndNamesTheLineOfABadField) {
    double v = 0;
    EXPECT_TRUE(import::parseNumber("1.5D+03", v));
    EXPECT_DOUBLE_EQ(v, 1500);
    EXPECT_TRUE(import::parseNumber("+2E-1", v));
    EXPECT_DOUBLE_EQ(v, 0.2);
    EXPECT_FALSE(import::parseNumber("1.5x", v));
    // One sign at most: from_chars takes "-5" after the stripped '+', so "+-5" read as -5 before.
    EXPECT_FALSE(import::parseNumber("+-5", v));
    EXPECT_FALSE(import::parseNumber("++5", v));
    EXPECT_TRUE(import::parseNumber("-5", v));
    EXPECT_DOUBLE_EQ(v, -5);
    const auto tmp = std::filesystem::temp_directory_path() / "ofreq-import-common-text";
    std::ofstream(tmp) << "1 2 3\n4 NaN 6\n";
    import::TextFile f(tmp, "data.1");
    EXPECT_EQ(f.requireNumbers(0, 3, "row").size(), 3u);
    try {
        f.requireNumbers(1, 3, "row");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "data.1");
        EXPECT_EQ(e.where().firstLine, 2);
        EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
    }
}

TEST(TextFile, SplitsLinesAtLfCrlfAndLoneCrAfterAByteOrderMark) {
    // Written by hand: BOM, then "a" CRLF "b" CR "c" LF (empty line) LF "d" with no line end.
    const std::vector<std::string_view> lines = import::splitLines(
        "\xEF\xBB\xBF"
        "a\r\nb\rc\n\nd");
    const std::vector<std::string_view> expected{"a", "b", "c", "", "d"};
    EXPECT_EQ(lines, expected);
    // The line end after the last line does not start another; a BOM alone is an empty file.
    EXPECT_EQ(import::splitLines("x\r").size(), 1u);
    EXPECT_TRUE(import::splitLines("\xEF\xBB\xBF").empty());
    // A BOM is skipped only at the start.
    EXPECT_EQ(import::splitLines("x\n\xEF\xBB\xBFy")[1], "\xEF\xBB\xBFy");
}

// -referencePoint and -bodies keep their brackets (found by the review of issue 8's importerMain: the brackets
// were dropped and any multiple of 3 numbers regrouped, so that '((0 0) (-0.72 0 0 -21.29))' was two points).
std::string optionMessage(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(ImporterOptions, PointListsAreWholePointsInTheirBrackets) {
    const auto points = [](const std::string& text) { return import::parsePointList(text, "-referencePoint"); };
    const std::vector<import::ReferencePoint> two = points("((0 0 -0.72) (0 0 -21.29))");
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].body, "");
    EXPECT_EQ(two[1].point.z(), -21.29);
    for (const char* one : {"(1 2 3)", "1 2 3", "float (1 2 3)", "float 1 2 3", " float ( 1 2 3 ) "}) {
        const std::vector<import::ReferencePoint> p = points(one);
        ASSERT_EQ(p.size(), 1u) << one;
        EXPECT_EQ(p[0].point, Vector3(1, 2, 3)) << one;
        EXPECT_EQ(p[0].body, std::string(one).find("float") != std::string::npos ? "float" : "") << one;
    }
    for (const char* bad :
         {"((0 0) (-0.72 0 0 -21.29))", ")0 0 0( 0 0 1", "1 2 3 4 5 6", "((1 2 3)", "((1 2 3) (4 5 6)", "(1 2 3))",
          "float (1 2 3) (4 5 6)", "((1 2 3 4))", "", "()", "(())", "float", "float (1 2)"})
        EXPECT_NE(optionMessage([&] { points(bad); }).find("expected x y z per body"), std::string::npos) << bad;
    // nan, inf and out-of-range numbers are numbers that are not finite, never a body's name
    for (const char* bad : {"nan 0 0", "(inf 0 0)", "((1e400 0 0) (0 0 0))", "float (0 -inf 0)"})
        EXPECT_NE(optionMessage([&] { points(bad); }).find("expected a finite number (m)"), std::string::npos) << bad;
}

TEST(ImporterOptions, NameListsAreOneBracketedListOrBareNames) {
    const auto names = [](const std::string& text) { return import::parseNameList(text, "-bodies"); };
    EXPECT_EQ(names("(float spar)"), (std::vector<std::string>{"float", "spar"}));
    EXPECT_EQ(names("float spar"), (std::vector<std::string>{"float", "spar"}));
    for (const char* bad : {"(a))", "((a)", "(a (b))", "a)", "(a"})
        EXPECT_NE(optionMessage([&] { names(bad); }).find("expected a list of names '(a b ...)'"), std::string::npos)
            << bad;
    EXPECT_NE(optionMessage([&] { names("()"); }).find("found an empty list"), std::string::npos);
}

// The one string quoting of the importers' metadata (review of issue 8: AQWA escaped only '"', NEMOH let a line
// break through): every text reads back through the dictionary reader, a line break as a blank.
TEST(DictionaryString, EveryTextReadsBackThroughTheDictionaryReader) {
    const std::vector<std::pair<std::string, std::string>> texts = {
        {"plain.LIS", "plain.LIS"},     {"a \"quoted\" name", "a \"quoted\" name"},
        {"ends in \\", "ends in \\"},   {"C:\\runs\\box.LIS", "C:\\runs\\box.LIS"},
        {"two\nlines\r", "two lines "}, {"", ""}};
    for (const auto& [text, back] : texts) {
        const dict::Dictionary d =
            dict::parseString("file " + import::dictionaryString(text) + ";\n", "metadata", "metadata");
        const dict::Entry* e = d.find("file");
        ASSERT_NE(e, nullptr) << text;
        dict::ValueReader r(*e);
        EXPECT_EQ(r.text(), back) << text;
        r.finish();
    }
}
