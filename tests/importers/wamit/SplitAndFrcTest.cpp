// The multi-body split (block placement, no transposes), the Force Control File and the mass properties,
// and the command line.
#include <gtest/gtest.h>

#include "WamitTestSupport.hpp"
#include "core/CrossProduct.hpp"
#include "importers/ImporterMain.hpp"
#include "importers/wamit/BodySplit.hpp"
#include "importers/wamit/ExcitationFile.hpp"
#include "importers/wamit/ForceControlFile.hpp"
#include "importers/wamit/FrequencyGrid.hpp"
#include "importers/wamit/HydrostaticFile.hpp"
#include "importers/wamit/MassMatrixFile.hpp"
#include "importers/wamit/MassProperties.hpp"
#include "importers/wamit/RadiationFile.hpp"

using namespace ofreq;
using namespace ofreq::import::wamit;
using wamittest::inputError;

namespace {

// Two bodies, one frequency (omega = 2 rad/s given as such, IPEROUT=2), one heading: Abar(I,J) = 100 I + J and
// Bbar(I,J) = -(100 I + J) / 10, so that every entry says where it came from; Xbar_I = I + 0.5 I i;
// Cbar(I,J) = I J on the diagonal blocks, and Cbar(3,9) = Cbar(9,3) = 7 (a cross-body spring-like term).
struct TwoBodies {
    wamittest::TempDir d;
    import::TextFile f1, f3, fh;
    RadiationData r;
    ExcitationData x;
    HydrostaticData h;
    FrequencyGrid g;
    std::vector<HydroDatabase> db;
    static std::string one() {
        std::string s = " WAMIT Numeric Output -- two.1\n";
        for (int i = 1; i <= 12; ++i)
            for (int j = 1; j <= 12; ++j)
                s += "2.0 " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(100 * i + j) + " " +
                     std::to_string(-(100 * i + j) / 10.0) + "\n";
        return s;
    }
    static std::string three() {
        std::string s;
        for (int i = 1; i <= 12; ++i)
            s += "2.0 0.0 " + std::to_string(i) + " 0 0 " + std::to_string(i) + " " + std::to_string(0.5 * i) + "\n";
        return s;
    }
    static std::string hst() {
        std::string s;
        for (int i = 1; i <= 12; ++i)
            for (int j = 1; j <= 12; ++j) {
                const bool same = (i - 1) / 6 == (j - 1) / 6, spring = (i == 3 && j == 9) || (i == 9 && j == 3);
                s += std::to_string(i) + " " + std::to_string(j) + " " +
                     std::to_string(same     ? i * j
                                    : spring ? 7
                                             : 0) +
                     "\n";
            }
        return s;
    }
    TwoBodies()
        : f1(d.file("two.1", one())),
          f3(d.file("two.3", three())),
          fh(d.file("two.hst", hst())),
          r(readRadiationFile(f1, FrequencyColumn(2), 12)),
          x(readExcitationFile(f3, FrequencyColumn(2), 12, "12")),
          h(readHydrostaticFile(fh, 12, "12")),
          g(makeFrequencyGrid(f1, r, f3, x, FrequencyColumn(2), Scales{1000, 10, 1})),
          db(splitIntoBodies(r, x, h, g, Scales{1000, 10, 1},
                             BodyLayout{{"float", "spar"}, {Vector3(0, 0, -0.72), Vector3(0, 0, -21.29)}}, {})) {}
};

}  // namespace

