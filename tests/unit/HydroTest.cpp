// Unit tests of the hydro module: bracket() (linear interpolation weights and the 1e-9 snapping of
// docs/hydro-data.md) and readHydroDatabase (the layout and its checks).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "TestSupport.hpp"
#include "assembly/HydroMatrices.hpp"
#include "dictionary/Parser.hpp"
#include "hydro/HydroDatabase.hpp"
#include "hydro/Interpolation.hpp"
#include "hydro/Symmetry.hpp"

using namespace ofreq;
using testsupport::thrown;

namespace {

// Expects x to bracket as (lower, upper, weight).
void expectBracket(const std::vector<double>& grid, double x, std::size_t lower, std::size_t upper, double weight,
                   double weightTol = 1e-15) {
    const std::optional<Bracket> b = bracket(grid, x);
    ASSERT_TRUE(b.has_value()) << "x = " << x;
    EXPECT_EQ(b->lower, lower) << "x = " << x;
    EXPECT_EQ(b->upper, upper) << "x = " << x;
    EXPECT_NEAR(b->weight, weight, weightTol) << "x = " << x;
}

void expectOutside(const std::vector<double>& grid, double x) {
    EXPECT_FALSE(bracket(grid, x).has_value()) << "x = " << x;
}

}  // namespace

// ------------------------------------------------------------------------------------------------ bracket

TEST(HydroBracket, InteriorPointsInterpolateLinearly) {
    const std::vector<double> grid{0, 1, 3};
    expectBracket(grid, 0.25, 0, 1, 0.25);
    expectBracket(grid, 2, 1, 2, 0.5);  // (2 - 1) / (3 - 1)
    expectBracket(grid, 2.5, 1, 2, 0.75);
    const std::vector<double> headings{-180, 0, 180};
    expectBracket(headings, -90, 0, 1, 0.5);
    expectBracket(headings, 135, 1, 2, 0.75);
}

TEST(HydroBracket, WeightsReproduceALinearFunctionExactly) {
    // (1 - w) y[lower] + w y[upper] must equal y(x) for y = 2 x + 1, on an uneven grid.
    const std::vector<double> grid{0.1, 0.4, 1.3, 1.35};
    auto y = [](double x) { return 2 * x + 1; };
    for (double x = 0.1; x <= 1.35; x += 0.0123) {
        const std::optional<Bracket> b = bracket(grid, x);
        ASSERT_TRUE(b.has_value()) << x;
        EXPECT_LE(grid[b->lower], x + 1e-12);
        EXPECT_GE(grid[b->upper], x - 1e-12);
        EXPECT_NEAR((1 - b->weight) * y(grid[b->lower]) + b->weight * y(grid[b->upper]), y(x), 1e-14) << x;
    }
}

TEST(HydroBracket, GridPointsGiveWeightZeroOnThatPoint) {
    const std::vector<double> grid{0, 1, 3};
    expectBracket(grid, 0, 0, 0, 0);
    expectBracket(grid, 1, 1, 1, 0);
    expectBracket(grid, 3, 2, 2, 0);
}

TEST(HydroBracket, OutsideTheRangeIsNothing) {
    const std::vector<double> grid{0, 1, 3};
    expectOutside(grid, -0.1);
    expectOutside(grid, 3.1);
    expectOutside(grid, std::numeric_limits<double>::quiet_NaN());
    expectOutside(grid, std::numeric_limits<double>::infinity());
    expectOutside(grid, -std::numeric_limits<double>::infinity());
    expectOutside({}, 0.0);
}

TEST(HydroBracket, ValuesWithin1e9OfTheRangeSnapToAGridPoint) {
    // Range 3, so the tolerance is 3e-9.
    const std::vector<double> grid{0, 1, 3};
    expectBracket(grid, 3 + 2e-9, 2, 2, 0);  // just past the end: the end
    expectOutside(grid, 3 + 4e-9);           // beyond the tolerance
    expectBracket(grid, -2e-9, 0, 0, 0);     // just before the start: the start
    expectOutside(grid, -4e-9);
    expectBracket(grid, 1 - 2e-9, 1, 1, 0);  // either side of an interior point
    expectBracket(grid, 1 + 2e-9, 1, 1, 0);
    // Just beyond the tolerance of an interior point: a true interpolation with a tiny weight.
    expectBracket(grid, 1 + 4e-9, 1, 2, 2e-9, 1e-16);
    expectBracket(grid, 1 - 4e-9, 0, 1, 1 - 4e-9, 1e-15);
}

