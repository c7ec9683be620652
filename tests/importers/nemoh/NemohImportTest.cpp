// nemohToOFreq's modules: Nemoh.cal, the .tec results, the Mechanics matrices, the conventions, and the import
// of the two hand-built runs in data/ (numbers in make_test_data.py; every expected value below is worked out
// by hand from them and from the documented conversions, never taken from the importer's output).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../common/ImportTestSupport.hpp"
#include "core/Errors.hpp"
#include "importers/WaveNumber.hpp"
#include "importers/nemoh/NemohCal.hpp"
#include "importers/nemoh/NemohConventions.hpp"
#include "importers/nemoh/NemohImport.hpp"
#include "importers/nemoh/NemohMatrix.hpp"
#include "importers/nemoh/NemohTec.hpp"

using namespace ofreq;
using namespace ofreq::import;
using namespace ofreq::import::nemoh;
namespace fs = std::filesystem;

// The message must contain `part`; prints the message when it does not.
#define EXPECT_HAS(text, part)                                         \
    do {                                                               \
        const std::string message_ = (text);                           \
        EXPECT_NE(message_.find(part), std::string::npos) << message_; \
    } while (0)

namespace {

const fs::path data = NEMOH_TEST_DATA;
constexpr double pi = 3.14159265358979323846;

using importtest::Imported;
using importtest::lines;

struct RunOptions {
    std::vector<std::string> bodyNames;
    std::vector<Vector3> referencePoints;
};
// importNemoh on the run directory `dir` (named `dir` in messages), with -bodies and -referencePoint as given.
Imported importRun(const fs::path& dir, const std::string&, const RunOptions& o) {
    ImportRequest r;
    r.input = dir.string();
    r.bodies = o.bodyNames;
    for (const Vector3& p : o.referencePoints) r.referencePoints.push_back({"", p});
    Log log;
    Imported out;
    out.imported = importNemoh(r, NemohOptions{}, log);
    out.log = lines(log);
    return out;
}

// A file with `text` in a fresh temporary directory.
fs::path writeTemp(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() /
                         ("ofreq-nemoh-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
}

// The message of the InputError thrown by f, or "" when none is thrown.
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void copyTree(const fs::path& from, const fs::path& to) {
    fs::remove_all(to);
    fs::create_directories(to);
    fs::copy(from, to, fs::copy_options::recursive);
}

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void replaceInFile(const fs::path& p, const std::string& from, const std::string& to) {
    std::string s = readText(p);
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    std::ofstream(p) << s;
}

const std::string calText =
    "--- Environment ---\n"
    "1025.0\t\t! RHO\n"
    "9.81\t\t! G\n"
    "0.\t\t! DEPTH\n"
    "0.\t0.\t! XEFF YEFF\n"
    "--- Description of floating bodies ---\n"
    "1\t\t! Number of bodies\n"
    "--- Body 1 ---\n"
    "mesh\\cyl.dat\n"
    "100 90\t! Number of points and number of panels\n"
    "2\t\t! Number of degrees of freedom\n"
    "1 0. 0. 1. 0. 0. 0.\t! Heave\n"
    "2 0. 1. 0. 0. 0. -2.\t! Pitch about a point\n"
    "2\t\t! Number of resulting generalised forces\n"
    "1 0. 0. 1. 0. 0. 0.\t! Force in z direction\n"
    "2 0. 1. 0. 0. 0. -2.\t! Moment force in y direction about a point\n"
    "0\t\t! Number of lines of additional information\n"
    "--- Load cases to be solved ---\n"
    "1 3 0.1 0.3\t! Freq type, number, min, max\n"
    "3 -45. 45.\t! Number of wave directions, Min and Max (degrees)\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

}  // namespace

// --- Nemoh.cal

TEST(NemohCal, ReadsEnvironmentBodiesDofsRotationCentreAndDirections) {
    const TextFile f(writeTemp("Nemoh.cal", calText), "Nemoh.cal");
    const NemohCal cal = readNemohCal(f);
    EXPECT_EQ(cal.rho, 1025);
    EXPECT_EQ(cal.g, 9.81);
    EXPECT_EQ(cal.depth, 0);
    ASSERT_EQ(cal.bodies.size(), 1u);
    EXPECT_EQ(cal.bodies[0].meshFile, "mesh\\cyl.dat");
    EXPECT_EQ(cal.bodies[0].dofs, (std::vector<Dof>{Dof::heave, Dof::pitch}));
    ASSERT_TRUE(cal.bodies[0].rotationCentre.has_value());
    EXPECT_EQ(*cal.bodies[0].rotationCentre, Vector3(0, 0, -2));
    EXPECT_EQ(cal.directions(), (std::vector<double>{-45, 0, 45}));  // -45 + 90 k / 2
}

TEST(NemohCal, ReadsTheVersion2LoadCaseLineWithoutAFrequencyType) {
    const TextFile f(writeTemp("Nemoh.cal", replaced(calText, "1 3 0.1 0.3", "3 0.1 0.3")), "Nemoh.cal");
    EXPECT_EQ(readNemohCal(f).nDirections, 3);
}

TEST(NemohCal, RejectsWhatOFreqCannotRepresentNamingTheLine) {
    const auto err = [](const std::string& text) {
        const TextFile f(writeTemp("Nemoh.cal", text), "Nemoh.cal");
        return errorOf([&] { readNemohCal(f); });
    };
    // A mode not along a coordinate axis (line 12).
    EXPECT_HAS(err(replaced(calText, "1 0. 0. 1. 0. 0. 0.\t! Heave", "1 0. 1. 1. 0. 0. 0.\t! Heave")),
               "Nemoh.cal:12: found the direction (0 1 1), expected a coordinate axis");
    // Two rotations about different points.
    std::string two = replaced(calText, "2\t\t! Number of degrees of freedom\n1 0. 0. 1. 0. 0. 0.\t! Heave\n",
                               "2\t\t! Number of degrees of freedom\n2 1. 0. 0. 0. 0. -1.\t! Roll\n");
    EXPECT_HAS(err(two), "Nemoh.cal:13: found the rotation point (0 0 -2), expected (0 0 -1)");
    // A generalised force that is not the DOF's.
    EXPECT_HAS(err(replaced(calText, "2 0. 1. 0. 0. 0. -2.\t! Moment", "2 0. 1. 0. 0. 0. -3.\t! Moment")),
               "Nemoh.cal:16: found the generalised force pitch about (0 0 -3), expected pitch about (0 0 -2)");
    // A DOF twice.
    EXPECT_HAS(err(replaced(calText, "2 0. 1. 0. 0. 0. -2.\t! Pitch", "1 0. 0. 1. 0. 0. 0.\t! Pitch")),
               "Nemoh.cal:13: found heave twice");
    // A mode count that does not fit: 3 DOFs announced, the force count line read as a mode line.
    EXPECT_HAS(err(replaced(calText, "2\t\t! Number of degrees of freedom", "3\t\t! Number of degrees of freedom")),
               "Nemoh.cal:14: found 1 numbers, expected 7");
    // Truncated.
    EXPECT_HAS(err(calText.substr(0, calText.find("--- Load"))),
               "Nemoh.cal:17: found the end of the file, expected the '--- Load cases");
    // Not a number, NaN.
    EXPECT_HAS(err(replaced(calText, "9.81\t\t! G", "9.8l\t\t! G")),
               "Nemoh.cal:3: found '9.8l' in field 1, expected a finite number");
    EXPECT_HAS(err(replaced(calText, "1025.0", "NaN")),
               "Nemoh.cal:2: found 'NaN' in field 1, expected a finite number");
}

// --- .tec files

TEST(NemohTec, ParsesFortranNumbersIncludingExponentsThatLostTheirE) {
    double v = 0;
    EXPECT_TRUE(parseFortranNumber("0.5000000E+00", v));
    EXPECT_EQ(v, 0.5);
    EXPECT_TRUE(parseFortranNumber("-0.1234567-100", v));  // Fortran E14.7 of -1.234567e-101
    EXPECT_EQ(v, -1.234567e-101);
    EXPECT_TRUE(parseFortranNumber("0.25D+01", v));
    EXPECT_EQ(v, 2.5);
    EXPECT_FALSE(parseFortranNumber("0.5E+0x", v));
    EXPECT_EQ(integersIn("Motion of body   12 in DoF   3"), (std::vector<int>{12, 3}));
}

TEST(NemohTec, ReadsRowsWrappedAtEightyNumbersPerLine) {
    // 40 labels: a row is 1 + 80 numbers, which Fortran's 80(X,E14.7) writes as 80 on one line and 1 on the next.
    std::string t = "VARIABLES=\"f (Hz)\"\n";
    for (int k = 1; k <= 40; ++k)
        t += "\"A   1" + std::string(k < 10 ? "   " : "  ") + std::to_string(k) + "\" \"B   1" +
             std::string(k < 10 ? "   " : "  ") + std::to_string(k) + "\"\n";
    t += "Zone t=\"Motion of body    1 in DoF   1\",I=     1,F=POINT\n";
    for (int k = 0; k < 80; ++k) t += " 0.1000000E+01";
    t += "\n 0.7000000E+01\n";
    const TextFile f(writeTemp("wrapped.tec", t), "wrapped.tec");
    const TecFile tec = readNemohTec(f);
    EXPECT_EQ(tec.variable, FrequencyVariable::hertz);
    ASSERT_EQ(tec.labels.size(), 40u);
    ASSERT_EQ(tec.zones.size(), 1u);
    ASSERT_EQ(tec.zones[0].rows[0].size(), 81u);
    EXPECT_EQ(tec.zones[0].rows[0][80], 7.0);
}

TEST(NemohTec, NamesTheLineOfTruncatedShortAndBadRows) {
    const std::string good = readText(data / "singleBody/results/RadiationCoefficients.tec");
    const auto err = [](const std::string& text) {
        const TextFile f(writeTemp("r.tec", text), "results/RadiationCoefficients.tec");
        return errorOf([&] { readNemohTec(f); });
    };
    // Truncated in the last zone: 24 lines of 25.
    std::string cut = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
    EXPECT_HAS(err(cut),
               "results/RadiationCoefficients.tec:24: found the end of the file in row 2 of zone 'Motion of body    1 "
               "in DoF   6', expected 2 rows of 13 numbers");
    // A row with one number missing (line 9, the first data row).
    std::string shortRow =
        replaced(good, "  0.5000000E+00  0.1000000E+04  0.1000000E+02", "  0.5000000E+00  0.1000000E+04");
    EXPECT_HAS(err(shortRow), "RadiationCoefficients.tec:9: found 12 numbers in row 1");
    EXPECT_HAS(err(replaced(good, "0.1000000E+04", "NaN")),
               "RadiationCoefficients.tec:9: found 'NaN' in field 2, expected a finite number");
    EXPECT_HAS(err(replaced(good, "\"A   1   3\" \"B   1   3\"", "\"A   1   3\" \"B   1   4\"")),
               "RadiationCoefficients.tec:4: found the label line");
    EXPECT_HAS(err(replaced(good, "VARIABLES=\"w (rad/s)\"", "VARIABLES=\"k (1/m)\"")),
               "RadiationCoefficients.tec:1: found the frequency variable \"k (1/m)\"");
}

// --- Mechanics matrices

TEST(NemohMatrix, ReadsASquareMatrixAndRejectsRaggedOnes) {
    const TextFile ok(writeTemp("Kh.dat", " 0.1E+01 0.2E+01\n 0.3E+01 0.4E+01\n"), "Mechanics/Kh.dat");
    const SquareMatrix m = readSquareMatrix(ok, "hydrostatic stiffness");
    EXPECT_EQ(m.values, (MatrixX(2, 2) << 1, 2, 3, 4).finished());
    const TextFile ragged(writeTemp("Kh.dat", " 1 2\n 3\n"), "Mechanics/Kh.dat");
    EXPECT_HAS(errorOf([&] { readSquareMatrix(ragged, "hydrostatic stiffness"); }),
               "Mechanics/Kh.dat:2: found 1 numbers, expected 2");
    const TextFile tall(writeTemp("Kh.dat", " 1 2\n 3 4\n 5 6\n"), "Mechanics/Kh.dat");
    EXPECT_HAS(errorOf([&] { readSquareMatrix(tall, "hydrostatic stiffness"); }),
               "Mechanics/Kh.dat:3: found 3 rows of 2 numbers, expected 2 rows");
}

// --- Conventions, with numbers

TEST(NemohConventions, FrequencyColumnToOmega) {
    EXPECT_DOUBLE_EQ(toOmega(FrequencyVariable::omega, 0.75), 0.75);
    EXPECT_DOUBLE_EQ(toOmega(FrequencyVariable::hertz, 0.5), pi);       // 2 pi f
    EXPECT_DOUBLE_EQ(toOmega(FrequencyVariable::period, 2 * pi), 1.0);  // 2 pi / T
    EXPECT_DOUBLE_EQ(toOmega(FrequencyVariable::period, 4.0), pi / 2);
}

TEST(NemohConventions, ExcitationIsConjugatedAndMovedFromTheWaveMeasurementPointToTheOrigin) {
    // NEMOH |F| = 20000, angle 0.5 rad (exp(-i omega t)) -> 20000 (cos 0.5 - i sin 0.5).
    const Complex f = excitationToOFreq(20000, 0.5, 0.3, 0, 0, 30);
    EXPECT_NEAR(f.real(), 17551.651237807455, 1e-9);
    EXPECT_NEAR(f.imag(), -9588.510772084060, 1e-9);
    // Unit force, angle 0, XEFF = 10, k = 0.1: the wave at (10, 0) is exp(-i k x cos(beta)) of the origin's.
    const Complex a = excitationToOFreq(1, 0, 0.1, 10, 0, 0);
    EXPECT_NEAR(a.real(), 0.5403023058681398, 1e-15);           // cos 1
    EXPECT_NEAR(a.imag(), -0.8414709848078965, 1e-15);          // -sin 1
    const Complex b = excitationToOFreq(1, 0, 0.1, 10, 0, 90);  // the wave travels along y: no shift from x
    EXPECT_NEAR(b.real(), 1, 1e-15);
    EXPECT_NEAR(b.imag(), 0, 1e-15);
    const Complex c = excitationToOFreq(1, 0, 0.1, 0, 10, 90);
    EXPECT_NEAR(c.imag(), -0.8414709848078965, 1e-15);
    const Complex d = excitationToOFreq(1, 0, 0.1, 10, 0, 180);  // travelling towards -x: exp(+i k x)
    EXPECT_NEAR(d.imag(), 0.8414709848078965, 1e-15);
}

// --- The hand-built single-body run (data/singleBody)

TEST(NemohImport, SingleBodyRunGivesTheHandComputedDatabaseBodyAndForces) {
    const Imported imp = importRun(data / "singleBody", "singleBody", {});
    ASSERT_EQ(imp.imported.databases.size(), 1u);
    const HydroDatabase& db = imp.imported.databases[0];
    EXPECT_EQ(db.name, "barge");  // mesh/barge.dat
    EXPECT_EQ(db.dofs.size(), 6u);
    EXPECT_EQ(db.referencePoint, Vector3(0, 0, -0.5));  // Nemoh.cal's rotation centre
    EXPECT_EQ(db.frequencies, (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(db.directions, (std::vector<double>{0, 90}));
    EXPECT_EQ(db.hydrostaticStiffness(2, 2), 30000);
    EXPECT_EQ(db.hydrostaticStiffness(2, 4), -100);
    // Rows are forces, columns motions: zone "Motion of body 1 in DoF 5" (pitch), pair 1 (surge force) = 50.
    EXPECT_EQ(db.addedMass[0](0, 4), 50);
    EXPECT_EQ(db.addedMass[0](4, 0), 60);
    EXPECT_EQ(db.addedMass[1](0, 4), 40);
    EXPECT_EQ(db.addedMass[1](2, 2), 1800);
    EXPECT_EQ(db.damping[0](2, 4), 7);
    EXPECT_EQ(db.damping[0](4, 2), 8);
    EXPECT_EQ(db.damping[1](2, 2), 400);
    // Excitation (Nd x (N x Nf)): beta 0, omega 0.5, heave: 20000 exp(-0.5 i).
    EXPECT_NEAR(db.excitation[0](2, 0).real(), 17551.651237807455, 1e-8);
    EXPECT_NEAR(db.excitation[0](2, 0).imag(), -9588.510772084060, 1e-8);
    // beta 0, surge: NEMOH's angle -1.570796 (-pi/2 to 7 digits; a 90 degree lead for a wave along +x) -> ~ +3000 i.
    EXPECT_NEAR(db.excitation[0](0, 0).real(), 9.80384689614415e-04, 1e-9);  // 3000 cos(1.570796)
    EXPECT_NEAR(db.excitation[0](0, 0).imag(), 3000, 1e-9);
    // beta 90, omega 0.5, roll: 5000 exp(-1.0 i).
    EXPECT_NEAR(db.excitation[1](3, 0).real(), 2701.511529340699, 1e-8);
    EXPECT_NEAR(db.excitation[1](3, 0).imag(), -4207.354924039482, 1e-8);
    EXPECT_EQ(db.excitation[1](4, 1), Complex(0, 0));
    EXPECT_TRUE(db.crossBody.empty());
    const auto has = [&](const std::string& s) {
        return std::find(db.metadata.begin(), db.metadata.end(), s) != db.metadata.end();
    };
    EXPECT_TRUE(has("program \"NEMOH\""));
    EXPECT_TRUE(has("rho 1025"));
    EXPECT_TRUE(has("g 9.81"));
    EXPECT_TRUE(has("waterDepth infinite"));
    EXPECT_TRUE(has("referencePoint (0 0 -0.5)"));

    // Inertia.dat: m = 2000 with its centre of mass 0.25 m above the reference point, I_G = diag(1000 1200 1500).
    ASSERT_EQ(imp.imported.bodies.size(), 1u);
    const ImportedBody& b = imp.imported.bodies[0];
    EXPECT_NEAR(b.mass, 2000, 1e-9);
    EXPECT_NEAR((b.centreOfMass - Vector3(0, 0, -0.25)).norm(), 0, 1e-12);
    EXPECT_NEAR((b.inertia - Vector3(1000, 1200, 1500).asDiagonal().toDenseMatrix()).norm(), 0, 1e-9);
    EXPECT_EQ(b.referencePoint, Vector3(0, 0, -0.5));
    EXPECT_EQ(b.hydroBody, "barge");
    EXPECT_EQ(b.forces, (std::vector<std::string>{"bargeKm", "bargeBadd"}));
    ASSERT_EQ(imp.imported.forces.size(), 2u);
    EXPECT_EQ(imp.imported.forces[0].orders.at(0)(0, 0), 1000);
    EXPECT_EQ(imp.imported.forces[0].orders.at(0)(5, 5), 2000);
    EXPECT_EQ(imp.imported.forces[1].orders.at(1)(2, 2), 100);
}

// --- The hand-built two-body run (data/twoBodies): cross-body blocks, a DOF subset, periods, finite depth, XEFF

TEST(NemohImport, TwoBodyRunGivesCrossBodyBlocksSortedFrequenciesAndShiftedPhases) {
    const Imported imp = importRun(data / "twoBodies", "twoBodies", {});
    ASSERT_EQ(imp.imported.databases.size(), 2u);
    const HydroDatabase& fl = imp.imported.databases[0];
    const HydroDatabase& sp = imp.imported.databases[1];
    EXPECT_EQ(fl.name, "float");  // mesh\float.dat
    EXPECT_EQ(sp.name, "spar");
    EXPECT_EQ(sp.dofs, (std::vector<Dof>{Dof::surge, Dof::heave, Dof::pitch}));
    EXPECT_EQ(sp.referencePoint, Vector3(0, 0, -21.29));
    // Periods 6.283185 s and 12.56637 s, in that order: omega = 2 pi / T, decreasing, sorted increasing.
    ASSERT_EQ(sp.frequencies.size(), 2u);
    EXPECT_DOUBLE_EQ(sp.frequencies[0], 2 * pi / 12.56637);
    EXPECT_DOUBLE_EQ(sp.frequencies[1], 2 * pi / 6.283185);
    // The file's second row (T = 4 pi) carries factor 2: it is now the first frequency.
    EXPECT_EQ(sp.addedMass[0](1, 1), 16000);
    EXPECT_EQ(sp.addedMass[1](1, 1), 8000);
    EXPECT_EQ(sp.damping[0](2, 2), 1800);
    // Spar's Kh block: surge heave pitch of rows/columns 7..12 of Kh.dat (its roll stiffness is not one of its DOFs).
    EXPECT_EQ(sp.hydrostaticStiffness, (MatrixX(3, 3) << 0, 0, 0, 0, 5000, 0, 0, 0, 1e6).finished());
    // Cross-body blocks: rows the owner's DOFs, columns the other's.
    ASSERT_EQ(fl.crossBody.size(), 1u);
    ASSERT_EQ(sp.crossBody.size(), 1u);
    EXPECT_EQ(fl.crossBody[0].otherName, "spar");
    EXPECT_EQ(fl.crossBody[0].addedMass[0](2, 1), 154);  // float heave force from spar heave motion, 77 x 2
    EXPECT_EQ(fl.crossBody[0].addedMass[0](0, 2), 66);   // float surge force from spar pitch, 33 x 2
    EXPECT_EQ(sp.crossBody[0].addedMass[0](1, 2), 156);  // spar heave force from float heave, 78 x 2
    EXPECT_EQ(sp.crossBody[0].addedMass[1](2, 0), 34);   // spar pitch moment from float surge
    EXPECT_EQ(fl.crossBody[0].damping[0](2, 1), 14);
    EXPECT_EQ(fl.crossBody[0].stiffness(2, 1), -50);
    EXPECT_EQ(sp.crossBody[0].stiffness(1, 2), -50);
    // Excitation of spar heave (force 8 of 9) at omega = 2 pi / 12.56637 (file row 2), beta 0: |F| = 100 x 8 x 2,
    // angle 0.1 x 8 + 0.05 = 0.85; XEFF = 10 m, depth 50 m: k = 0.028585260762089768 rad/m (omega^2 = g k tanh(k h)
    // solved by bisection), so F = 1600 exp(-i (0.85 + 10 k)).
    const double k = 0.028585260762089768;
    EXPECT_NEAR(waveNumber(sp.frequencies[0], 50, 9.81), k, 1e-12);
    EXPECT_NEAR(std::abs(sp.excitation[0](1, 0)), 1600, 1e-9);
    EXPECT_NEAR(std::arg(sp.excitation[0](1, 0)), -(0.85 + 10 * k), 1e-12);
    EXPECT_NEAR(sp.excitation[0](1, 0).real(), 674.1749780867254, 1e-8);
    // beta 90: the wave travels along y, XEFF does not shift it: 1600 exp(-i (0.85 + 0.5)).
    EXPECT_NEAR(std::arg(sp.excitation[1](1, 0)), -1.35, 1e-12);
    // Bodies from the 12 x 12 Inertia.dat: spar m = 3000, its centre of mass 1 m below (0 0 -21.29).
    ASSERT_EQ(imp.imported.bodies.size(), 2u);
    const ImportedBody& spar = imp.imported.bodies[1];
    EXPECT_NEAR(spar.mass, 3000, 1e-9);
    EXPECT_NEAR((spar.centreOfMass - Vector3(0, 0, -22.29)).norm(), 0, 1e-12);
    EXPECT_NEAR((spar.inertia - Vector3(4e5, 4e5, 1e4).asDiagonal().toDenseMatrix()).norm(), 0, 1e-6);
    EXPECT_EQ(spar.dofs, sp.dofs);
    EXPECT_EQ(spar.forces, (std::vector<std::string>{"sparKm"}));
    EXPECT_TRUE(imp.imported.bodies[0].forces.empty());  // Badd.dat is all zeros: no force
    ASSERT_EQ(imp.imported.forces.size(), 1u);
    EXPECT_EQ(imp.imported.forces[0].orders.at(0), (MatrixX(3, 3) << 0, 0, 0, 0, 20000, 0, 0, 0, 0).finished());
}

TEST(NemohImport, BodyNamesAndReferencePointsFromOptions) {
    RunOptions o;
    o.bodyNames = {"a", "b"};
    const Imported imp = importRun(data / "twoBodies", "twoBodies", o);
    EXPECT_EQ(imp.imported.databases[1].name, "b");
    EXPECT_EQ(imp.imported.databases[0].crossBody[0].otherName, "b");
    o.bodyNames = {"a"};
    EXPECT_HAS(errorOf([&] { importRun(data / "twoBodies", "twoBodies", o); }), "found 1 names in -bodies, expected 2");
    RunOptions p;
    p.referencePoints = {Vector3(0, 0, -0.4)};
    EXPECT_HAS(errorOf([&] { importRun(data / "singleBody", "singleBody", p); }),
               "found the -referencePoint point (0 0 -0.4) for barge, expected Nemoh.cal's rotation centre (0 0 -0.5)");
}

TEST(NemohImport, RejectsInconsistentRunsNamingFileAndLine) {
    const fs::path dir = fs::temp_directory_path() / "ofreq-nemoh-bad-run";
    const auto err = [&]() { return errorOf([&] { importRun(dir, "run", {}); }); };
    // (A non-monotonic frequency grid needs three frequencies: test_nemoh_cli.py generates one.)
    // A mode count that does not fit: Kh.dat 5 x 5 for a 6-DOF body.
    copyTree(data / "singleBody", dir);
    std::ofstream(dir / "Mechanics/Kh.dat") << " 1 0 0 0 0\n 0 1 0 0 0\n 0 0 1 0 0\n 0 0 0 1 0\n 0 0 0 0 1\n";
    EXPECT_HAS(err(), "run/Mechanics/Kh.dat:5: found a 5 x 5 matrix, expected 6 x 6 (6 per body) or 6 x 6");
    // A missing required file.
    copyTree(data / "singleBody", dir);
    fs::remove(dir / "results/ExcitationForce.tec");
    EXPECT_HAS(err(), "cannot find the file " + (dir / "results/ExcitationForce.tec").string());
    // The excitation has a zone fewer than Nemoh.cal's directions.
    copyTree(data / "singleBody", dir);
    {
        std::string s = readText(dir / "results/ExcitationForce.tec");
        s = s.substr(0, s.find("Zone t=\"Excitation force - beta =  90.000"));
        std::ofstream(dir / "results/ExcitationForce.tec") << s;
    }
    EXPECT_HAS(err(), "run/results/ExcitationForce.tec:8: found 1 zones, expected 2 (one per wave direction");
    // A zone direction that is not Nemoh.cal's.
    copyTree(data / "singleBody", dir);
    replaceInFile(dir / "results/ExcitationForce.tec", "beta =  90.000", "beta =  80.000");
    EXPECT_HAS(err(), "ExcitationForce.tec:11: found beta = 80 deg, expected 90");
    // Km.dat coupling two bodies cannot be written as a reactive force of one body.
    copyTree(data / "twoBodies", dir);
    {
        std::string s = readText(dir / "Mechanics/Km.dat");
        const auto line3 = s.find('\n', s.find('\n', s.find('\n') + 1) + 1) + 1;  // row 4 (float roll)
        s.replace(line3 + 15 * 6, 15, "  0.1000000E+04");                         // column 7 (spar surge)
        std::ofstream(dir / "Mechanics/Km.dat") << s;
    }
    EXPECT_HAS(err(), "run/Mechanics/Km.dat:4: found 1000 coupling float roll to spar surge");
    fs::remove_all(dir);
}
