// Unit tests of the writers: frequency folder names, number formatting, the per-frequency response files (read
// back with the project's own dictionary parser), the postProcessing tables and the all-or-nothing writing of a
// run's output into its case.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "TestSupport.hpp"
#include "core/NumberFormat.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"
#include "functionObjects/FunctionObjects.hpp"
#include "model/Control.hpp"
#include "writers/CaseOutput.hpp"
#include "writers/ResponseWriter.hpp"
#include "writers/TimeName.hpp"

using namespace ofreq;
using testsupport::TempDir;
using testsupport::thrown;
namespace fs = std::filesystem;

namespace {

std::string folderName(double omega) {
    return frequencyFolderNames({omega}).at(0);
}

}  // namespace

// ------------------------------------------------------------------------------------------------ folder names

TEST(WritersFolderNames, LikeOpenFoamTimeNames) {
    EXPECT_EQ(folderName(0.30000000000000004), "0.3");  // 0.1 + 0.2
    EXPECT_EQ(folderName(0.1 + 0.2), "0.3");
    EXPECT_EQ(folderName(1), "1");
    EXPECT_EQ(folderName(1e-05), "1e-05");
    EXPECT_EQ(folderName(0), "0");
    EXPECT_EQ(folderName(-0.0), "0");
    EXPECT_EQ(folderName(1.5), "1.5");
    EXPECT_EQ(folderName(12.5), "12.5");
    EXPECT_EQ(folderName(0.7000000000000001), "0.7");  // 0.1 + 6 * 0.1
}

TEST(WritersFolderNames, UniqueAcrossTheRun) {
    const std::vector<double> run{0.1, 0.2, 0.30000000000000004, 1.0};
    EXPECT_EQ(frequencyFolderNames(run), (std::vector<std::string>{"0.1", "0.2", "0.3", "1"}));
    // Two frequencies that share their first 6 digits get enough digits to tell them apart.
    const std::vector<std::string> close = frequencyFolderNames({0.1, 0.1000001});
    ASSERT_EQ(close.size(), 2u);
    EXPECT_NE(close[0], close[1]);
    EXPECT_EQ(close[0], "0.1");
    EXPECT_EQ(close[1], "0.1000001");
    // Each name reads back as its frequency to within the digits it shows.
    for (std::size_t i = 0; i < close.size(); ++i)
        EXPECT_NEAR(std::stod(close[i]), (std::vector<double>{0.1, 0.1000001})[i], 1e-12);
}

TEST(WritersFolderNames, CollisionsAreAnErrorNamingTheFolder) {
    // 0.3 and 0.30000000000000004 differ by 5.6e-17: no folder name can tell them apart.
    const InputError e = thrown<InputError>([] { frequencyFolderNames({0.5, 0.3, 0.30000000000000004}); });
    EXPECT_EQ(e.where().file, "system/controlDict");
    EXPECT_CONTAINS(e.where().path, "frequencies");
    EXPECT_CONTAINS(e.what(), "0.3");
    EXPECT_CONTAINS(e.what(), "folder");
    EXPECT_THROW(frequencyFolderNames({1.0, 1.0 + 1e-14}), InputError);
}

// ------------------------------------------------------------------------------------------------ numbers

TEST(WritersNumbers, SignificantDigitsInTheShortestForm) {
    EXPECT_EQ(formatNumber(3.14159265, 3), "3.14");
    EXPECT_EQ(formatNumber(1.0 / 3.0, 10), "0.3333333333");
    EXPECT_EQ(formatNumber(2.0 / 3.0, 4), "0.6667");
    EXPECT_EQ(formatNumber(0.5, 10), "0.5");  // no trailing zeros
    EXPECT_EQ(formatNumber(1e-05, 10), "1e-05");
    EXPECT_EQ(formatNumber(123456789012.0, 10), "1.23456789e+11");
    EXPECT_EQ(formatNumber(-1.5, 10), "-1.5");
    EXPECT_EQ(formatNumber(100, 10), "100");
    EXPECT_EQ(formatNumber(0.1, 17), "0.10000000000000001");  // 17 digits round-trip a double
    EXPECT_EQ(std::stod(formatNumber(0.1, 17)), 0.1);
}