TEST(BodySplit, DiagonalBlocksAreTheBodiesOwnDatabases) {
    TwoBodies t;
    ASSERT_EQ(t.db.size(), 2u);
    EXPECT_EQ(t.db[0].name, "float");
    EXPECT_EQ(t.db[1].referencePoint, Vector3(0, 0, -21.29));
    EXPECT_EQ(t.g.omega, std::vector<double>{2.0});
    // spar surge-surge: Abar(7,7) = 707, A = 707 * 1000 (k = 3, L = 1); B = -70.7 * 1000 * 2.
    EXPECT_DOUBLE_EQ(t.db[1].addedMass[0](0, 0), 707000);
    EXPECT_DOUBLE_EQ(t.db[1].damping[0](0, 0), -141400);
    // float heave-pitch: Abar(3,5) = 305; spar roll-yaw: Abar(10,12) = 1012.
    EXPECT_DOUBLE_EQ(t.db[0].addedMass[0](2, 4), 305000);
    EXPECT_DOUBLE_EQ(t.db[1].addedMass[0](3, 5), 1012000);
    // Excitation of spar heave, mode 9: Xbar = 9 + 4.5i, X = Xbar * 1000 * 10.
    EXPECT_DOUBLE_EQ(t.db[1].excitation[0](2, 0).real(), 90000);
    EXPECT_DOUBLE_EQ(t.db[1].excitation[0](2, 0).imag(), 45000);
    // Spar hydrostatics Cbar(9,11) = 99 -> C = 99 * 1000 * 10 (L = 1).
    EXPECT_DOUBLE_EQ(t.db[1].hydrostaticStiffness(2, 4), 990000);
}

TEST(BodySplit, CrossBlocksAreTakenAsWrittenNotTransposed) {
    TwoBodies t;
    ASSERT_EQ(t.db[0].crossBody.size(), 1u);
    ASSERT_EQ(t.db[1].crossBody.size(), 1u);
    const HydroCrossBlock& fs = t.db[0].crossBody[0];
    const HydroCrossBlock& sf = t.db[1].crossBody[0];
    EXPECT_EQ(fs.otherName, "spar");
    EXPECT_EQ(sf.otherName, "float");
    // float heave (row 3) on spar pitch (column 11): Abar(3,11) = 311, heave-pitch k = 4 -> 311 * 1000.
    EXPECT_DOUBLE_EQ(fs.addedMass[0](2, 4), 311000);
    // spar heave (row 9) on float pitch (column 5): Abar(9,5) = 905, not Abar(5,9) = 509 nor Abar(11,3) = 1103.
    EXPECT_DOUBLE_EQ(sf.addedMass[0](2, 4), 905000);
    EXPECT_DOUBLE_EQ(sf.damping[0](2, 4), -90.5 * 1000 * 2);
    // The cross-body restoring term Cbar(3,9) = 7 -> 70000 N/m, in both blocks.
    ASSERT_EQ(fs.stiffness.rows(), 6);
    EXPECT_DOUBLE_EQ(fs.stiffness(2, 2), 70000);
    EXPECT_DOUBLE_EQ(sf.stiffness(2, 2), 70000);
    EXPECT_EQ(fs.stiffness.cwiseAbs().sum(), 70000);
}

TEST(BodySplit, AllZeroCrossBlocksAreLeftOut) {
    wamittest::TempDir d;
    std::string one, three, hst;
    for (int i = 1; i <= 12; ++i) {
        for (int j = 1; j <= 12; ++j) {
            const bool same = (i - 1) / 6 == (j - 1) / 6;
            one += "3.0 " + std::to_string(i) + " " + std::to_string(j) + (same ? " 1 1\n" : " 0 0\n");
            hst += std::to_string(i) + " " + std::to_string(j) + (same ? " 1\n" : " 0\n");
        }
        three += "3.0 0.0 " + std::to_string(i) + " 0 0 1 0\n";
    }
    const import::TextFile f1 = d.file("z.1", one), f3 = d.file("z.3", three), fh = d.file("z.hst", hst);
    const RadiationData r = readRadiationFile(f1, FrequencyColumn(1), 0);
    const ExcitationData x = readExcitationFile(f3, FrequencyColumn(1), 12, "12");
    const FrequencyGrid g = makeFrequencyGrid(f1, r, f3, x, FrequencyColumn(1), Scales{});
    const auto db = splitIntoBodies(r, x, readHydrostaticFile(fh, 12, "12"), g, Scales{},
                                    BodyLayout{{"a", "b"}, {Vector3::Zero(), Vector3::Zero()}}, {});
    EXPECT_TRUE(db[0].crossBody.empty());
    EXPECT_TRUE(db[1].crossBody.empty());
}

namespace {
const std::string tankerFrc = std::string(WAMIT_TEST_DATA) + "/mss_tanker_wamit/tanker.frc";
}