TEST(HydroBracket, NinetyDegreesFindsADirectionStoredAs89_99999999999999) {
    const std::vector<double> directions{0, 45, 89.99999999999999};
    ASSERT_LT(directions.back(), 90.0);  // the literal really is below 90
    expectBracket(directions, 90, 2, 2, 0);
    const std::vector<double> frequencies{0.1, 0.2, 0.30000000000000004};
    expectBracket(frequencies, 0.3, 2, 2, 0);
    // The tolerance is relative to the range: 1e-9 x 90 degrees = 9e-8 degrees.
    expectBracket(directions, 90 + 8e-8, 2, 2, 0);
    expectOutside(directions, 90 + 1e-7);
}

TEST(HydroBracket, ToleranceIsRelativeToTheRangeNotTheValue) {
    // Values near 1000 on a range of 1: the tolerance is 1e-9, not 1e-6.
    const std::vector<double> grid{1000, 1001};
    expectBracket(grid, 1000.5, 0, 1, 0.5, 1e-12);
    expectBracket(grid, 1001 + 5e-10, 1, 1, 0);
    expectOutside(grid, 1001 + 1e-7);
}

TEST(HydroBracket, OnePointGridUsesOneBillionthOfTheLargerOfOneAndThePoint) {
    const std::vector<double> small{0.5};  // tolerance 1e-9 x max(1, 0.5) = 1e-9
    expectBracket(small, 0.5, 0, 0, 0);
    expectBracket(small, 0.5 + 5e-10, 0, 0, 0);
    expectOutside(small, 0.5 + 2e-9);
    expectOutside(small, 0.5 - 2e-9);
    const std::vector<double> large{1000};  // tolerance 1e-6
    expectBracket(large, 1000 + 5e-7, 0, 0, 0);
    expectOutside(large, 1000 + 2e-6);
    const std::vector<double> zero{0};
    expectBracket(zero, 0, 0, 0, 0);
    expectBracket(zero, -5e-10, 0, 0, 0);
    expectOutside(zero, 2e-9);
}

// ------------------------------------------------------------------------------------------------ readHydroDatabase

namespace {

const char* dbHeader =
    "FoamFile { version 2.0; format ascii; class hydroData; location \"constant/hydroData\"; object buoy; }\n";

// Two DOFs (heave surge), two frequencies, three directions; every number distinct so that misplacement shows.
const char* dbBody =
    "metadata { program WAMIT; rho 1025; }\n"
    "dofs            (heave surge);\n"
    "referencePoint  (1 2 -3);\n"
    "frequencies     (0.5 1.0);\n"
    "directions      (0 90 180);\n"
    "hydrostaticStiffness ((11 12) (21 22));\n"
    "addedMass       ( ((1 2) (3 4))  ((5 6) (7 8)) );\n"
    "damping         ( ((-1 -2) (-3 -4))  ((-5 -6) (-7 -8)) );\n"
    // excitation[direction][frequency][dof] = (re, -re) with re = 1 + dof + 2 frequency + 4 direction
    "excitation      ( ( ((1 -1) (2 -2))   ((3 -3) (4 -4)) )\n"
    "                  ( ((5 -5) (6 -6))   ((7 -7) (8 -8)) )\n"
    "                  ( ((9 -9) (10 -10)) ((11 -11) (12 -12)) ) );\n";

HydroDatabase readDb(const std::string& body) {
    const std::string text = std::string(dbHeader) + body;
    return readHydroDatabase(dict::parseString(text, "constant/hydroData/buoy", "hydroData/buoy"), "buoy");
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const std::size_t k = s.find(from);
    if (k == std::string::npos) throw std::logic_error("test text lacks " + from);
    return s.replace(k, from.size(), to);
}

}  // namespace