TEST(WritersNumbers, NegativeZeroIsWrittenAsZero) {
    EXPECT_EQ(formatNumber(-0.0, 10), "0");
    EXPECT_EQ(formatNumber(0.0, 10), "0");
    std::string s = "x=";
    appendNumber(s, -0.0, 5);
    appendNumber(s, 2.5, 5);
    EXPECT_EQ(s, "x=02.5");  // appended, not replaced
}

// ------------------------------------------------------------------------------------------------ response files

namespace {

const Complex I(0, 1);

// Two bodies, float (surge heave pitch) and spar (heave); two frequencies; two directions.
CaseModel twoBodyModel(const fs::path& caseDir = {}) {
    CaseModel m;
    m.caseDir = caseDir;
    m.control.frequencies = {0.5, 2};
    m.control.directions = {0, 45};
    m.control.outputs = {Quantity::motion, Quantity::velocity, Quantity::acceleration};
    m.control.writePrecision = 10;
    Body f;
    f.name = "float";
    f.dofs = {Dof::surge, Dof::heave, Dof::pitch};
    Body s;
    s.name = "spar";
    s.dofs = {Dof::heave};
    m.bodies = {f, s};
    return m;
}

RunResults twoBodyResults() {
    RunResults r;
    r.layout = globalLayout(twoBodyModel());  // rows 0-2 the float, row 3 the spar
    MatrixXc x0(4, 2);  // rows: float surge, heave, pitch, spar heave; columns: directions 0 and 45
    x0 << Complex(1, 2), Complex(4, -1), Complex(-3, 0), Complex(0, 0), Complex(0, 0.25), Complex(1e-5, 0),
        Complex(-1, -0.5), Complex(2, 0);
    MatrixXc x1(4, 2);
    x1 << Complex(1, 0), Complex(0, 1), Complex(-1, -0.0), Complex(3, 4), Complex(0, -2), Complex(-0.0, -0.0),
        Complex(1, 1), Complex(-1, 0);
    r.motion = {x0, x1};
    return r;
}

// The value of body `name` in a parsed response file: rows per direction of (re im) per DOF.
std::vector<std::vector<Complex>> readValue(const dict::Dictionary& d, const std::string& name) {
    dict::ValueReader r(d.subDict(name).lookup("value"));
    std::vector<std::vector<Complex>> rows;
    r.open("value");
    while (!r.closeIfNext()) {
        r.open("row");
        rows.emplace_back();
        while (!r.closeIfNext()) rows.back().push_back(r.complex());
    }
    r.finish();
    return rows;
}

void expectClose(Complex actual, Complex expected, const std::string& what) {
    const double tol = 1e-9 * std::max(1.0, std::abs(expected));  // 10 significant digits
    EXPECT_NEAR(actual.real(), expected.real(), tol) << what;
    EXPECT_NEAR(actual.imag(), expected.imag(), tol) << what;
}

}  // namespace