TEST(ForceControlFile, TankerAlternativeForm2) {
    RunConfig cfg;
    parseRunConfig("IALTFRC=2\n", "tanker.cfg", cfg);
    const import::TextFile f(tankerFrc, "tanker.frc");
    const ForceControl frc = readForceControlFile(f, 1, cfg);
    EXPECT_EQ(frc.form, 2);
    EXPECT_EQ(frc.rho, 1025);
    EXPECT_EQ(frc.cg[0], Vector3(3.93, 0, 2.5));
    EXPECT_EQ(frc.mass.value(0, 0), 94620210.0);
    EXPECT_EQ(frc.mass.value(0, 4), 236550525.0);
    EXPECT_EQ(frc.mass.value(2, 4), -371857425.3);
    EXPECT_EQ(frc.mass.value(1, 5), 0);
    EXPECT_EQ(frc.damping.value(0, 0), 410000);
    EXPECT_EQ(frc.damping.value(3, 3), 1.56e9);
    EXPECT_TRUE(frc.stiffness.value.isZero(0));
    EXPECT_EQ(frc.mass.rowLines.front(), 5u);  // line 6
    // The same file without a configuration: the layout says form 2.
    EXPECT_EQ(readForceControlFile(f, 1, RunConfig{}).form, 2);
}

TEST(ForceControlFile, FormOneIsReadForItsLayoutAndTruncatedFilesAreRefused) {
    wamittest::TempDir d;
    // rm3.frc: alternative form 1 (no IALTFRC in rm3.cfg), VCG and XPRDCT per body, comments after the values.
    const ForceControl rm3 = readForceControlFile(
        import::TextFile(std::string(WAMIT_TEST_DATA) + "/wecsim_rm3_wamit/rm3.frc", "rm3.frc"), 2, RunConfig{});
    EXPECT_EQ(rm3.form, 1);
    EXPECT_EQ(rm3.vcg, (std::vector<double>{0, 0}));
    ASSERT_EQ(rm3.radii.size(), 2u);
    EXPECT_TRUE(rm3.radii[1].isZero(0));
    EXPECT_TRUE(rm3.mass.value.size() == 0);
    const std::string form1 = "f\n 1 0 2 0 0 0 0 0 0  IOPTN\n 2.5   VCG\n 10 0 0\n 0 70 0\n 0 0 70  XPRDCT\n 0\n 0\n";
    const ForceControl one = readForceControlFile(d.file("a.frc", form1), 1, RunConfig{});
    EXPECT_EQ(one.vcg[0], 2.5);
    EXPECT_EQ(one.radii[0](1, 1), 70);
    EXPECT_CONTAINS(
        inputError([&] { readForceControlFile(d.file("b.frc", "f\n1 0\n 2.5\n 10 0 0\n 0 70\n"), 1, RunConfig{}); }),
        "b.frc:5: found the end of the file, expected XPRDCT(2,3) of body 1 (a truncated file?)");
    std::string cut;
    {
        std::ifstream in(tankerFrc);
        std::string line;
        for (int k = 0; k < 15 && std::getline(in, line); ++k) cut += line + "\n";  // stops inside EXDAMP
    }
    RunConfig cfg;
    parseRunConfig("IALTFRC=2\n", "c.cfg", cfg);
    EXPECT_CONTAINS(inputError([&] { readForceControlFile(d.file("t.frc", cut), 1, cfg); }),
                    "t.frc:15: found the end of the file, expected EXDAMP(4,1) of the 6x6 matrix (a truncated file?)");
    std::string bad = cut;
    bad.replace(bad.find("410000.00"), 9, "41OOOO.00");
    EXPECT_CONTAINS(inputError([&] { readForceControlFile(d.file("c.frc", bad), 1, cfg); }),
                    "c.frc:13: found '41OOOO.00', expected EXDAMP(1,1)");
}