TEST(HydroDatabaseReader, ReadsTheDocumentedLayout) {
    const HydroDatabase db = readDb(dbBody);
    EXPECT_EQ(db.name, "buoy");
    EXPECT_EQ(db.file, "constant/hydroData/buoy");
    EXPECT_EQ(db.dofs, (std::vector<Dof>{Dof::heave, Dof::surge}));
    EXPECT_EQ(db.referencePoint, Vector3(1, 2, -3));
    EXPECT_EQ(db.frequencies, (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(db.directions, (std::vector<double>{0, 90, 180}));
    EXPECT_EQ(db.hydrostaticStiffness, (MatrixX(2, 2) << 11, 12, 21, 22).finished());
    ASSERT_EQ(db.addedMass.size(), 2u);
    EXPECT_EQ(db.addedMass[0], (MatrixX(2, 2) << 1, 2, 3, 4).finished());
    EXPECT_EQ(db.addedMass[1], (MatrixX(2, 2) << 5, 6, 7, 8).finished());
    ASSERT_EQ(db.damping.size(), 2u);
    EXPECT_EQ(db.damping[1], (MatrixX(2, 2) << -5, -6, -7, -8).finished());
    ASSERT_EQ(db.excitation.size(), 3u);
    for (int j = 0; j < 3; ++j) {
        ASSERT_EQ(db.excitation[j].rows(), 2);
        ASSERT_EQ(db.excitation[j].cols(), 2);
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i < 2; ++i) {
                const double re = 1 + i + 2 * k + 4 * j;
                EXPECT_EQ(db.excitation[j](i, k), Complex(re, -re))
                    << "direction " << j << " frequency " << k << " dof " << i;
            }
    }
    EXPECT_EQ(db.metadata, (std::vector<std::string>{"program WAMIT", "rho 1025"}));
    EXPECT_TRUE(db.crossBody.empty());
    EXPECT_EQ(db.frequenciesAt.path, "hydroData/buoy/frequencies");
    EXPECT_EQ(db.referencePointAt.firstLine, 4);  // header 1, metadata 2, dofs 3
}

TEST(HydroDatabaseReader, ReadsCrossBodyBlocks) {
    const HydroDatabase db = readDb(std::string(dbBody) +
                                    "crossBody\n{\n"
                                    "    spar { addedMass ( ((1 2 3) (4 5 6)) ((7 8 9) (10 11 12)) );\n"
                                    "           damping ( ((0 0 1) (0 0 2)) ((0 0 3) (0 0 4)) );\n"
                                    "           stiffness ((0.5 0 0) (0 0 0.25)); }\n"
                                    "    raft { addedMass ( ((1) (2)) ((3) (4)) ); damping ( ((0) (0)) ((0) (0)) ); }\n"
                                    "}\n");
    ASSERT_EQ(db.crossBody.size(), 2u);
    const HydroCrossBlock& spar = db.crossBody[0];
    EXPECT_EQ(spar.otherName, "spar");
    ASSERT_EQ(spar.addedMass.size(), 2u);
    EXPECT_EQ(spar.addedMass[1], (MatrixX(2, 3) << 7, 8, 9, 10, 11, 12).finished());
    EXPECT_EQ(spar.damping[0], (MatrixX(2, 3) << 0, 0, 1, 0, 0, 2).finished());
    EXPECT_EQ(spar.stiffness, (MatrixX(2, 3) << 0.5, 0, 0, 0, 0, 0.25).finished());
    EXPECT_EQ(spar.where.path, "hydroData/buoy/crossBody/spar");
    const HydroCrossBlock& raft = db.crossBody[1];
    EXPECT_EQ(raft.addedMass[0].cols(), 1);
    EXPECT_EQ(raft.stiffness.size(), 0);  // optional

    HydroDatabase other;
    other.name = "spar";
    other.dofs = {Dof::surge, Dof::heave, Dof::pitch};
    EXPECT_NO_THROW(checkCrossBlockShapes(db, other, spar));
    other.dofs = {Dof::surge, Dof::heave};
    const InputError e = thrown<InputError>([&] { checkCrossBlockShapes(db, other, spar); });
    EXPECT_EQ(e.where().path, "hydroData/buoy/crossBody/spar");
    EXPECT_CONTAINS(e.what(), "found cross-body matrices with 3 columns, expected 2");
}

TEST(HydroDatabaseReader, ShapeAndValueErrors) {
    struct Bad {
        std::string from, to, message, path;
    };
    const std::vector<Bad> cases{
        {"(0.5 1.0)", "(1.0 0.5)", "expected strictly increasing frequencies", "hydroData/buoy/frequencies"},
        {"(0.5 1.0)", "(-0.5 1.0)", "negative frequency", "hydroData/buoy/frequencies"},
        {"(0 90 180)", "(0 90 90)", "expected strictly increasing directions", "hydroData/buoy/directions"},
        {"(heave surge)", "(heave surf)", "found the unknown DOF 'surf'", "hydroData/buoy/dofs"},
        {"(heave surge)", "(heave heave)", "found the DOF heave twice", "hydroData/buoy/dofs"},
        {"((11 12) (21 22))", "((11 12 13) (21 22 23))", "expected 2 numbers", "hydroData/buoy/hydrostaticStiffness"},
        {"( ((1 2) (3 4))  ((5 6) (7 8)) )", "( ((1 2) (3 4)) )",
         "found 1 matrices, expected one 2x2 matrix per database frequency (2)", "hydroData/buoy/addedMass"},
        {"((-5 -6) (-7 -8))", "((-5 -6) (-7 nan))", "found nan", "hydroData/buoy/damping"},
        {"( ((9 -9) (10 -10)) ((11 -11) (12 -12)) ) );", ");", "found 2 lists, expected one per database direction (3)",
         "hydroData/buoy/excitation"},
        {"((3 -3) (4 -4))", "((3 -3))", "found 1 complex numbers, expected one per DOF (2)",
         "hydroData/buoy/excitation"},
        {"((3 -3) (4 -4))", "((3 -3) (4 1e999))", "out of the range of a double", "hydroData/buoy/excitation"},
        {"referencePoint  (1 2 -3);", "referencePoint  (1 2);", "expected 3 numbers", "hydroData/buoy/referencePoint"},
        {"metadata", "extras", "found the unknown keyword extras", "hydroData/buoy/extras"},
    };
    for (const Bad& b : cases) {
        const InputError e = thrown<InputError>([&] { readDb(replaced(dbBody, b.from, b.to)); });
        EXPECT_EQ(e.where().file, "constant/hydroData/buoy") << b.to;
        EXPECT_CONTAINS(e.where().path, b.path);
        EXPECT_CONTAINS(e.what(), b.message);
    }
    const InputError missing = thrown<InputError>([&] { readDb(replaced(dbBody, "hydrostaticStiffness", "// ")); });
    EXPECT_CONTAINS(missing.what(), "keyword hydrostaticStiffness is undefined in dictionary hydroData/buoy");
}

TEST(HydroDatabaseReader, ChecksTheFoamFileClass) {
    const std::string text = replaced(dbHeader, "class hydroData", "class dictionary") + dbBody;
    const InputError e = thrown<InputError>(
        [&] { readHydroDatabase(dict::parseString(text, "constant/hydroData/buoy", "hydroData/buoy"), "buoy"); });
    EXPECT_EQ(e.where().file, "constant/hydroData/buoy");
    EXPECT_EQ(e.where().firstLine, 1);
    EXPECT_CONTAINS(e.what(), "found class dictionary, expected class hydroData");
}

// ------------------------------------------------------------------------------------------------ A(0), A(infinity)

TEST(HydroDatabaseReader, ReadsTheZeroAndInfiniteFrequencyAddedMass) {
    const HydroDatabase none = readDb(dbBody);
    EXPECT_EQ(none.addedMassZero.size(), 0);  // optional
    EXPECT_EQ(none.addedMassInfinite.size(), 0);
    const HydroDatabase db =
        readDb(std::string(dbBody) + "addedMassZero ((0.1 0.2) (0.3 0.4));\naddedMassInfinite ((9 8) (7 6));\n");
    EXPECT_EQ(db.addedMassZero, (MatrixX(2, 2) << 0.1, 0.2, 0.3, 0.4).finished());
    EXPECT_EQ(db.addedMassInfinite, (MatrixX(2, 2) << 9, 8, 7, 6).finished());
    const HydroDatabase cross = readDb(std::string(dbBody) +
                                       "addedMassZero ((0.1 0.2) (0.3 0.4));\n"
                                       "crossBody { raft { addedMass ( ((1) (2)) ((3) (4)) ); "
                                       "damping ( ((0) (0)) ((0) (0)) ); addedMassZero ((5) (6)); } }\n");
    EXPECT_EQ(cross.crossBody[0].addedMassZero, (MatrixX(2, 1) << 5, 6).finished());
}

TEST(HydroDatabaseReader, ZeroAndInfiniteFrequencyErrors) {
    struct Bad {
        std::string text, message, path;
    };
    const std::string raft = "crossBody { raft { addedMass ( ((1) (2)) ((3) (4)) ); damping ( ((0) (0)) ((0) (0)) ); ";
    const std::vector<Bad> cases{
        {"addedMassZero ((1 2 3) (4 5 6));", "expected 2 numbers", "hydroData/buoy/addedMassZero"},
        {"addedMassZero ((1 2));", "addedMassZero", "hydroData/buoy/addedMassZero"},
        {"addedMassInfinite ((1 2) (3 inf));", "found inf", "hydroData/buoy/addedMassInfinite"},
        {"addedMassZero ((1 2) (3 4));\n" + raft + "} }",
         "found no addedMassZero in crossBody/raft, expected it "
         "exactly when the database has its own addedMassZero",
         "hydroData/buoy/crossBody/raft"},
        {raft + "addedMassInfinite ((1) (2)); } }",
         "found addedMassInfinite in crossBody/raft, expected it exactly "
         "when the database has its own addedMassInfinite",
         "hydroData/buoy/crossBody/raft/addedMassInfinite"},
    };
    for (const Bad& b : cases) {
        const InputError e = thrown<InputError>([&] { readDb(std::string(dbBody) + b.text + "\n"); });
        EXPECT_EQ(e.where().file, "constant/hydroData/buoy") << b.text;
        EXPECT_CONTAINS(e.where().path, b.path);
        EXPECT_CONTAINS(e.what(), b.message);
    }
    // A(0) twice: as the grid's frequency 0 and as addedMassZero.
    const InputError twice = thrown<InputError>(
        [&] { readDb(replaced(dbBody, "(0.5 1.0)", "(0 1.0)") + "addedMassZero ((1 2) (3 4));\n"); });
    EXPECT_CONTAINS(twice.where().path, "hydroData/buoy/addedMassZero");
    EXPECT_CONTAINS(twice.what(), "found addedMassZero and the database frequency 0, expected A(0) once");
}

TEST(HydroInterpolation, BelowTheLowestFrequencyAddedMassIsLinearFromAZeroAndDampingFromZero) {
    // Frequencies 0.5 and 1.0: A(0.5) = ((1 2) (3 4)), B(0.5) = ((-1 -2) (-3 -4)), A(0) = ((0.1 0.2) (0.3 0.4)).
    const HydroDatabase db = readDb(std::string(dbBody) + "addedMassZero ((0.1 0.2) (0.3 0.4));\n");
    const std::vector<Eigen::Index> index{0, 1};
    HydroMatrices h;
    for (double omega : {0.0, 0.125, 0.25, 0.5}) {
        hydroMatrices(db, index, omega, {}, h);
        const double w = omega / 0.5;
        const MatrixX a = (1 - w) * db.addedMassZero + w * db.addedMass[0];
        EXPECT_NEAR((h.addedMass - a).cwiseAbs().maxCoeff(), 0, 1e-15) << omega;
        EXPECT_NEAR((h.damping - w * db.damping[0]).cwiseAbs().maxCoeff(), 0, 1e-15) << omega;
        EXPECT_EQ(h.stiffness, db.hydrostaticStiffness);
    }
    hydroMatrices(db, index, 0.75, {}, h);  // inside the grid: unchanged
    EXPECT_NEAR((h.addedMass - 0.5 * (db.addedMass[0] + db.addedMass[1])).cwiseAbs().maxCoeff(), 0, 1e-15);
}

// ------------------------------------------------------------------------------------------------ symmetry xz

TEST(HydroSymmetry, ReflectionInYEqualsZeroReversesSwayRollAndYaw) {
    // y -> -y reverses a vector's y component; a rotation (a pseudovector) keeps its y component and reverses x, z.
    const int expected[6] = {+1, -1, +1, -1, +1, -1};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(xzParity(static_cast<Dof>(i)), expected[i]) << dofNames[i];
    EXPECT_EQ(parseSymmetry("xz"), HydroSymmetry::xz);
    EXPECT_EQ(parseSymmetry("none"), HydroSymmetry::none);
    EXPECT_FALSE(parseSymmetry("yz").has_value());
    EXPECT_FALSE(parseSymmetry("XZ").has_value());
    EXPECT_EQ(symmetryName(HydroSymmetry::xz), "xz");
}

TEST(HydroSymmetry, TheMirrorOfBetaIsMinusBetaPlusWholeTurns) {
    const std::vector<double> half{0, 30, 60, 90, 120, 150, 180};
    auto mirror = [&](const std::vector<double>& grid, double beta) {
        const std::optional<double> m = mirroredHeading(grid, beta);
        EXPECT_TRUE(m.has_value()) << beta;
        return m.value_or(-999);
    };
    EXPECT_DOUBLE_EQ(mirror(half, 270), 90);
    EXPECT_DOUBLE_EQ(mirror(half, -30), 30);
    EXPECT_DOUBLE_EQ(mirror(half, 540), 180);  // -540 + 720
    EXPECT_DOUBLE_EQ(mirror(half, 190), 170);  // between database directions: interpolated there
    EXPECT_DOUBLE_EQ(mirror(half, 330), 30);
    EXPECT_DOUBLE_EQ(mirror(half, -180), 180);
    // Only the mirror is wrapped: 765 (45 + 720) has the mirror -45 + 360 k, never in [0, 180].
    EXPECT_FALSE(mirroredHeading(half, 765).has_value());
    EXPECT_NEAR(mirror(half, 360 + 1e-8), 0, 1e-7);  // within the 1e-9 * 180 tolerance below the first direction
    // A database for -90..90 is its own mirror image: 180 is out of reach (that would need yz), 270 is -90's mirror.
    const std::vector<double> centred{-90, -45, 0, 45, 90};
    EXPECT_FALSE(mirroredHeading(centred, 180).has_value());
    EXPECT_FALSE(mirroredHeading(centred, -135).has_value());
    EXPECT_DOUBLE_EQ(mirror(centred, 270), 90);
    // 0..90 covers 270..360 by its mirror, not 180..270.
    const std::vector<double> quarter{0, 45, 90};
    EXPECT_DOUBLE_EQ(mirror(quarter, 300), 60);
    EXPECT_FALSE(mirroredHeading(quarter, 200).has_value());
    EXPECT_FALSE(mirroredHeading(quarter, std::nan("")).has_value());
    EXPECT_FALSE(mirroredHeading(quarter, std::numeric_limits<double>::infinity()).has_value());
    EXPECT_NO_THROW(mirroredHeading(quarter, 1e300));  // an exact remainder: no overflow, no crash
}

TEST(HydroSymmetry, HeadingSourceIsTheDatabaseDirectionFirstAndTheMirrorOnlyWithSymmetry) {
    const std::vector<double> half{0, 30, 60, 90, 120, 150, 180};
    EXPECT_FALSE(headingSource(half, HydroSymmetry::none, 270).has_value());  // as without the keyword
    const std::optional<HeadingSource> direct = headingSource(half, HydroSymmetry::xz, 90);
    ASSERT_TRUE(direct.has_value());
    EXPECT_FALSE(direct->mirrored);
    EXPECT_EQ(direct->bracket.lower, 3u);
    EXPECT_EQ(direct->bracket.weight, 0.0);
    const std::optional<HeadingSource> m = headingSource(half, HydroSymmetry::xz, 200);  // -> 160
    ASSERT_TRUE(m.has_value());
    EXPECT_TRUE(m->mirrored);
    EXPECT_EQ(m->bracket.lower, 5u);
    EXPECT_EQ(m->bracket.upper, 6u);
    EXPECT_NEAR(m->bracket.weight, 1.0 / 3.0, 1e-15);
    // A heading in range is never mirrored, even when its mirror is also in range.
    const std::optional<HeadingSource> both = headingSource({-90, 0, 90}, HydroSymmetry::xz, 45);
    ASSERT_TRUE(both.has_value());
    EXPECT_FALSE(both->mirrored);
    EXPECT_NEAR(both->bracket.weight, 0.5, 1e-15);
}

TEST(HydroSymmetry, CoverageSaysWhatTheMirrorWouldAdd) {
    EXPECT_EQ(headingCoverage({0, 90, 180}, HydroSymmetry::xz),
              "its range [0, 180] degrees or, by its symmetry xz, the mirrored range [180, 360] degrees (+ 360 k)");
    EXPECT_CONTAINS(headingCoverage({0, 90, 180}, HydroSymmetry::none),
                    "its range [0, 180] degrees (a database of a hull symmetric about the xz plane may declare "
                    "`symmetry xz;` to cover also [180, 360] degrees (+ 360 k)");
    EXPECT_CONTAINS(headingCoverage({-90, 90}, HydroSymmetry::xz), "the mirrored range [-90, 90] degrees");
    EXPECT_CONTAINS(headingCoverage({0, 45}, HydroSymmetry::xz), "the mirrored range [315, 360] degrees");
}

TEST(HydroDatabaseReader, SymmetryKeyword) {
    EXPECT_EQ(readDb(dbBody).symmetry, HydroSymmetry::none);  // the default
    const std::string onPlane = replaced(dbBody, "referencePoint  (1 2 -3);", "referencePoint  (1 0 -3);");
    EXPECT_EQ(readDb(onPlane + "symmetry xz;\n").symmetry, HydroSymmetry::xz);
    EXPECT_EQ(readDb(std::string(dbBody) + "symmetry none;\n").symmetry, HydroSymmetry::none);
    struct Bad {
        std::string text, message;
    };
    const std::vector<Bad> cases{
        {onPlane + "symmetry yz;\n", "found 'yz', expected none or xz"},
        {onPlane + "symmetry 3;\n", "found 3, expected none or xz"},
        {onPlane + "symmetry (xz);\n", "expected none or xz"},
        {onPlane + "symmetry xz yz;\n", "yz"},
        {onPlane + "symmetry ;\n", "expected none or xz"},
        // referencePoint (1 2 -3) is on line 4; symmetry after the 12 lines of the header and dbBody.
        {std::string(dbBody) + "symmetry xz;\n",
         "symmetry xz mirrors in the global plane y = 0; referencePoint (line 4) has y = 2, expected y = 0"},
    };
    for (const Bad& b : cases) {
        const InputError e = thrown<InputError>([&] { readDb(b.text); });
        EXPECT_EQ(e.where().file, "constant/hydroData/buoy") << b.text;
        EXPECT_EQ(e.where().path, "hydroData/buoy/symmetry") << b.text;
        EXPECT_EQ(e.where().firstLine, 13) << b.text;
        EXPECT_CONTAINS(e.what(), b.message);
    }
    // Within the reference-point tolerance of the plane (1e-9 of |p|): accepted.
    const std::string nearly = replaced(dbBody, "referencePoint  (1 2 -3);", "referencePoint  (1 1e-12 -3);");
    EXPECT_EQ(readDb(nearly + "symmetry xz;\n").symmetry, HydroSymmetry::xz);
}

namespace {

// All six DOFs, frequencies 1 and 2, directions 0 60 120 180. Symmetric about y = 0: no coupling between DOFs of
// opposite parity, no sway, roll or yaw excitation at 0 and 180. X_i(beta, omega) = (10 (i + 1) + omega,
// beta / 60 + i) for the even DOFs, (i + 1) sin(beta) (1, omega) for the odd ones (zero at 0 and 180).
HydroDatabase symmetricDb() {
    const double pi = std::acos(-1.0);
    HydroDatabase db;
    db.name = "hull";
    db.file = "constant/hydroData/hull";
    db.dofs = {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
    db.frequencies = {1, 2};
    db.directions = {0, 60, 120, 180};
    db.symmetry = HydroSymmetry::xz;
    auto symmetric = [&](double scale) {
        MatrixX m = MatrixX::Zero(6, 6);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                if (xzParity(db.dofs[i]) == xzParity(db.dofs[j])) m(i, j) = scale * (i == j ? 100 + i : 1 + i + j);
        return m;
    };
    db.hydrostaticStiffness = symmetric(3);
    db.addedMass = {symmetric(1), symmetric(2)};
    db.damping = {symmetric(0.5), symmetric(0.25)};
    for (double beta : db.directions) {
        MatrixXc x(6, 2);
        for (int i = 0; i < 6; ++i)
            for (int k = 0; k < 2; ++k) {
                const double w = db.frequencies[static_cast<std::size_t>(k)];
                x(i, k) = xzParity(db.dofs[i]) > 0 ? Complex(10 * (i + 1) + w, beta / 60 + i)
                                                   : (i + 1) * std::sin(beta * pi / 180) * Complex(1, w);
            }
        db.excitation.push_back(x);
    }
    return db;
}

}  // namespace

TEST(HydroSymmetry, MirroredHeadingsTakeTheMirrorsExcitationWithTheParities) {
    const HydroDatabase db = symmetricDb();
    const std::vector<Eigen::Index> index{5, 0, 3, 2};  // yaw surge roll heave: a subset in another order
    const std::vector<double> run{300, 200, 60, 180};   // from 60 (mirrored), 160 (mirrored), 60, 180 (direct)
    const std::vector<HeadingSource> dirs = directionBrackets(db, run);
    HydroMatrices h;
    hydroMatrices(db, index, 1.5, dirs, h);
    auto at = [&](int dbRow, double beta, double omega) {  // the database's excitation, linear in beta and omega
        const HydroDatabase& d = db;
        const Bracket b = *bracket(d.directions, beta);
        const Bracket f = *bracket(d.frequencies, omega);
        auto x = [&](std::size_t j) {
            return (1 - f.weight) * d.excitation[j](dbRow, f.lower) + f.weight * d.excitation[j](dbRow, f.upper);
        };
        return (1 - b.weight) * x(b.lower) + b.weight * x(b.upper);
    };
    const double mirrorOf[4] = {60, 160, 60, 180};
    for (std::size_t j = 0; j < run.size(); ++j)
        for (std::size_t i = 0; i < index.size(); ++i) {
            const int row = static_cast<int>(index[i]);
            const double parity[6] = {+1, -1, +1, -1, +1, -1};  // surge sway heave roll pitch yaw, by hand
            const double sign = run[j] > 180 ? parity[row] : 1;
            const Complex want = sign * at(row, mirrorOf[j], 1.5);
            EXPECT_NEAR(std::abs(h.excitation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) - want), 0,
                        1e-13)
                << "heading " << run[j] << " dof " << dofName(db.dofs[static_cast<std::size_t>(row)]);
        }
    // By hand: yaw (row 5) at 300 degrees, 1.5 rad/s: -(6 sin 60)(1, 1.5) = (-5.196..., -7.794...).
    EXPECT_NEAR(h.excitation(0, 0).real(), -6 * std::sqrt(3.0) / 2, 1e-12);
    EXPECT_NEAR(h.excitation(0, 0).imag(), -9 * std::sqrt(3.0) / 2, 1e-12);
    // Roll (row 3, a rotation about x) at 300: -(4 sin 60)(1, 1.5).
    EXPECT_NEAR(h.excitation(2, 0).real(), -4 * std::sqrt(3.0) / 2, 1e-12);
    EXPECT_NEAR(h.excitation(2, 0).imag(), -6 * std::sqrt(3.0) / 2, 1e-12);
    // Surge (row 0, even) at 300: (11.5, 1) unchanged from 60.
    EXPECT_NEAR(h.excitation(1, 0).real(), 11.5, 1e-12);
    EXPECT_NEAR(h.excitation(1, 0).imag(), 1, 1e-12);
    // Without the symmetry, the same run is a logic error (the range check on reading refuses it first).
    HydroDatabase plain = db;
    plain.symmetry = HydroSymmetry::none;
    EXPECT_THROW(directionBrackets(plain, run), std::logic_error);
}

TEST(HydroSymmetry, OneWarningNamesTheWorstContradiction) {
    HydroDatabase db = symmetricDb();
    EXPECT_FALSE(symmetryWarning(db, {}).has_value());
    db.addedMass[1](1, 2) = 0.5;   // sway-heave at 2 rad/s: 0.5 / sqrt(202 * 204) = 2.46e-3
    db.addedMass[0](2, 1) = 0.15;  // heave-sway at 1 rad/s: 0.15 / sqrt(101 * 102) = 1.48e-3
    db.damping[0](0, 3) = 0.001;   // surge-roll at 1 rad/s: 0.001 / sqrt(50 * 51.5) = 2e-5, below 1e-3
    std::optional<std::string> w = symmetryWarning(db, {});
    ASSERT_TRUE(w.has_value());
    EXPECT_CONTAINS(*w,
                    "constant/hydroData/hull: declares symmetry xz, but its data are not symmetric about y = 0: "
                    "addedMass(sway, heave) = 0.5 at 2 rad/s, 2.46e-03 of the geometric mean");
    EXPECT_CONTAINS(*w, "(the worst of 2 such entries)");
    // Symmetric data except odd excitation at heading 0, 1 rad/s: roll 0.1 against the largest even-parity
    // excitation there, pitch's |(51, 4)| = 51.16: 1.95e-3.
    db = symmetricDb();
    db.excitation[0](3, 0) = Complex(0.1, 0);
    w = symmetryWarning(db, {});
    ASSERT_TRUE(w.has_value());
    EXPECT_CONTAINS(*w,
                    "the roll excitation at heading 0 degrees at 1 rad/s is 0.1, 1.95e-03 of the largest surge, "
                    "heave or pitch excitation there");
    db.symmetry = HydroSymmetry::none;  // nothing declared, nothing to contradict
    EXPECT_FALSE(symmetryWarning(db, {}).has_value());
    // Where a diagonal term vanishes (sway, yaw in a free-floating hull's C), a coupling is held to round-off.
    db = symmetricDb();
    db.hydrostaticStiffness.setZero();
    db.hydrostaticStiffness(2, 2) = 1e4;
    db.hydrostaticStiffness(1, 2) = 1e-12;  // noise: below 1e-9 of the largest entry
    EXPECT_FALSE(symmetryWarning(db, {}).has_value());
    db.hydrostaticStiffness(1, 4) = 1.0;  // sway-pitch, both diagonals 0: a contradiction
    w = symmetryWarning(db, {});
    ASSERT_TRUE(w.has_value());
    EXPECT_CONTAINS(*w, "hydrostaticStiffness(sway, pitch) = 1, where a diagonal term is 0");
    // A crossBody block towards another database, scaled by both databases' diagonals.
    db = symmetricDb();
    HydroDatabase other = symmetricDb();
    other.name = "spar";
    HydroCrossBlock block;
    block.otherName = "spar";
    block.addedMass = {MatrixX::Zero(6, 6), MatrixX::Zero(6, 6)};
    block.damping = block.addedMass;
    block.addedMass[0](2, 5) = 1.0;  // heave-yaw: 1 / sqrt(102 * 105) = 9.66e-3
    db.crossBody.push_back(block);
    EXPECT_FALSE(symmetryWarning(db, {nullptr}).has_value());  // a block the case leaves out is not checked
    w = symmetryWarning(db, {&other});
    ASSERT_TRUE(w.has_value());
    EXPECT_CONTAINS(*w, "crossBody/spar/addedMass(heave, yaw) = 1 at 1 rad/s, 9.66e-03");
}