TEST(WritersResponseFile, IsADictionaryThatReadsBack) {
    const CaseModel m = twoBodyModel();
    const RunResults r = twoBodyResults();
    const std::string text = responseFile(m, r, 0, Quantity::motion, "0.5");
    const dict::Dictionary d = dict::parseString(text, "0.5/motion", "motion");

    EXPECT_NO_THROW(d.checkClass("bodyResponse"));
    ASSERT_NE(d.header(), nullptr);
    ASSERT_NE(d.header()->find("location"), nullptr);
    EXPECT_EQ(d.header()->lookup("location").tokens().at(0).text, "0.5");
    EXPECT_EQ(d.header()->lookup("location").tokens().at(0).kind, dict::Token::Kind::String);
    EXPECT_EQ(dict::readWord(d.header()->lookup("object")), "motion");
    EXPECT_EQ(dict::readNumber(d.lookup("frequency")), 0.5);
    EXPECT_EQ(dict::readNumberList(d.lookup("directions")), (std::vector<double>{0, 45}));
    EXPECT_EQ(dict::readWordList(d.subDict("float").lookup("dofs")),
              (std::vector<std::string>{"surge", "heave", "pitch"}));
    EXPECT_EQ(dict::readWordList(d.subDict("spar").lookup("dofs")), (std::vector<std::string>{"heave"}));
    // Bodies in the order of constant/bodies.
    std::vector<std::string> bodies;
    for (const dict::Entry& e : d.entries())
        if (e.isDict() && e.keyword() != "FoamFile") bodies.push_back(e.keyword());
    EXPECT_EQ(bodies, (std::vector<std::string>{"float", "spar"}));

    const auto f = readValue(d, "float");
    ASSERT_EQ(f.size(), 2u);     // one row per direction
    ASSERT_EQ(f[0].size(), 3u);  // one (re im) per DOF
    expectClose(f[0][0], Complex(1, 2), "float surge, 0 deg");
    expectClose(f[0][1], Complex(-3, 0), "float heave, 0 deg");
    expectClose(f[0][2], Complex(0, 0.25), "float pitch, 0 deg");
    expectClose(f[1][0], Complex(4, -1), "float surge, 45 deg");
    expectClose(f[1][2], Complex(1e-5, 0), "float pitch, 45 deg");
    const auto s = readValue(d, "spar");
    ASSERT_EQ(s.size(), 2u);
    ASSERT_EQ(s[0].size(), 1u);
    expectClose(s[0][0], Complex(-1, -0.5), "spar heave, 0 deg");  // rows from the spar's offset (3)
    expectClose(s[1][0], Complex(2, 0), "spar heave, 45 deg");

    // The convention is stated in the file.
    EXPECT_CONTAINS(text, "exp(+i omega t)");
    EXPECT_CONTAINS(text, "m/m");
    EXPECT_CONTAINS(text, "rad/m");
}

TEST(WritersResponseFile, VelocityAndAccelerationAreDerivativesOfTheMotion) {
    // velocity = i w X, acceleration = -w^2 X. At w = 2 (frequency index 1), for float surge at 0 degrees,
    // X = 1: velocity 2i, acceleration -4; for float heave at 45 degrees, X = 3 + 4i: velocity 2i (3 + 4i) =
    // -8 + 6i, acceleration -4 (3 + 4i) = -12 - 16i.
    const CaseModel m = twoBodyModel();
    const RunResults r = twoBodyResults();
    const dict::Dictionary v =
        dict::parseString(responseFile(m, r, 1, Quantity::velocity, "2"), "2/velocity", "velocity");
    const dict::Dictionary a =
        dict::parseString(responseFile(m, r, 1, Quantity::acceleration, "2"), "2/acceleration", "acceleration");
    EXPECT_EQ(dict::readWord(v.header()->lookup("object")), "velocity");
    EXPECT_EQ(dict::readNumber(v.lookup("frequency")), 2);
    const auto fv = readValue(v, "float");
    const auto fa = readValue(a, "float");
    expectClose(fv[0][0], Complex(0, 2), "velocity float surge 0 deg");
    expectClose(fa[0][0], Complex(-4, 0), "acceleration float surge 0 deg");
    expectClose(fv[1][1], Complex(-8, 6), "velocity float heave 45 deg");
    expectClose(fa[1][1], Complex(-12, -16), "acceleration float heave 45 deg");
    // Every entry, against the definitions.
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
            const Complex x = r.motion[1](i, j);
            expectClose(fv[j][i], Complex(0, 2) * x, "velocity");
            expectClose(fa[j][i], -4.0 * x, "acceleration");
        }
    EXPECT_EQ(Quantity::motion.factor(3), Complex(1, 0));
    EXPECT_EQ(Quantity::velocity.factor(3), Complex(0, 3));
    EXPECT_EQ(Quantity::acceleration.factor(3), Complex(-9, 0));
}