TEST(MassProperties, TankerMassMatrixIsRigidPlusResidual) {
    RunConfig cfg;
    parseRunConfig("IALTFRC=2\n", "tanker.cfg", cfg);
    const import::TextFile f(tankerFrc, "tanker.frc");
    const ForceControl frc = readForceControlFile(f, 1, cfg);
    const MassProperties mp = massPropertiesFromForceControl(f, frc, BodyLayout{{"tanker"}, {Vector3::Zero()}});
    ASSERT_EQ(mp.bodies.size(), 1u);
    const import::ImportedBody& b = mp.bodies[0];
    EXPECT_EQ(b.mass, 94620210);
    EXPECT_EQ(b.centreOfMass, Vector3(3.93, 0, 2.5));
    // About the centre of gravity r = (3.93, 0, 2.5): I_G = I_O + m S(r) S(r), by hand:
    //   Ixx = 27409620280.88 - m zg^2 = 26818243968.38, Iyy = 387080076077.14 - m (xg^2 + zg^2) = 385027300083.2,
    //   Izz = 417428070207.44 - m xg^2 = 415966670526.0, Ixz = m xg zg = 929643563.25.
    EXPECT_NEAR(b.inertia(0, 0), 26818243968.38, 1e-3);
    EXPECT_NEAR(b.inertia(1, 1), 385027300083.21, 1e-2);
    EXPECT_NEAR(b.inertia(2, 2), 415966670526.01, 1e-2);
    EXPECT_NEAR(b.inertia(0, 2), 929643563.25, 1e-4);
    EXPECT_EQ(b.forces, (std::vector<std::string>{"tankerExternalDamping", "tankerMassResidual"}));
    ASSERT_EQ(mp.forces.size(), 2u);
    EXPECT_EQ(mp.forces[0].orders.at(1)(3, 3), 1.56e9);
    // EXMASS has M26 = M62 = 0 where a rigid body has m xg = 371857425.3: the residual is -m xg there only.
    const MatrixX& res = mp.forces[1].orders.at(2);
    EXPECT_NEAR(res(1, 5), -371857425.3, 1e-3);
    EXPECT_NEAR(res(5, 1), -371857425.3, 1e-3);
    EXPECT_NEAR(res.cwiseAbs().sum(), 2 * 371857425.3, 1e-2);
    ASSERT_EQ(mp.warnings.size(), 1u);
    EXPECT_CONTAINS(mp.warnings[0], "tanker.frc:6: EXMASS of tanker is not a rigid body's mass matrix: M(2,6) = 0");
    // Rigid part plus residual is EXMASS exactly.
    const Matrix6 total = rigidBodyMassMatrix(b.mass, b.centreOfMass - b.referencePoint, b.inertia) + res;
    EXPECT_LT((total - frc.mass.value).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(MassProperties, RigidBodyMatrixNeedsNoResidualAndCrossBlocksAreRefused) {
    wamittest::TempDir d;
    // m = 2, centre of mass 1 m forward of the origin, I_G = diag(3, 4, 5): about the origin (by hand)
    // M26 = m x = 2, M35 = -m x = -2, I_O = diag(3, 4 + 2, 5 + 2).
    const std::string m6 = "2 0 0 0 0 0\n0 2 0 0 0 2\n0 0 2 0 -2 0\n0 0 0 3 0 0\n0 0 -2 0 6 0\n0 2 0 0 0 7\n";
    const std::string zero6 = "0 0 0 0 0 0\n0 0 0 0 0 0\n0 0 0 0 0 0\n0 0 0 0 0 0\n0 0 0 0 0 0\n0 0 0 0 0 0\n";
    RunConfig cfg;
    parseRunConfig("IALTFRC=2\n", "x.cfg", cfg);
    const import::TextFile f =
        d.file("r.frc", "rigid\n1 0 1 1 0 0 0 0 0\n1000\n1 0 0\n1\n" + m6 + "0\n1\n" + zero6 + "0\n0\n");
    const ForceControl frc = readForceControlFile(f, 1, cfg);
    const MassProperties mp = massPropertiesFromForceControl(f, frc, BodyLayout{{"box"}, {Vector3(0, 0, -1)}});
    EXPECT_EQ(mp.bodies[0].mass, 2);
    EXPECT_NEAR((mp.bodies[0].centreOfMass - Vector3(1, 0, -1)).norm(), 0, 1e-14);
    EXPECT_NEAR((mp.bodies[0].inertia - Vector3(3, 4, 5).asDiagonal().toDenseMatrix()).norm(), 0, 1e-13);
    EXPECT_TRUE(mp.forces.empty());  // no damping given, stiffness zero, no residual
    EXPECT_TRUE(mp.warnings.empty());
    EXPECT_EQ(mp.notes, std::vector<std::string>{"EXSTIF of box is zero: no force written"});

    // Two bodies whose external damping couples them.
    std::string two = "two\n1 0 1 1 0 0 0 0 0\n1000\n0 0 0 0 0 0\n1\n";
    for (int i = 0; i < 12; ++i) {
        for (int j = 0; j < 12; ++j) two += i == j ? "1 " : "0 ";
        two += "\n";
    }
    two += "1\n";
    for (int i = 0; i < 12; ++i) {
        for (int j = 0; j < 12; ++j) two += (i == 2 && j == 8) ? "5 " : "0 ";
        two += "\n";
    }
    two += "0\n0\n0\n";
    const import::TextFile f2 = d.file("two.frc", two);
    const ForceControl frc2 = readForceControlFile(f2, 2, cfg);
    EXPECT_CONTAINS(
        inputError([&] {
            massPropertiesFromForceControl(f2, frc2, BodyLayout{{"a", "b"}, {Vector3::Zero(), Vector3::Zero()}});
        }),
        "two.frc:21: found EXDAMP(3,9) = 5, coupling body 1 to body 2, expected 0");
}

TEST(MassMatrixFile, Rm3NormalizedMassMatrices) {
    // rm3.mmx: "MASS(I,J)/RHO" per body. Float: M11 = 725.8333 (its displaced volume), M16 = -M61 = -m yg and
    // M34 = M43 = +m yg with yg = 2.057552e-3 / 725.8333; zero radii of gyration.
    const import::TextFile f(std::string(WAMIT_TEST_DATA) + "/wecsim_rm3_wamit/rm3.mmx", "rm3.mmx");
    const MassMatrixData m = readMassMatrixFile(f, 2);
    EXPECT_EQ(m.g, 9.81);
    EXPECT_EQ(m.ulen, 1);
    EXPECT_EQ(m.mbar[0](0, 0), 725.8333);
    EXPECT_EQ(m.mbar[0](0, 5), -2.057552e-03);
    EXPECT_EQ(m.mbar[0](2, 3), 2.057552e-03);
    EXPECT_EQ(m.mbar[1](0, 0), 886.6873);
    EXPECT_EQ(m.mbar[1](5, 1), -3.814697e-06);
    EXPECT_EQ(m.mbar[0](3, 3), 0);
    EXPECT_EQ(m.cg[1], Vector3(0, -0.000002, 0));
    EXPECT_EQ(m.matrixLine[1], 55u);  // line 56
    wamittest::TempDir d;
    EXPECT_CONTAINS(inputError([&] { readMassMatrixFile(d.file("x.mmx", "nothing here\n"), 1); }),
                    "x.mmx: found no normalized mass matrix for body 1, expected one per body (1 bodies)");
}

// The shared command line (importers/ImporterMain) as wamitToOFreq declares it.
TEST(CommandLine, OptionsListsAndErrors) {
    using import::ImporterCommandLine;
    double ulen = 0;
    const import::ImporterSpec spec{"wamitToOFreq",
                                    "",
                                    "",
                                    "PREFIX",
                                    "prefix",
                                    "found no PREFIX, expected the WAMIT run's file prefix (PREFIX.1, ...)",
                                    {"-rho", "-g", "-bodies", "-body", "-referencePoint"},
                                    {{"-ulen", "L", [&](const std::string& v) { ulen = std::stod(v); }}}};
    const auto parse = [&](std::vector<std::string> args) { return import::parseImporterCommandLine(args, spec); };
    const ImporterCommandLine o = parse({"-case", "c", "wamit/rm3", "-rho", "1000", "-g", "9.81", "-bodies",
                                         "(float spar)", "-referencePoints", "((0 0 -0.72) (0 0 -21.29))"});
    EXPECT_EQ(o.request.caseDir, "c");
    EXPECT_EQ(o.request.input, "wamit/rm3");
    EXPECT_EQ(o.request.rho, 1000);
    EXPECT_EQ(o.request.g, 9.81);
    EXPECT_EQ(o.request.bodies, (std::vector<std::string>{"float", "spar"}));
    EXPECT_EQ(o.request.referencePoints[1].point, Vector3(0, 0, -21.29));
    EXPECT_EQ(o.request.referencePoints[1].body, "");
    // -referencePoint is the spelling of every importer; WAMIT's old -referencePoints still works, with a note.
    EXPECT_EQ(o.notes.notes(), std::vector<std::string>{"note: -referencePoints is spelt -referencePoint now (one "
                                                        "spelling in every importer); the old spelling still works"});
    const ImporterCommandLine spelt = parse({"wamit/rm3", "-referencePoint", "((0 0 -0.72) (0 0 -21.29))"});
    EXPECT_EQ(spelt.request.referencePoints.size(), 2u);
    EXPECT_TRUE(spelt.notes.empty());
    // Capytaine's form, accepted by every importer: 'NAME (x y z)', once per body, in any order.
    const ImporterCommandLine named = parse({"wamit/rm3", "-bodies", "(float spar)", "-referencePoint",
                                             "spar (0 0 -21.29)", "-referencePoint", "float (0 0 -0.72)"});
    EXPECT_EQ(import::referencePointsByBody(named.request.referencePoints, named.request.bodies),
              (std::vector<Vector3>{Vector3(0, 0, -0.72), Vector3(0, 0, -21.29)}));
    EXPECT_EQ(import::parsePointList("(1 2 3)", "-referencePoint").front().point, Vector3(1, 2, 3));
    EXPECT_EQ(parse({"a", "-ulen", "2"}).request.input, "a");
    EXPECT_EQ(ulen, 2);
    EXPECT_TRUE(parse({"-help"}).help);
    EXPECT_TRUE(parse({"-version"}).version);
    const auto message = [&](std::vector<std::string> args) {
        try {
            parse(args);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message({}),
              "found no PREFIX, expected the WAMIT run's file prefix (PREFIX.1, ...) (wamitToOFreq -help)");
    EXPECT_EQ(message({"a", "-rho", "-5"}), "-rho: found '-5', expected a positive number");
    EXPECT_EQ(message({"a", "-g"}), "-g: found nothing after it, expected its value");
    EXPECT_EQ(message({"a", "-bodies", "(a a)"}), "-bodies: found the body name 'a' twice, expected distinct names");
    EXPECT_EQ(message({"a", "-bodies", "(1x)"}),
              "-bodies: found the body name '1x', expected a name that starts with a letter or '_': it is also a "
              "keyword of constant/bodies, where a name that starts with '1' can read as a number");
    // The one name rule of core/Names: a body name never leaves constant/hydroData, and is quoted short.
    EXPECT_NE(message({"a", "-bodies", "(..)"}).find("-bodies: found the body name '..', expected letters"),
              std::string::npos);
    EXPECT_NE(message({"a", "-bodies", "(a/b)"}).find("it holds '/'"), std::string::npos);
    EXPECT_NE(message({"a", "-bodies", "(/etc/passwd)"}).find("it holds '/'"), std::string::npos);
    const std::string longName = message({"a", "-bodies", "(" + std::string(300, 'x') + ")"});
    EXPECT_NE(longName.find("it has 300 characters"), std::string::npos);
    EXPECT_LT(longName.size(), 400u);
    EXPECT_EQ(message({"a", "-referencePoints", "((0 0))"}),
              "-referencePoint: found 2 numbers in '((0 0))', expected x y z per body: '((x y z) ...)', '(x y z)' "
              "or 'NAME (x y z)' (m)");
    EXPECT_EQ(message({"a", "-referencePoint", "(0 0 0)", "-referencePoint", "b (0 0 0)"}),
              "-referencePoint: found 'b (0 0 0)' after another -referencePoint, expected one list '((x y z) ...)' "
              "or 'NAME (x y z)' once per body");
    EXPECT_EQ(message({"a", "b"}), "found a second PREFIX 'b' after 'a', expected one");
    EXPECT_EQ(message({"a", "-foo"}),
              "found the unknown option -foo, expected one of -case -rho -g -bodies -body -referencePoint -ulen "
              "-symmetry -help -version (wamitToOFreq -help lists them)");
    EXPECT_EQ(message({"a", "-body", "x", "-bodies", "(y)"}), "-bodies: found -body and -bodies, expected one of them");
}