TEST(WritersResponseFile, WritePrecisionAndNoNegativeZeros) {
    CaseModel m = twoBodyModel();
    m.control.writePrecision = 4;
    RunResults r = twoBodyResults();
    r.motion[0](0, 0) = Complex(1.0 / 3.0, -2.0 / 3.0);
    const std::string text = responseFile(m, r, 0, Quantity::motion, "0.5");
    EXPECT_CONTAINS(text, "(0.3333 -0.6667)");
    // -0 parts (float heave and pitch at 45 degrees, frequency 2) are written as 0.
    const std::string t1 = responseFile(twoBodyModel(), twoBodyResults(), 1, Quantity::motion, "2");
    EXPECT_EQ(t1.find("-0 "), std::string::npos) << t1;
    EXPECT_EQ(t1.find("-0)"), std::string::npos) << t1;
    EXPECT_EQ(t1.find("(-0"), std::string::npos) << t1;
}

// ------------------------------------------------------------------------------------------------ tables

namespace {

struct Row {
    double omega, direction;
    std::string dof;
    double amplitude, phase, re, im;
};

// The data lines of a postProcessing table, and its header lines.
std::vector<Row> readTable(const std::string& text, std::vector<std::string>* header = nullptr) {
    std::istringstream in(text);
    std::string line;
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            if (header) header->push_back(line);
            continue;
        }
        std::istringstream ls(line);
        Row r;
        ls >> r.omega >> r.direction >> r.dof >> r.amplitude >> r.phase >> r.re >> r.im;
        EXPECT_FALSE(ls.fail()) << line;
        std::string extra;
        EXPECT_FALSE(ls >> extra) << "more than 7 columns: " << line;
        rows.push_back(r);
    }
    return rows;
}

}  // namespace

TEST(WritersTable, ColumnsAmplitudePhaseRealImag) {
    const CaseModel m = twoBodyModel();
    const RunResults r = twoBodyResults();
    std::vector<std::string> header;
    const std::vector<Row> rows = readTable(responseTable(m, r, 0, Quantity::motion), &header);
    ASSERT_FALSE(header.empty());
    EXPECT_EQ(header.back(),
              "# omega[rad/s] direction[deg] dof amplitude[m/m|rad/m] phase[deg] real[m/m|rad/m] imag[m/m|rad/m]");
    bool namesConvention = false;
    for (const std::string& h : header)
        namesConvention = namesConvention || h.find("exp(+i omega t)") != std::string::npos;
    EXPECT_TRUE(namesConvention);

    // One line per frequency, direction and DOF, in that nesting: 2 x 2 x 3.
    ASSERT_EQ(rows.size(), 12u);
    const char* dofs[3] = {"surge", "heave", "pitch"};
    for (std::size_t k = 0; k < rows.size(); ++k) {
        EXPECT_EQ(rows[k].omega, (k < 6 ? 0.5 : 2.0)) << k;
        EXPECT_EQ(rows[k].direction, (k % 6 < 3 ? 0.0 : 45.0)) << k;
        EXPECT_EQ(rows[k].dof, dofs[k % 3]) << k;
    }
    // Hand values (motion at w = 2, rows 6..11):
    //   surge  0 deg:  1        -> amplitude 1, phase 0
    //   heave  0 deg: -1 - 0i   -> amplitude 1, phase 180 (not -180: the range is (-180, 180])
    //   pitch  0 deg: -2i       -> amplitude 2, phase -90
    //   surge 45 deg:  i        -> amplitude 1, phase 90
    //   heave 45 deg:  3 + 4i   -> amplitude 5, phase atan(4/3) = 53.13010235415598 degrees
    //   pitch 45 deg: -0 - 0i   -> amplitude 0, phase 0
    struct Want {
        double amplitude, phase, re, im;
    };
    const Want want[6] = {{1, 0, 1, 0}, {1, 180, -1, 0}, {2, -90, 0, -2}, {1, 90, 0, 1}, {5, 53.13010235415598, 3, 4},
                          {0, 0, 0, 0}};
    for (int k = 0; k < 6; ++k) {
        const Row& row = rows[6 + k];
        EXPECT_NEAR(row.amplitude, want[k].amplitude, 1e-9) << k;
        EXPECT_NEAR(row.phase, want[k].phase, 1e-8) << k;
        EXPECT_NEAR(row.re, want[k].re, 1e-9) << k;
        EXPECT_NEAR(row.im, want[k].im, 1e-9) << k;
        EXPECT_GT(row.phase, -180) << k;
        EXPECT_LE(row.phase, 180) << k;
    }
    // At w = 0.5, float surge 0 deg: 1 + 2i -> amplitude sqrt 5, phase atan2(2, 1) = 63.43494882292201 degrees.
    EXPECT_NEAR(rows[0].amplitude, std::sqrt(5.0), 1e-9);
    EXPECT_NEAR(rows[0].phase, 63.43494882292201, 1e-8);
}

TEST(WritersTable, OtherBodiesAndQuantities) {
    const CaseModel m = twoBodyModel();
    const RunResults r = twoBodyResults();
    // spar (offset 3): one DOF, 2 x 2 lines. Acceleration at w = 0.5: -0.25 X; X = -1 - 0.5i at 0 deg gives
    // 0.25 + 0.125i: amplitude 0.2795084972, phase atan2(0.125, 0.25) = 26.56505117707799 degrees.
    const std::vector<Row> a = readTable(responseTable(m, r, 1, Quantity::acceleration));
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a[0].dof, "heave");
    EXPECT_NEAR(a[0].re, 0.25, 1e-12);
    EXPECT_NEAR(a[0].im, 0.125, 1e-12);
    EXPECT_NEAR(a[0].amplitude, std::sqrt(0.25 * 0.25 + 0.125 * 0.125), 1e-10);
    EXPECT_NEAR(a[0].phase, 26.56505117707799, 1e-8);
    // Velocity at w = 2 of X = -1 at 45 deg: -2i, phase -90.
    const std::vector<Row> v = readTable(responseTable(m, r, 1, Quantity::velocity));
    EXPECT_NEAR(v[3].im, -2, 1e-12);
    EXPECT_NEAR(v[3].phase, -90, 1e-9);
}

TEST(WritersTable, PhaseJustBelowMinus180IsWrittenInsideTheRange) {
    // X = -1 - 1e-15 i (round-off beside a real negative response): arg X = -180 + 5.7e-14 degrees, which
    // rounds to -180 at 10 significant digits. The written phase must stay in (-180, 180], i.e. read 180.
    // BUG (src/writers/ResponseWriter.cpp, responseTable): the phase is brought into (-180, 180] before it is
    // rounded to writePrecision digits, so the file says -180.
    CaseModel m = twoBodyModel();
    RunResults r = twoBodyResults();
    r.motion[0](0, 0) = Complex(-1, -1e-15);
    const std::vector<Row> rows = readTable(responseTable(m, r, 0, Quantity::motion));
    EXPECT_NEAR(std::abs(rows[0].phase), 180, 1e-8);
    EXPECT_GT(rows[0].phase, -180);
    EXPECT_LE(rows[0].phase, 180);
}

// ------------------------------------------------------------------------------------------ the function objects

namespace {

// What oFreq writes of a run whose outputs are response quantities alone: the function objects of the model's
// outputs executed on `results`, written in one transaction.
void writeThroughFunctionObjects(const CaseModel& m, const RunResults& results) {
    FunctionObjects functions(m);
    const GlobalAssembler assembler(m);
    functions.execute(assembler, results);
    functions.write({});
}

bool stagingLeft(const fs::path& caseDir) {
    for (const auto& e : fs::directory_iterator(caseDir))
        if (e.path().filename().string().rfind(".oFreq-staging", 0) == 0) return true;
    return false;
}

// A case that already holds the output of an earlier run: 0.5/ with an old motion and a stray file, 0.7/ from a
// frequency this run does not have, and constant/.
void earlierRun(const TempDir& dir) {
    testsupport::writeFile(dir / "0.5/motion", "old motion\n");
    testsupport::writeFile(dir / "0.5/stale", "left over\n");
    testsupport::writeFile(dir / "0.7/motion", "another run\n");
    testsupport::writeFile(dir / "constant/bodies", "float { }\n");
}

void expectEarlierRunUntouched(const TempDir& dir) {
    EXPECT_EQ(testsupport::readFile(dir / "0.5/motion"), "old motion\n");
    EXPECT_EQ(testsupport::readFile(dir / "0.5/stale"), "left over\n");
    EXPECT_FALSE(fs::exists(dir / "0.5/velocity"));
    EXPECT_FALSE(fs::exists(dir / "2"));
    EXPECT_EQ(testsupport::readFile(dir / "0.7/motion"), "another run\n");
    EXPECT_FALSE(stagingLeft(dir.path()));
}

}  // namespace

TEST(WritersCaseOutput, ReplacesFrequencyFoldersAndWritesTables) {
    TempDir dir;
    earlierRun(dir);
    const CaseModel m = twoBodyModel(dir.path());
    const RunResults r = twoBodyResults();
    writeThroughFunctionObjects(m, r);

    for (const char* q : {"motion", "velocity", "acceleration"}) {
        for (const char* f : {"0.5", "2"}) {
            const fs::path p = dir / (std::string(f) + "/" + q);
            ASSERT_TRUE(fs::is_regular_file(p)) << p;
            const dict::Dictionary d = dict::parseFile(dir.path(), std::string(f) + "/" + q, q);
            EXPECT_NO_THROW(d.checkClass("bodyResponse"));
            EXPECT_EQ(dict::readNumber(d.lookup("frequency")), std::stod(f));
        }
        for (const char* b : {"float", "spar"}) {
            const fs::path p = dir / (std::string("postProcessing/") + q + "/" + b + ".dat");
            ASSERT_TRUE(fs::is_regular_file(p)) << p;
        }
    }
    // The old folder was replaced, not merged into.
    EXPECT_FALSE(fs::exists(dir / "0.5/stale"));
    EXPECT_NE(testsupport::readFile(dir / "0.5/motion"), "old motion\n");
    // What the run does not write is left alone.
    EXPECT_EQ(testsupport::readFile(dir / "0.7/motion"), "another run\n");
    EXPECT_TRUE(fs::exists(dir / "constant/bodies"));
    EXPECT_FALSE(stagingLeft(dir.path()));
    // The table holds what responseTable gives.
    EXPECT_EQ(testsupport::readFile(dir / "postProcessing/motion/float.dat"), responseTable(m, r, 0, Quantity::motion));

    // A re-run replaces again.
    RunResults r2 = twoBodyResults();
    r2.motion[0](0, 0) = Complex(42, 0);
    writeThroughFunctionObjects(m, r2);
    const dict::Dictionary d = dict::parseFile(dir.path(), "0.5/motion", "motion");
    EXPECT_EQ(readValue(d, "float")[0][0], Complex(42, 0));
    EXPECT_FALSE(stagingLeft(dir.path()));
}

TEST(WritersCaseOutput, AFailureLeavesTheCaseAsItWas) {
    // postProcessing is a file, so its folder cannot be made: the write must fail before anything is moved.
    TempDir dir;
    earlierRun(dir);
    testsupport::writeFile(dir / "postProcessing", "not a folder\n");
    const CaseModel m = twoBodyModel(dir.path());
    EXPECT_THROW(writeThroughFunctionObjects(m, twoBodyResults()), std::runtime_error);
    expectEarlierRunUntouched(dir);
    EXPECT_EQ(testsupport::readFile(dir / "postProcessing"), "not a folder\n");
}

TEST(WritersCaseOutput, AFailureWhileWritingLeavesNothingBehind) {
    // A body whose table cannot be created: a 300-character name is longer than a file name may be (255).
    TempDir dir;
    earlierRun(dir);
    CaseModel m = twoBodyModel(dir.path());
    m.bodies[1].name = std::string(300, 'x');
    EXPECT_THROW(writeThroughFunctionObjects(m, twoBodyResults()), std::runtime_error);
    expectEarlierRunUntouched(dir);
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));
}

TEST(WritersFunctionObjects, AnUnknownOutputIsAnErrorAtItsLine) {
    // controlDict's outputs: a name that is neither a response quantity nor in the table of function objects.
    Log log;
    CaseModel m = twoBodyModel();
    m.control = readControl(dict::parseString("frequencies (0.5);\noutputs\n(\n    motion\n    speed\n);\n",
                                              "system/controlDict", "controlDict"),
                            log);
    const InputError e = thrown<InputError>([&] { FunctionObjects functions(m); });
    EXPECT_EQ(e.where().file, "system/controlDict");
    EXPECT_EQ(e.where().firstLine, 5);
    EXPECT_CONTAINS(e.what(),
                    "found the unknown output 'speed', expected motion, velocity, acceleration, "
                    "derivative<N> (N = 3 to 99), points, forces, power, statistics or naturalFrequencies");
}

TEST(WritersFunctionObjects, TheTableOrdersTheTargetsAndEachOutputWritesWhatItComputed) {
    // outputs lists forces before points: the targets follow the table (responses, points, forces), not controlDict.
    TempDir dir;
    testsupport::writeFile(dir / "constant/points", "bow { body float; position (1 0 0); }\n");
    CaseModel m = twoBodyModel(dir.path());
    Log log;
    m.control = readControl(dict::parseString("frequencies (0.5 2);\ndirections (0 45);\n"
                                              "outputs (motion velocity acceleration forces points);\n",
                                              "system/controlDict", "controlDict"),
                            log);
    FunctionObjects functions(m);
    const GlobalAssembler assembler(m);
    const RunResults r = twoBodyResults();
    functions.execute(assembler, r);
    const std::vector<OutputTarget> targets = functions.targets();
    std::vector<std::string> paths;
    for (const OutputTarget& t : targets) paths.push_back(t.path);
    EXPECT_EQ(paths, (std::vector<std::string>{"0.5", "2", "postProcessing/motion", "postProcessing/velocity",
                                               "postProcessing/acceleration", "postProcessing/points/motion",
                                               "postProcessing/points/velocity", "postProcessing/points/acceleration",
                                               "postProcessing/forces"}));
    std::vector<std::string> files;
    for (const OutputFile& f : targets[0].files) files.push_back(f.name);
    EXPECT_EQ(files, (std::vector<std::string>{"motion", "velocity", "acceleration", "pointMotion", "pointVelocity",
                                               "pointAcceleration", "forces"}));
    // The bow, 1 m ahead of the float's reference point: x_p = xi + theta x (1 0 0) = (surge, 0, heave - pitch);
    // at 0.5 rad/s, direction 0: surge 1+2i, heave -3, pitch 0.25i (twoBodyResults).
    const dict::Dictionary d = dict::parseString(targets[0].files[3].text(), "0.5/pointMotion", "pointMotion");
    EXPECT_NO_THROW(d.checkClass("pointResponse"));
    const auto rows = readValue(d, "bow");
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[0].size(), 3u);
    expectClose(rows[0][0], Complex(1, 2), "bow x");
    expectClose(rows[0][1], Complex(0, 0), "bow y");
    expectClose(rows[0][2], Complex(-3, -0.25), "bow z");
    // Its velocity: i omega times that.
    const dict::Dictionary v = dict::parseString(targets[0].files[4].text(), "0.5/pointVelocity", "pointVelocity");
    expectClose(readValue(v, "bow")[0][2], 0.5 * I * Complex(-3, -0.25), "bow z velocity");
}
