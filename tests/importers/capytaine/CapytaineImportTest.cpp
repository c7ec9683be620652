// capytaineToOFreq's pieces with numbers: the conjugation, radians -> degrees, the body__Dof split and the
// cross-body block placement, the complex dimension, both Capytaine layouts; and its bad-input behaviour
// through the command line (exit status 1, one message naming the file and variable, nothing written).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "../common/ImportTestSupport.hpp"
#include "SyntheticDataset.hpp"
#include "importers/capytaine/BodyLayout.hpp"
#include "importers/capytaine/CapytaineDataset.hpp"
#include "importers/capytaine/CapytaineImport.hpp"
#include "importers/capytaine/Conventions.hpp"
#include "importers/capytaine/IsolatedRead.hpp"
#include "importers/capytaine/LabelledArray.hpp"
#include "importers/capytaine/MassMatrixSplit.hpp"
#include "importers/capytaine/NetcdfFile.hpp"

using namespace ofreq;
using namespace ofreq::import;
using namespace ofreq::import::capytaine;
namespace fs = std::filesystem;
using capytaineTest::pi;
using capytaineTest::Synthetic;

namespace {

using importtest::Imported;
using importtest::lines;

Imported convertDataset(const CapytaineDataset& ds, const ImportOptions& o) {
    Log log;
    Imported out;
    out.imported = convertCapytaineDataset(ds, o, log);
    out.log = lines(log);
    return out;
}

// A folder for this run's files, removed when the test program ends.
struct ScratchDir {
    fs::path path = fs::temp_directory_path() / ("ofreq-capytaine-test-" + std::to_string(::getpid()));
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

fs::path scratch(const std::string& name) {
    static const ScratchDir dir;
    fs::create_directories(dir.path);
    return dir.path / name;
}

fs::path write(const Synthetic& s, const std::string& name) {
    const fs::path p = scratch(name);
    capytaineTest::writeSynthetic(s, p);
    return p;
}

Imported importFile(const fs::path& p, ImportOptions o = {}) {
    const NetcdfFile f(p, p.filename().string());
    if (o.defaultName.empty()) o.defaultName = p.stem().string();
    return convertDataset(readCapytaineDataset(f), o);
}

std::string errorOf(const fs::path& p, ImportOptions o = {}) {
    try {
        importFile(p, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

// The database the default synthetic dataset must give: every formula of SyntheticDataset.hpp, with the
// excitation conjugated and the directions in degrees.
void expectDefaultDatabase(const HydroDatabase& db, const std::vector<std::size_t>& fileFrequency = {0, 1},
                           const std::vector<std::size_t>& fileDirection = {0, 1}) {
    ASSERT_EQ(db.dofs, (std::vector<Dof>{Dof::surge, Dof::heave, Dof::pitch}));
    ASSERT_EQ(db.addedMass.size(), fileFrequency.size());
    ASSERT_EQ(db.excitation.size(), fileDirection.size());
    for (std::size_t k = 0; k < fileFrequency.size(); ++k)
        for (Eigen::Index i = 0; i < 3; ++i)
            for (Eigen::Index j = 0; j < 3; ++j) {
                const auto f = fileFrequency[k];
                EXPECT_EQ(db.addedMass[k](i, j), capytaineTest::addedMass(f, i, j)) << k << i << j;
                EXPECT_EQ(db.damping[k](i, j), capytaineTest::damping(f, i, j)) << k << i << j;
            }
    for (std::size_t d = 0; d < fileDirection.size(); ++d)
        for (std::size_t k = 0; k < fileFrequency.size(); ++k)
            for (Eigen::Index i = 0; i < 3; ++i)
                EXPECT_EQ(db.excitation[d](i, static_cast<Eigen::Index>(k)),
                          std::conj(capytaineTest::excitation(fileDirection[d], fileFrequency[k], i)))
                    << d << k << i;
    for (Eigen::Index i = 0; i < 3; ++i)
        for (Eigen::Index j = 0; j < 3; ++j) EXPECT_EQ(db.hydrostaticStiffness(i, j), capytaineTest::stiffness(i, j));
}

}  // namespace

// ---- Conventions ---------------------------------------------------------------------------------------------

TEST(Conventions, ConjugationKeepsTheRealSignal) {
    // Capytaine F = 3 - 4i with exp(-i w t): f(t) = 3 cos(w t) - 4 sin(w t). oFreq's F' = 3 + 4i with exp(+i w t):
    // Re{(3 + 4i)(cos + i sin)} = 3 cos - 4 sin, the same signal.
    const Complex f(3, -4);
    EXPECT_EQ(conjugateTimeConvention(f), Complex(3, 4));
    const double w = 1.3;
    for (double t : {0.0, 0.1, 0.7, 2.9}) {
        const double byHand = 3 * std::cos(w * t) - 4 * std::sin(w * t);
        EXPECT_NEAR((f * std::exp(Complex(0, -w * t))).real(), byHand, 1e-14);
        EXPECT_NEAR((conjugateTimeConvention(f) * std::exp(Complex(0, w * t))).real(), byHand, 1e-14);
    }
    // The phase changes sign: Capytaine's arg = -53.13 degrees (lagging in its convention) is +53.13 in oFreq's.
    EXPECT_NEAR(std::arg(conjugateTimeConvention(f)) * 180 / pi, 53.130102354155978, 1e-12);
}

TEST(Conventions, RadiansToDegrees) {
    EXPECT_EQ(radiansToDegrees(0.0), 0.0);
    EXPECT_EQ(radiansToDegrees(pi / 2), 90.0);
    EXPECT_EQ(radiansToDegrees(pi / 4), 45.0);
    EXPECT_EQ(radiansToDegrees(-pi / 4), -45.0);
    EXPECT_EQ(radiansToDegrees(pi), 180.0);
    EXPECT_NEAR(radiansToDegrees(pi / 6), 30.0, 1e-13);
    EXPECT_NEAR(radiansToDegrees(1.0), 57.295779513082323, 1e-13);
}

TEST(Conventions, IncreasingOrderSortsAndRejectsDuplicates) {
    EXPECT_EQ(increasingOrder({2.0, 0.5, 1.0}, {}, "the frequency"), (std::vector<std::size_t>{1, 2, 0}));
    EXPECT_EQ(increasingOrder({0.0}, {}, "the frequency"), (std::vector<std::size_t>{0}));
    try {
        increasingOrder({1.0, 2.0, 1.0}, {"f.nc", 0, 0, "omega"}, "the frequency");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "f.nc: omega: found the frequency 1 twice (entries 1 and 3), expected each once");
    }
}

// ---- LabelledArray: axes by name, the complex dimension --------------------------------------------------------

TEST(LabelledArray, TransposedMovesAxesByName) {
    RealArray a;
    a.dims = {"a", "b", "c"};
    a.shape = {2, 3, 4};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k) a.data.push_back(100 * i + 10 * j + k);
    const RealArray t = transposed(a, {"c", "a", "b"});
    EXPECT_EQ(t.shape, (std::vector<std::size_t>{4, 2, 3}));
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_EQ(t.data[(k * 2 + i) * 3 + j], 100 * i + 10 * j + k);
    EXPECT_THROW(transposed(a, {"a", "b", "x"}), std::logic_error);
}

TEST(LabelledArray, FoldComplexWhereverTheAxisStands) {
    // (x, complex, y) with re = 10 x + y, im = -(x + 1) * (y + 1).
    RealArray a;
    a.dims = {"x", "complex", "y"};
    a.shape = {2, 2, 3};
    for (int x = 0; x < 2; ++x)
        for (int part = 0; part < 2; ++part)
            for (int y = 0; y < 3; ++y) a.data.push_back(part == 0 ? 10 * x + y : -(x + 1) * (y + 1));
    const ComplexArray c = foldComplex(a, "complex", 0);
    EXPECT_EQ(c.dims, (std::vector<std::string>{"x", "y"}));
    for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 3; ++y) EXPECT_EQ(c.data[x * 3 + y], Complex(10 * x + y, -(x + 1) * (y + 1)));
    // Labels (im, re): the first part is the imaginary one.
    const ComplexArray swapped = foldComplex(a, "complex", 1);
    EXPECT_EQ(swapped.data[4], Complex(-4, 11));  // x = 1, y = 1
    // The same numbers with complex first and last.
    for (const std::vector<std::string>& order :
         {std::vector<std::string>{"complex", "x", "y"}, std::vector<std::string>{"x", "y", "complex"}}) {
        const ComplexArray d = foldComplex(transposed(a, order), "complex", 0);
        EXPECT_EQ(d.data, c.data);
    }
}

// ---- BodyLayout: body__Dof and the cross-body blocks ----------------------------------------------------------

TEST(BodyLayout, SplitsBodyPrefixedNames) {
    const BodyLayout l = splitDofNames({"float__Surge", "float__heave", "spar__HEAVE", "spar__Pitch"}, {});
    ASSERT_TRUE(l.multiBody);
    ASSERT_EQ(l.bodies.size(), 2u);
    EXPECT_EQ(l.bodies[0].name, "float");
    EXPECT_EQ(l.bodies[0].dofs, (std::vector<Dof>{Dof::surge, Dof::heave}));
    EXPECT_EQ(l.bodies[0].index, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(l.bodies[1].name, "spar");
    EXPECT_EQ(l.bodies[1].dofs, (std::vector<Dof>{Dof::heave, Dof::pitch}));
    EXPECT_EQ(l.bodies[1].index, (std::vector<std::size_t>{2, 3}));
    // A Multibody of Multibodies keeps its inner names: the DOF is after the last "__".
    const BodyLayout nested = splitDofNames({"a__b__Yaw", "c__Roll"}, {});
    EXPECT_EQ(nested.bodies[0].name, "a__b");
    EXPECT_EQ(nested.bodies[0].dofs, (std::vector<Dof>{Dof::yaw}));
    // Interleaved names still group by body.
    const BodyLayout mixed = splitDofNames({"a__Heave", "b__Heave", "a__Pitch"}, {});
    EXPECT_EQ(mixed.bodies[0].index, (std::vector<std::size_t>{0, 2}));
    EXPECT_FALSE(splitDofNames({"Heave", "Yaw"}, {}).multiBody);
}

TEST(BodyLayout, RejectsOtherDofKindsNamingThemAll) {
    try {
        splitDofNames({"Heave", "Flex1", "Bulge"}, {"f.nc", 0, 0, "influenced_dof"});
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(
            std::string(e.what()),
            "f.nc: influenced_dof: found the DOFs Flex1, Bulge, expected rigid-body DOFs Surge, Sway, Heave, Roll, "
            "Pitch, Yaw (oFreq has no generalised or flexible modes)");
    }
    EXPECT_THROW(splitDofNames({"a__Heave", "Pitch"}, {}), InputError);     // prefixed and plain
    EXPECT_THROW(splitDofNames({"a__Heave", "a__heave"}, {}), InputError);  // twice in one body
    EXPECT_THROW(splitDofNames({"__Heave"}, {}), InputError);               // empty body name
}

TEST(BodyLayout, BlocksTakeTheRightRowsAndColumns) {
    MatrixX full(4, 4);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) full(i, j) = 10 * i + j;
    const BodyLayout l = splitDofNames({"a__Surge", "a__Heave", "b__Heave", "b__Pitch"}, {});
    EXPECT_EQ(block(full, l.bodies[0], l.bodies[1]), (MatrixX(2, 2) << 2, 3, 12, 13).finished());
    EXPECT_EQ(block(full, l.bodies[1], l.bodies[0]), (MatrixX(2, 2) << 20, 21, 30, 31).finished());
    EXPECT_EQ(block(full, l.bodies[1], l.bodies[1]), (MatrixX(2, 2) << 22, 23, 32, 33).finished());
}

// ---- Whole files: what the database must hold -----------------------------------------------------------------

TEST(CapytaineImport, SingleBodyWithEveryNumberChecked) {
    const Imported r = importFile(write(Synthetic{}, "box.nc"));
    ASSERT_EQ(r.imported.databases.size(), 1u);
    const HydroDatabase& db = r.imported.databases[0];
    EXPECT_EQ(db.name, "box");  // the file's stem
    EXPECT_EQ(db.frequencies, (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(db.directions, (std::vector<double>{0.0, 90.0}));
    EXPECT_EQ(db.referencePoint, Vector3(0, 0, -0.5));
    expectDefaultDatabase(db);
    EXPECT_TRUE(db.crossBody.empty());
    EXPECT_TRUE(r.imported.bodies.empty());  // no inertia_matrix
    bool convention = false, version = false, rho = false;
    for (const std::string& m : db.metadata) {
        convention = convention || m == "timeConvention \"exp(-i omega t) in the file, conjugated\"";
        version = version || m == "version \"3.0.0\"";
        rho = rho || m == "rho 1025";
    }
    EXPECT_TRUE(convention && version && rho);
}

TEST(CapytaineImport, Capytaine2LayoutAndAnotherRadiatingOrderReadTheSame) {
    Synthetic s;
    s.influencedFirst = false;  // (omega, radiating_dof, influenced_dof), as Capytaine 2.x
    s.radiating = {"Pitch", "Surge", "Heave"};
    expectDefaultDatabase(importFile(write(s, "box2.nc")).imported.databases[0]);
}

TEST(CapytaineImport, ComplexLastAndImReLabelsReadTheSame) {
    Synthetic s;
    s.complexFirst = false;
    s.labelsImRe = true;
    expectDefaultDatabase(importFile(write(s, "box3.nc")).imported.databases[0]);
}

TEST(CapytaineImport, NetCDF3CharacterStringsReadTheSame) {
    Synthetic s;
    s.netcdf4 = false;
    const fs::path p = write(s, "box4.nc");
    EXPECT_EQ(NetcdfFile(p, "box4.nc").formatName(), "netCDF-3 64-bit offset");
    expectDefaultDatabase(importFile(p).imported.databases[0]);
}

TEST(CapytaineImport, ExcitationIsDiffractionPlusFroudeKrylovWithoutExcitationForce) {
    Synthetic s;
    s.excitationForce = false;  // 0.25 and 0.75 of the formula
    const Imported r = importFile(write(s, "box5.nc"));
    expectDefaultDatabase(r.imported.databases[0]);
    bool said = false;
    for (const std::string& m : r.imported.databases[0].metadata)
        said = said || m == "excitation \"diffraction_force + Froude_Krylov_force\"";
    EXPECT_TRUE(said);
}

TEST(CapytaineImport, FrequenciesAndDirectionsAreSortedWithTheirData) {
    Synthetic s;
    s.omega = {1.0, 0.5, 2.0};
    s.direction = {pi / 2, -pi / 4};
    const Imported r = importFile(write(s, "box6.nc"));
    const HydroDatabase& db = r.imported.databases[0];
    EXPECT_EQ(db.frequencies, (std::vector<double>{0.5, 1.0, 2.0}));
    EXPECT_EQ(db.directions, (std::vector<double>{-45.0, 90.0}));
    expectDefaultDatabase(db, {1, 0, 2}, {1, 0});
}

TEST(CapytaineImport, PeriodIndexedDatasetGivesIncreasingOmega) {
    // A test matrix in periods: Capytaine's frequency dimension is then period (increasing, so omega decreases).
    Synthetic s;
    s.frequencyDim = "period";
    s.omega = {1.0, 0.5};  // periods 2 pi, 4 pi
    const HydroDatabase db = importFile(write(s, "period.nc")).imported.databases[0];
    ASSERT_EQ(db.frequencies.size(), 2u);
    EXPECT_NEAR(db.frequencies[0], 0.5, 1e-15);
    EXPECT_NEAR(db.frequencies[1], 1.0, 1e-15);
    expectDefaultDatabase(db, {1, 0});
}

TEST(CapytaineImport, MissingHydrostaticsIsZeroWithAWarning) {
    Synthetic s;
    s.omit = {"hydrostatic_stiffness"};
    const Imported r = importFile(write(s, "nohs.nc"));
    EXPECT_EQ(r.imported.databases[0].hydrostaticStiffness, MatrixX::Zero(3, 3));
    bool warned = false;
    for (const std::string& line : r.log)
        warned = warned || line.rfind("warning: the dataset has no hydrostatic_stiffness", 0) == 0;
    EXPECT_TRUE(warned);
}

TEST(CapytaineImport, MultiBodyCrossBlocksAndNames) {
    Synthetic s;
    s.dofs = {"a__Surge", "a__Heave", "b__Heave", "b__Pitch"};
    s.rotationCentres = {{"a", {1, 0, 0}}, {"b", {-1, 0, -2}}};
    ImportOptions o;
    o.bodies = {"float", "spar"};
    const Imported r = importFile(write(s, "pair.nc"), o);
    ASSERT_EQ(r.imported.databases.size(), 2u);
    const HydroDatabase& a = r.imported.databases[0];
    const HydroDatabase& b = r.imported.databases[1];
    EXPECT_EQ(a.name, "float");
    EXPECT_EQ(b.name, "spar");
    EXPECT_EQ(a.referencePoint, Vector3(1, 0, 0));
    EXPECT_EQ(b.referencePoint, Vector3(-1, 0, -2));
    EXPECT_EQ(b.dofs, (std::vector<Dof>{Dof::heave, Dof::pitch}));
    ASSERT_EQ(a.crossBody.size(), 1u);
    ASSERT_EQ(b.crossBody.size(), 1u);
    EXPECT_EQ(a.crossBody[0].otherName, "spar");
    EXPECT_EQ(b.crossBody[0].otherName, "float");
    using capytaineTest::addedMass;
    using capytaineTest::damping;
    for (std::size_t f = 0; f < 2; ++f) {
        // Own blocks: rows and columns 0-1 (a) and 2-3 (b); cross blocks a->b rows 0-1 columns 2-3, b->a the mirror.
        EXPECT_EQ(a.addedMass[f],
                  (MatrixX(2, 2) << addedMass(f, 0, 0), addedMass(f, 0, 1), addedMass(f, 1, 0), addedMass(f, 1, 1))
                      .finished());
        EXPECT_EQ(b.damping[f],
                  (MatrixX(2, 2) << damping(f, 2, 2), damping(f, 2, 3), damping(f, 3, 2), damping(f, 3, 3)).finished());
        EXPECT_EQ(a.crossBody[0].addedMass[f],
                  (MatrixX(2, 2) << addedMass(f, 0, 2), addedMass(f, 0, 3), addedMass(f, 1, 2), addedMass(f, 1, 3))
                      .finished());
        EXPECT_EQ(b.crossBody[0].damping[f],
                  (MatrixX(2, 2) << damping(f, 2, 0), damping(f, 2, 1), damping(f, 3, 0), damping(f, 3, 1)).finished());
    }
    // The stiffness formula has off-diagonal terms 7 i + j: the cross-body stiffness block carries them.
    EXPECT_EQ(a.crossBody[0].stiffness, (MatrixX(2, 2) << 2, 3, 9, 10).finished());
    EXPECT_EQ(b.hydrostaticStiffness, (MatrixX(2, 2) << 5002, 17, 23, 5003).finished());
    // Excitation rows of b: dataset DOFs 2 and 3, conjugated.
    EXPECT_EQ(b.excitation[1](1, 0), std::conj(capytaineTest::excitation(1, 0, 3)));
}

TEST(CapytaineImport, BodiesFromTheInertiaMatrixAboutTheReferencePoint) {
    // m = 2, centre of mass 0.5 m ahead of and 1 m below the rotation centre (0, 0, -0.5): r = (0.5, 0, -1);
    // I_G = [[3 0 0.2] [0 4 0] [0.2 0 5]]. About the rotation centre (by hand):
    //   S(r) = [[0 1 0] [-1 0 -0.5] [0 0.5 0]],  -m S(r) = [[0 -2 0] [2 0 1] [0 -1 0]]
    //   -m S S = 2 [[1 0 0.5] [0 1.25 0] [0.5 0 0.25]] = [[2 0 1] [0 2.5 0] [1 0 0.5]]
    //   rotational block I_G - m S S = [[5 0 1.2] [0 6.5 0] [1.2 0 5.5]]
    // clang-format off
    const std::vector<double> m = {
        2, 0, 0,  0,  -2,  0,    //
        0, 2, 0,  2,  0,   1,    //
        0, 0, 2,  0,  -1,  0,    //
        0, 2, 0,  5,  0,   1.2,  //
        -2, 0, -1, 0, 6.5, 0,    //
        0, 1, 0,  1.2, 0,  5.5};
    // clang-format on
    Synthetic s;
    s.dofs = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
    s.inertia = m;
    const Imported r = importFile(write(s, "rigid.nc"));
    ASSERT_EQ(r.imported.bodies.size(), 1u);
    const import::ImportedBody& b = r.imported.bodies[0];
    EXPECT_EQ(b.name, "rigid");
    EXPECT_EQ(b.hydroBody, "rigid");
    EXPECT_DOUBLE_EQ(b.mass, 2);
    EXPECT_NEAR((b.centreOfMass - Vector3(0.5, 0, -1.5)).norm(), 0, 1e-14);
    EXPECT_EQ(b.referencePoint, Vector3(0, 0, -0.5));
    EXPECT_NEAR((b.inertia - (Matrix3() << 3, 0, 0.2, 0, 4, 0, 0.2, 0, 5).finished()).norm(), 0, 1e-14);
    // -hydroOnly keeps the case's own bodies.
    ImportOptions o;
    o.hydroOnly = true;
    EXPECT_TRUE(importFile(write(s, "rigid.nc"), o).imported.bodies.empty());
}

// ---- DOF-subset mass matrices (issue 7 item 6) -----------------------------------------------------------------
// Blocks built by hand from m, r = G - p and I_G with the rigid-body mass matrix [[m I, -m S(r)], [m S(r), J]],
// J = I_G - m S(r) S(r) = I_G + m (|r|^2 I - r r^T): (surge, pitch) = m r_z, (heave, pitch) = -m r_x,
// (heave, roll) = m r_y, J_xx = Ixx + m (r_y^2 + r_z^2), J_yy = Iyy + m (r_x^2 + r_z^2), J_xy = Ixy - m r_x r_y.

TEST(MassMatrixSplit, SurgeHeavePitchDeterminesMassXzAndIyy) {
    // m = 2, r = (0.5, ?, -1), Iyy = 4: (surge, pitch) = -2, (heave, pitch) = -1, J_yy = 4 + 2 (0.25 + 1) = 6.5.
    const MatrixX m = (MatrixX(3, 3) << 2, 0, -2, 0, 2, -1, -2, -1, 6.5).finished();
    const Vector3 p(1, 2, 3);
    const MassSplit s = splitMassMatrix(m, {Dof::surge, Dof::heave, Dof::pitch}, p, Vector3(7, 8, 9), "barge");
    EXPECT_EQ(s.mass, 2);
    EXPECT_EQ(s.centreOfMass, Vector3(1.5, 8, 2));  // y is not in the block: `otherwise`'s
    EXPECT_EQ(s.centreFound, (std::array<bool, 3>{true, false, true}));
    EXPECT_EQ(s.inertia, (Matrix3() << 0, 0, 0, 0, 4, 0, 0, 0, 0).finished());
    // The DOFs in another order read the same: (pitch, surge, heave).
    const MatrixX q = (MatrixX(3, 3) << 6.5, -2, -1, -2, 2, 0, -1, 0, 2).finished();
    const MassSplit t = splitMassMatrix(q, {Dof::pitch, Dof::surge, Dof::heave}, p, Vector3(7, 8, 9), "barge");
    EXPECT_EQ(t.centreOfMass, s.centreOfMass);
    EXPECT_EQ(t.inertia, s.inertia);
}

TEST(MassMatrixSplit, UndeterminedComponentThatEntersTheInertia) {
    // heave, roll, pitch about p = 0: r_x and r_y from the couplings, r_z from `otherwise` (0.5), and it enters
    // J_xx and J_yy. m = 3, r = (1, 2, 0.5), Ixx 5, Iyy 6, Ixy 0.5:
    //   (heave, roll) = m r_y = 6, (heave, pitch) = -m r_x = -3,
    //   J_xx = 5 + 3 (4 + 0.25) = 17.75, J_yy = 6 + 3 (1 + 0.25) = 9.75, J_xy = 0.5 - 3 * 2 = -5.5.
    const MatrixX m = (MatrixX(3, 3) << 3, 6, -3, 6, 17.75, -5.5, -3, -5.5, 9.75).finished();
    const MassSplit s =
        splitMassMatrix(m, {Dof::heave, Dof::roll, Dof::pitch}, Vector3::Zero(), Vector3(9, 9, 0.5), "b");
    EXPECT_EQ(s.centreOfMass, Vector3(1, 2, 0.5));
    EXPECT_EQ(s.centreFound, (std::array<bool, 3>{true, true, false}));
    EXPECT_NEAR((s.inertia - (Matrix3() << 5, 0.5, 0, 0.5, 6, 0, 0, 0, 0).finished()).norm(), 0, 1e-14);
}

TEST(MassMatrixSplit, AllSixAndTranslationsOnly) {
    // The 6x6 of BodiesFromTheInertiaMatrixAboutTheReferencePoint: m 2, r (0.5 0 -1), I_G [[3 0 .2] [0 4 0] [.2 0 5]].
    // clang-format off
    const MatrixX m = (MatrixX(6, 6) <<
        2, 0, 0,  0,  -2,  0,
        0, 2, 0,  2,  0,   1,
        0, 0, 2,  0,  -1,  0,
        0, 2, 0,  5,  0,   1.2,
        -2, 0, -1, 0, 6.5, 0,
        0, 1, 0,  1.2, 0,  5.5).finished();
    // clang-format on
    const std::vector<Dof> six{Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
    const MassSplit s = splitMassMatrix(m, six, Vector3(0, 0, -0.5), Vector3(9, 9, 9), "rigid");
    EXPECT_EQ(s.centreOfMass, Vector3(0.5, 0, -1.5));
    EXPECT_EQ(s.centreFound, (std::array<bool, 3>{true, true, true}));
    EXPECT_NEAR((s.inertia - (Matrix3() << 3, 0, 0.2, 0, 4, 0, 0.2, 0, 5).finished()).norm(), 0, 1e-14);
    // Surge and heave only: the mass; the centre of mass wholly `otherwise`'s, no inertia.
    const MassSplit t = splitMassMatrix((MatrixX(2, 2) << 7, 0, 0, 7).finished(), {Dof::surge, Dof::heave},
                                        Vector3::Zero(), Vector3(1, 2, 3), "cyl");
    EXPECT_EQ(t.mass, 7);
    EXPECT_EQ(t.centreOfMass, Vector3(1, 2, 3));
    EXPECT_EQ(t.centreFound, (std::array<bool, 3>{false, false, false}));
    EXPECT_EQ(t.inertia, Matrix3::Zero());
    EXPECT_EQ(couplingsOf(0), "(sway, yaw) or (heave, pitch)");
    EXPECT_EQ(couplingsOf(1), "(surge, yaw) or (heave, roll)");
    EXPECT_EQ(couplingsOf(2), "(surge, pitch) or (sway, roll)");
}

TEST(MassMatrixSplit, ContradictionsNameTheEntries) {
    const std::vector<Dof> shp{Dof::surge, Dof::heave, Dof::pitch};
    const auto error = [](const MatrixX& m, const std::vector<Dof>& dofs) -> std::string {
        try {
            splitMassMatrix(m, dofs, Vector3::Zero(), Vector3::Zero(), "barge");
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "no error";
    };
    EXPECT_EQ(error((MatrixX(3, 3) << 1000, 0, 0, 0, 1200, 0, 0, 0, 50).finished(), shp),
              "found 1200 at (heave, heave) and 1000 at (surge, surge) of body barge, expected one mass on every "
              "translational diagonal (a rigid body)");
    EXPECT_EQ(error((MatrixX(3, 3) << 1000, 0, 30, 0, 1000, 0, -30, 0, 50).finished(), shp),
              "found -30 at (pitch, surge) and 30 at (surge, pitch) of body barge, expected a symmetric matrix");
    EXPECT_EQ(error((MatrixX(3, 3) << 1000, 5, 0, 5, 1000, 0, 0, 0, 50).finished(), shp),
              "found 5 at (heave, surge) of body barge, expected 0 (a rigid body's translations do not couple)");
    EXPECT_EQ(error((MatrixX(3, 3) << -4, 0, 0, 0, -4, 0, 0, 0, 50).finished(), shp),
              "found the mass -4 at (surge, surge) of body barge, expected a positive mass");
    // A force along x has no moment about x.
    EXPECT_EQ(error((MatrixX(2, 2) << 10, 3, 3, 50).finished(), {Dof::surge, Dof::roll}),
              "found 3 at (surge, roll) of body barge, expected 0 (a force along an axis has no moment about it: "
              "a rigid body's (surge, roll) coupling is zero)");
    // (surge, pitch) = m r_z and (sway, roll) = -m r_z: 20 and 20 give r_z = 2 and -2.
    EXPECT_EQ(error((MatrixX(4, 4) << 10, 0, 0, 20, 0, 10, 20, 0, 0, 20, 500, 0, 20, 0, 0, 500).finished(),
                    {Dof::surge, Dof::sway, Dof::roll, Dof::pitch}),
              "found 20 at (sway, roll) and 20 at (surge, pitch) of body barge, expected one centre of mass: they "
              "give the offset z = -2 m and 2 m from the reference point");
    // J_yy = 1 < m (r_x^2 + r_z^2) = 10 * 1: the inertia about G would be negative.
    EXPECT_EQ(error((MatrixX(3, 3) << 10, 0, -10, 0, 10, 0, -10, 0, 1).finished(), shp),
              "found an inertia about the centre of mass with principal moments (-9 0 0) kg m^2 of body barge, "
              "expected a positive semi-definite tensor (the rotational block is smaller than the mass's own "
              "moment about the reference point)");
}

// The case: a Capytaine dataset with surge, heave and pitch only gets its constant/bodies, with the
// dataset's DOFs and only Iyy.
TEST(CapytaineImport, SubsetDatasetWritesTheBodyWithWhatItDetermines) {
    Synthetic s;  // Surge Heave Pitch, rotation_center (0 0 -0.5)
    // m = 2, r = (0.5, ?, -1), Iyy = 4 (as in MassMatrixSplit.SurgeHeavePitchDeterminesMassXzAndIyy).
    s.inertia = std::vector<double>{2, 0, -2, 0, 2, -1, -2, -1, 6.5};
    const Imported r = importFile(write(s, "shp.nc"));
    ASSERT_EQ(r.imported.bodies.size(), 1u);
    const import::ImportedBody& b = r.imported.bodies[0];
    EXPECT_EQ(b.mass, 2);
    EXPECT_EQ(b.centreOfMass, Vector3(0.5, 0, -1.5));  // y: the reference point's
    EXPECT_EQ(b.referencePoint, Vector3(0, 0, -0.5));
    EXPECT_EQ(b.dofs, (std::vector<Dof>{Dof::surge, Dof::heave, Dof::pitch}));
    EXPECT_EQ(b.inertia(1, 1), 4);
    for (const char* line :
         {"body shp: mass 2 kg, centreOfMass (0.5 0 -1.5) (from inertia_matrix about the reference point)",
          "body shp: centreOfMass y not in inertia_matrix (the DOFs (surge heave pitch) have no (surge, yaw) or "
          "(heave, roll) coupling), so taken from the reference point: the equations of these DOFs do not depend "
          "on it",
          "body shp: inertia { Iyy } only, the components the DOFs (surge heave pitch) use"})
        EXPECT_NE(std::find(r.log.begin(), r.log.end(), line), r.log.end()) << line;
    // What constant/bodies says: the components form with Iyy alone, and the dataset's DOFs.
    const std::string text = import::bodiesText(r.imported.bodies, "test");
    EXPECT_NE(text.find("    inertia         { Iyy 4; }\n"), std::string::npos) << text;
    EXPECT_NE(text.find("    dofs            (surge heave pitch);\n"), std::string::npos) << text;
    EXPECT_NE(text.find("    centreOfMass    (0.5 0 -1.5);\n"), std::string::npos) << text;
    // Capytaine 3.x's center_of_mass fills the component the matrix does not hold.
    CapytaineDataset ds = readCapytaineDataset(NetcdfFile(scratch("shp.nc"), "shp.nc"));
    ds.centresOfMass = {{"", Vector3(0.5, 0.25, -1.5)}};
    ImportOptions o;
    o.defaultName = "shp";
    const Imported c = convertDataset(ds, o);
    EXPECT_EQ(c.imported.bodies[0].centreOfMass, Vector3(0.5, 0.25, -1.5));
    // Translations only: no inertia written at all.
    Synthetic t;
    t.dofs = {"Surge", "Heave"};
    t.inertia = std::vector<double>{3, 0, 0, 3};
    const Imported u = importFile(write(t, "sh.nc"));
    ASSERT_EQ(u.imported.bodies.size(), 1u);
    EXPECT_EQ(u.imported.bodies[0].mass, 3);
    EXPECT_EQ(import::bodiesText(u.imported.bodies, "test").find("    inertia "), std::string::npos);
}

// A rotation-only dataset has no mass in its inertia_matrix: constant/bodies is not written, with a warning that
// says why; the hydroData is.
TEST(CapytaineImport, RotationOnlyDatasetWritesNoBodies) {
    Synthetic s;
    s.dofs = {"Roll", "Pitch"};
    s.inertia = std::vector<double>{5, 0, 0, 6};
    const Imported r = importFile(write(s, "rp.nc"));
    EXPECT_TRUE(r.imported.bodies.empty());
    EXPECT_EQ(r.imported.databases.size(), 1u);
    const std::string line =
        "warning: constant/bodies: not written: body rp has only rotational DOFs (roll pitch), so inertia_matrix "
        "holds its moments of inertia about the reference point but no mass; write constant/bodies by hand (mass, "
        "centreOfMass, inertia about it)";
    EXPECT_NE(std::find(r.log.begin(), r.log.end(), line), r.log.end());
}

TEST(CapytaineImport, ReferencePointOptionWhereTheDatasetHasNone) {
    Synthetic s;
    s.rotationCentres.clear();  // a Capytaine 2.x dataset
    const fs::path p = write(s, "old.nc");
    EXPECT_EQ(errorOf(p),
              "old.nc: rotation_center: found no rotation centre for body old, expected -referencePoint "
              "'(x y z)': the point the dataset's rotations and moments are about (Capytaine 2.x datasets "
              "do not store it)");
    ImportOptions o;
    o.referencePoints = {{"", Vector3(1, 2, 3)}};
    EXPECT_EQ(importFile(p, o).imported.databases[0].referencePoint, Vector3(1, 2, 3));
    // Where the dataset has one, a different point is an error, the same one is fine.
    const fs::path q = write(Synthetic{}, "new.nc");
    EXPECT_NE(errorOf(q, o).find("-referencePoint: found (1 2 3) for body new, expected the dataset's rotation_center "
                                 "(0 0 -0.5)"),
              std::string::npos);
    o.referencePoints = {{"new", Vector3(0, 0, -0.5)}};
    EXPECT_EQ(importFile(q, o).imported.databases[0].referencePoint, Vector3(0, 0, -0.5));
    o.referencePoints = {{"other", Vector3(0, 0, -0.5)}};
    EXPECT_NE(errorOf(q, o).find("found the body other, expected one of (new)"), std::string::npos);
}

// Two surge-heave cylinders (issue 7, item 6): nothing rotates, so no reference point is needed; the dataset's
// center_of_mass is taken where it has one, else the origin, and the log says which.
TEST(CapytaineImport, TranslationalBodiesNeedNoReferencePoint) {
    Synthetic s;
    s.dofs = {"cyl1__Surge", "cyl1__Heave", "cyl2__Surge", "cyl2__Heave"};
    s.rotationCentres.clear();
    const fs::path p = write(s, "cylinders.nc");
    CapytaineDataset ds = readCapytaineDataset(NetcdfFile(p, "cylinders.nc"));
    Imported r = convertDataset(ds, {});
    ASSERT_EQ(r.imported.databases.size(), 2u);
    EXPECT_EQ(r.imported.databases[0].referencePoint, Vector3::Zero());
    EXPECT_EQ(r.imported.databases[1].referencePoint, Vector3::Zero());
    const auto logged = [&](const std::string& line) {
        return std::find(r.log.begin(), r.log.end(), line) != r.log.end();
    };
    EXPECT_TRUE(
        logged("body cyl1: only translational DOFs (surge heave), so no rotation centre is needed: "
               "referencePoint (0 0 0), the origin (translational DOFs only)"));
    // Capytaine 3.x stores each body's center_of_mass: that point is taken.
    ds.centresOfMass = {{"cyl1", Vector3(1, 0, -2)}, {"cyl2", Vector3(5, 0.5, -3)}};
    r = convertDataset(ds, {});
    EXPECT_EQ(r.imported.databases[0].referencePoint, Vector3(1, 0, -2));
    EXPECT_EQ(r.imported.databases[1].referencePoint, Vector3(5, 0.5, -3));
    EXPECT_TRUE(
        logged("body cyl2: only translational DOFs (surge heave), so no rotation centre is needed: "
               "referencePoint (5 0.5 -3), center_of_mass (translational DOFs only)"));
    // The translational coefficients do not depend on it: surge-surge added mass is the dataset's, unchanged.
    EXPECT_EQ(r.imported.databases[1].addedMass[0](0, 0), ds.addedMass[0](2, 2));
    // A body that pitches still needs one.
    s.dofs = {"cyl1__Surge", "cyl1__Heave", "cyl2__Surge", "cyl2__Pitch"};
    EXPECT_NE(errorOf(write(s, "pitching.nc")).find("found no rotation centre for body cyl2"), std::string::npos);
}

TEST(CapytaineImport, InfiniteFrequencyIsSkipped) {
    Synthetic s;
    s.omega = {INFINITY, 0.5, 1.0};
    // Capytaine solves no diffraction problem at omega = inf: a NaN there (the excitation's second value: f = 0,
    // d = 0, DOF 1) goes with the skipped frequency.
    s.nanIn = "excitation_force";
    const Imported r = importFile(write(s, "inf.nc"));
    const HydroDatabase& db = r.imported.databases[0];
    EXPECT_EQ(db.frequencies, (std::vector<double>{0.5, 1.0}));
    EXPECT_EQ(db.addedMass[0](1, 2), capytaineTest::addedMass(1, 1, 2));
    // The infinite-frequency added mass (file frequency 0) is the database's addedMassInfinite.
    ASSERT_EQ(db.addedMassInfinite.rows(), db.addedMass[0].rows());
    for (Eigen::Index i = 0; i < db.addedMassInfinite.rows(); ++i)
        for (Eigen::Index j = 0; j < db.addedMassInfinite.cols(); ++j)
            EXPECT_EQ(db.addedMassInfinite(i, j),
                      capytaineTest::addedMass(0, static_cast<std::size_t>(i), static_cast<std::size_t>(j)))
                << i << " " << j;
    EXPECT_EQ(db.addedMassZero.size(), 0);
    Synthetic finite;
    EXPECT_EQ(importFile(write(finite, "finite.nc")).imported.databases[0].addedMassInfinite.size(), 0);
}

// The RM3 dataset of WEC-Sim (Capytaine 2.3.1, the tutorial's copy) against numbers quoted in its SOURCE.txt.
TEST(CapytaineImport, RealRm3DatasetMatchesItsQuotedNumbers) {
    const fs::path p = fs::path(OFREQ_SOURCE_DIR) / "tutorials/oFreq/RM3capytaine/rm3_hydrodynamics.nc";
    ImportOptions o;
    o.bodies = {"float", "spar"};
    o.referencePoints = {{"float", Vector3(0, 0, -0.72)}, {"rm3_spar", Vector3(0, 0, -21.29)}};
    const Imported r = importFile(p, o);
    ASSERT_EQ(r.imported.databases.size(), 2u);
    const HydroDatabase& fl = r.imported.databases[0];
    const HydroDatabase& sp = r.imported.databases[1];
    ASSERT_EQ(fl.frequencies.size(), 260u);
    EXPECT_DOUBLE_EQ(fl.frequencies.front(), 0.02);
    EXPECT_NEAR(fl.frequencies.back(), 5.2, 1e-12);
    const std::size_t k = 24;  // omega = 0.5
    ASSERT_NEAR(fl.frequencies[k], 0.5, 1e-12);
    // SOURCE.txt (WAMIT vs Capytaine at omega = 0.5): Capytaine's A33 1.915e6, spar A99 1.16e7 and A39 -6.2e5,
    // A39 being the float's heave force from the spar's heave motion: row float heave, column spar heave. The
    // mirror entry A93 differs by 8 % in this dataset (-572757.15 read with xarray), which pins the orientation.
    EXPECT_NEAR(fl.addedMass[k](2, 2), 1.915e6, 0.0005e6);
    EXPECT_NEAR(sp.addedMass[k](2, 2), 1.16e7, 0.005e7);
    EXPECT_NEAR(fl.crossBody[0].addedMass[k](2, 2), -6.2e5, 0.05e5);
    EXPECT_NEAR(sp.crossBody[0].addedMass[k](2, 2), -572757.15, 0.01);
    // Masses rho V (SOURCE.txt of wecsim_rm3_wamit: 725,833 and 886,687 kg), centre of mass = rotation centre.
    ASSERT_EQ(r.imported.bodies.size(), 2u);
    EXPECT_NEAR(r.imported.bodies[0].mass, 725833, 1);
    EXPECT_NEAR(r.imported.bodies[1].mass, 886687, 1.5);
    EXPECT_NEAR((r.imported.bodies[1].centreOfMass - Vector3(0, 0, -21.29)).norm(), 0, 1e-9);
    // Float heave hydrostatics, WAMIT's C33 = 285.52 rho g (same geometry), and the low-frequency heave
    // excitation tends to it (F3 -> rho g A_wp as omega -> 0).
    EXPECT_NEAR(fl.hydrostaticStiffness(2, 2) / (285.52 * 1000 * 9.81), 1, 1e-3);
    EXPECT_NEAR(fl.excitation[0](2, 0).real() / fl.hydrostaticStiffness(2, 2), 1, 1e-3);
}

// ---- Bad input through the command line ------------------------------------------------------------------------

namespace {

struct CliRun {
    int status;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CliRun runImporter(const std::string& args, const fs::path& cwd) {
    const fs::path out = scratch("stdout.txt"), err = scratch("stderr.txt");
    const std::string cmd = "cd '" + cwd.string() + "' && '" + std::string(CAPYTAINE_TO_OFREQ) + "' " + args + " > '" +
                            out.string() + "' 2> '" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// Every failure: status 1, one line on stderr starting with the message's file, nothing written in the case.
void expectCleanFailure(const std::string& file, const Synthetic* s, const std::string& args,
                        const std::string& message) {
    const fs::path dir = scratch("cli");
    fs::create_directories(dir);
    if (s) capytaineTest::writeSynthetic(*s, dir / file);
    const fs::path caseDir = dir / "case";
    fs::remove_all(caseDir);
    fs::create_directories(caseDir / "constant");
    std::ofstream(caseDir / "constant/bodies") << "untouched\n";
    const CliRun r = runImporter("-case case " + file + " " + args, dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_EQ(r.err, "capytaineToOFreq: error: " + message + "\n");
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
    std::vector<std::string> left;
    for (const auto& e : fs::recursive_directory_iterator(caseDir))
        left.push_back(e.path().lexically_relative(caseDir).string());
    EXPECT_EQ(left, (std::vector<std::string>{"constant", "constant/bodies"}));
    EXPECT_EQ(slurp(caseDir / "constant/bodies"), "untouched\n");
}

}  // namespace

TEST(CapytaineBadInput, MissingFile) {
    expectCleanFailure("missing.nc", nullptr, "", "missing.nc: cannot find the file missing.nc");
}

TEST(CapytaineBadInput, NotNetcdf) {
    const fs::path dir = scratch("cli");
    fs::create_directories(dir);
    std::ofstream(dir / "text.nc") << "omega 0.5 1.0\n";
    expectCleanFailure("text.nc", nullptr, "",
                       "text.nc: found a file that is not NetCDF (it starts with neither \"CDF\" nor HDF5's "
                       "signature), expected a Capytaine NetCDF dataset");
}

namespace {

// A copy of a shipped dataset, changed by `edit`, in the command-line tests' folder.
void writeEdited(const fs::path& from, const std::string& name, const std::function<void(std::string&)>& edit) {
    std::string bytes = slurp(from);
    edit(bytes);
    const fs::path dir = scratch("cli");
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << bytes;
}

const fs::path rm3 = fs::path(OFREQ_SOURCE_DIR) / "tutorials/oFreq/RM3capytaine/rm3_hydrodynamics.nc";
const fs::path sphere = fs::path(OFREQ_SOURCE_DIR) / "tests/importers/capytaine/data/sphere.nc";

}  // namespace

// The RM3 dataset is netCDF-3 64-bit offset: its header's counts are checked against the file before the netCDF
// library allocates by them (byte 12 is the high byte of the dimension count: 0x20 made nc_open allocate 28 GB
// and crash; byte 452 the high byte of the 7th global attribute's length: 16.7 GB).
TEST(CapytaineBadInput, CorruptNetcdf3HeaderCounts) {
    writeEdited(rm3, "b12.nc", [](std::string& b) { b[12] = 0x20; });
    expectCleanFailure("b12.nc", nullptr, "",
                       "b12.nc: found 536870920 dimensions at byte 12, more than the 765824 bytes after it can hold: "
                       "the file is truncated or its header is corrupt");
    writeEdited(rm3, "b452.nc", [](std::string& b) { b[452] = char(0xff); });
    expectCleanFailure("b452.nc", nullptr, "",
                       "b452.nc: found 4278190081 as the value count of attribute 7 of the file at byte 452, "
                       "expected a non-negative count (a corrupt header)");
}

TEST(CapytaineBadInput, TruncatedFilesSayTruncated) {
    const std::size_t n = fs::file_size(rm3);
    writeEdited(rm3, "half.nc", [&](std::string& b) { b.resize(n / 2); });
    // radiation_damping begins at byte 303408 and holds (omega 260, radiating_dof 12, influenced_dof 12) doubles
    // (its header, read by a few lines of Python from the format specification).
    expectCleanFailure("half.nc", nullptr, "",
                       "half.nc: the file is truncated: variable radiation_damping needs bytes 303408 to " +
                           std::to_string(303408 + 260 * 12 * 12 * 8) + ", the file has " + std::to_string(n / 2) +
                           " bytes");
    writeEdited(rm3, "last.nc", [&](std::string& b) { b.resize(n - 1); });
    const CliRun r = runImporter("-case case last.nc", scratch("cli"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("last.nc: the file is truncated: variable "), std::string::npos) << r.err;
    writeEdited(rm3, "header.nc", [&](std::string& b) { b.resize(40); });
    expectCleanFailure("header.nc", nullptr, "",
                       "header.nc: found 8 dimensions at byte 12, more than the 24 bytes after it can hold: the "
                       "file is truncated or its header is corrupt");
    // 16 bytes before the list, then omega, radiating_dof, influenced_dof, string18, each 4 + name (padded) + 4.
    writeEdited(rm3, "header2.nc", [&](std::string& b) { b.resize(120); });
    expectCleanFailure("header2.nc", nullptr, "",
                       "header2.nc: the file is truncated: its 120 bytes end inside the header, in the name length of "
                       "dimension 6, expected a complete NetCDF header");
    // netCDF-4 (HDF5, what Capytaine writes by default): the superblock's end-of-file address.
    const std::size_t m = fs::file_size(sphere);
    writeEdited(sphere, "sphereHalf.nc", [&](std::string& b) { b.resize(m / 2); });
    expectCleanFailure("sphereHalf.nc", nullptr, "",
                       "sphereHalf.nc: the file is truncated: its HDF5 superblock says it has " + std::to_string(m) +
                           " bytes, it has " + std::to_string(m / 2));
}

TEST(CapytaineBadInput, OnlyRegularFiles) {
    const fs::path dir = scratch("cli");
    fs::create_directories(dir / "folder.nc");
    expectCleanFailure("folder.nc", nullptr, "", "folder.nc: found a directory, expected the file folder.nc");
    ASSERT_EQ(::mkfifo((dir / "pipe.nc").c_str(), 0600), 0);
    expectCleanFailure("pipe.nc", nullptr, "", "pipe.nc: pipe.nc is not a regular file (found a FIFO)");
    expectCleanFailure("/dev/zero", nullptr, "",
                       "/dev/zero: /dev/zero is not a regular file (found a character device)");
    {
        std::ofstream(dir / "sparse.nc").close();
        fs::resize_file(dir / "sparse.nc", std::uintmax_t{2} << 30);
    }
    expectCleanFailure("sparse.nc", nullptr, "",
                       "sparse.nc: the file sparse.nc is larger than the 512 MB limit (2147483648 bytes)");
    fs::remove(dir / "sparse.nc");
}

// What the netCDF library does with a file is run in a child first: a crash or a runaway allocation there is
// an InputError here, and an InputError there is rethrown here with its location.
TEST(CapytaineBadInput, IsolatedReadReportsTheChildsFate) {
    const IsolationLimits limits{std::uint64_t{64} << 20, 5};
    try {
        runIsolated([] { ::raise(SIGSEGV); }, "x.nc", limits);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        // "crashed reading it (signal 11, ...)"; under AddressSanitizer, whose handler reports the SEGV and
        // exits, "stopped reading it (exit status 1, ...)".
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("x.nc: found a file the netCDF library cannot read: the library ", 0), 0u) << m;
        EXPECT_TRUE(m.find("crashed reading it (signal 11") != std::string::npos ||
                    m.find("stopped reading it (exit status") != std::string::npos)
            << m;
        EXPECT_NE(m.find("in an isolated process"), std::string::npos) << m;
    }
    try {
        runIsolated([] { throw InputError({"x.nc", 3, 4, "omega"}, "found 2, expected 3"); }, "x.nc", limits);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "x.nc:3-4: omega: found 2, expected 3");
    }
    int calls = 0;
    runIsolated([&] { ++calls; }, "x.nc", limits);
    EXPECT_EQ(calls, 1);  // the child's increment is the child's; the parent reads once, after it
#if !defined(__SANITIZE_ADDRESS__)
    try {
        runIsolated([] { std::vector<char> v(std::size_t{1} << 30, 1); }, "x.nc", limits);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "x.nc: found a file the netCDF library cannot read: reading it needs more than the 64 "
                     "MB memory limit, expected a Capytaine NetCDF dataset (a corrupt file?)");
    }
#endif
}

TEST(CapytaineBadInput, MissingVariables) {
    Synthetic s;
    s.omit = {"added_mass"};
    expectCleanFailure(
        "a.nc", &s, "",
        "a.nc: added_mass: found no variable added_mass, expected Capytaine's added mass (a radiation dataset)");
    s.omit = {"radiation_damping"};
    expectCleanFailure(
        "b.nc", &s, "",
        "b.nc: radiation_damping: found no variable radiation_damping, expected Capytaine's radiation damping");
    s.omit = {"excitation_force"};
    expectCleanFailure("c.nc", &s, "",
                       "c.nc: excitation_force: found no variable excitation_force, expected excitation_force or both "
                       "diffraction_force and Froude_Krylov_force");
    s.omit = {"influenced_dof"};
    expectCleanFailure("d.nc", &s, "",
                       "d.nc: influenced_dof: found no variable influenced_dof, expected the DOF names of the "
                       "dataset's force rows (Capytaine's influenced_dof)");
}

TEST(CapytaineBadInput, WrongDimensions) {
    Synthetic s;
    s.addedMassDims = {"omega", "influenced_dof"};
    expectCleanFailure("dims.nc", &s, "",
                       "dims.nc: added_mass: found dimensions (omega, influenced_dof), expected (omega, "
                       "influenced_dof, radiating_dof) in any order");
    s.addedMassDims = {"omega", "wave_direction", "influenced_dof", "radiating_dof"};
    expectCleanFailure("dims2.nc", &s, "",
                       "dims2.nc: added_mass: found dimensions (omega, wave_direction, influenced_dof, radiating_dof), "
                       "expected (omega, influenced_dof, radiating_dof) in any order, with omega or period, freq, "
                       "wavenumber or wavelength as the frequency dimension");
}

TEST(CapytaineBadInput, NaNInTheData) {
    Synthetic s;
    s.nanIn = "radiation_damping";  // second value: omega 0.5, influenced Surge, radiating Heave
    expectCleanFailure("nan.nc", &s, "",
                       "nan.nc: radiation_damping: found nan at omega = 0.5 rad/s, influenced_dof = Surge, "
                       "radiating_dof = Heave, expected finite numbers");
    s.nanIn = "excitation_force";  // second value: re of omega 0.5, direction 0, DOF Heave
    expectCleanFailure("nan2.nc", &s, "",
                       "nan2.nc: excitation_force: found nan at complex = re, omega = 0.5 rad/s, wave_direction = 0 "
                       "rad, influenced_dof = Heave, expected finite numbers");
    s.nanIn = "omega";
    expectCleanFailure("nan3.nc", &s, "", "nan3.nc: omega: found nan at omega index 2, expected finite numbers");
}

TEST(CapytaineBadInput, DuplicateFrequenciesAndDirections) {
    Synthetic s;
    s.omega = {0.5, 1.0, 0.5};
    expectCleanFailure("dup.nc", &s, "",
                       "dup.nc: omega: found the frequency 0.5 twice (entries 1 and 3), expected each once");
    s.omega = {0.5, 1.0};
    s.direction = {0.0, 0.0};
    expectCleanFailure(
        "dup2.nc", &s, "",
        "dup2.nc: wave_direction: found the wave direction 0 twice (entries 1 and 2), expected each once");
}

TEST(CapytaineBadInput, UnknownDofNames) {
    Synthetic s;
    s.dofs = {"Surge", "Heave", "Flex1"};
    expectCleanFailure("flex.nc", &s, "",
                       "flex.nc: influenced_dof: found the DOF Flex1, expected rigid-body DOFs Surge, Sway, Heave, "
                       "Roll, Pitch, Yaw (oFreq has no generalised or flexible modes)");
    s.dofs = {"Surge", "Heave", "Pitch"};
    s.radiating = {"Surge", "Heave", "Roll"};
    expectCleanFailure("rad.nc", &s, "",
                       "rad.nc: radiating_dof: found the DOFs (Surge, Heave, Roll), expected the same DOFs as "
                       "influenced_dof (Surge, Heave, Pitch) (oFreq needs square added mass and damping)");
}

TEST(CapytaineBadInput, ForwardSpeedAndMissingReferencePoint) {
    Synthetic s;
    s.forwardSpeed = 1.5;
    expectCleanFailure(
        "u.nc", &s, "",
        "u.nc: forward_speed: found 1.5 m/s, expected 0 (oFreq has no forward-speed or encounter-frequency terms)");
    Synthetic t;
    t.rotationCentres.clear();
    expectCleanFailure(
        "old.nc", &t, "",
        "old.nc: rotation_center: found no rotation centre for body old, expected -referencePoint '(x y z)': the point "
        "the dataset's rotations and moments are about (Capytaine 2.x datasets do not store it)");
}

// A subset whose inertia_matrix contradicts itself: one message naming the variable, the entries and the body.
TEST(CapytaineBadInput, SubsetInertiaMatrixThatIsNotARigidBody) {
    Synthetic s;
    s.inertia = std::vector<double>{1000, 0, -2, 0, 1200, -1, -2, -1, 6.5};
    expectCleanFailure("two.nc", &s, "",
                       "two.nc: inertia_matrix: found 1200 at (heave, heave) and 1000 at (surge, surge) of body two, "
                       "expected one mass on every translational diagonal (a rigid body) ([[m I, -m S(r)], [m S(r), "
                       "J]] about the reference point; use -hydroOnly to skip it)");
}

// Finite in the file, not finite once converted (review finding 4): nothing may be written with inf in it.
TEST(CapytaineBadInput, ValuesThatOverflowInTheConversion) {
    Synthetic s;
    s.direction = {0.0, 1e308};  // radians: 1e308 * 180 / pi overflows
    expectCleanFailure("dir.nc", &s, "",
                       "dir.nc: wave_direction: found the direction 1e+308 rad, which is inf in degrees, expected a "
                       "direction giving finite directions of constant/hydroData");
    Synthetic t;
    // A rigid body (surge heave pitch), m = 1000, centre of mass 0.5 m below the reference point, J_yy = 1.7e308:
    // the split symmetrises J, 0.5 (J_yy + J_yy), and 2 J_yy is past the largest double (1.797e308).
    t.inertia = std::vector<double>{1000, 0, -500, 0, 1000, 0, -500, 0, 1.7e308};
    expectCleanFailure("inertia.nc", &t, "",
                       "inertia.nc: inertia_matrix: found the block of body inertia (largest entry 1.7e+308), whose "
                       "mass, centre of mass or inertia about it is not finite, expected finite mass, centreOfMass and "
                       "inertia of constant/bodies (use -hydroOnly to skip it)");
}

// rho and g of the dataset are positive (review finding 4: -1e308 was accepted silently).
TEST(CapytaineBadInput, RhoAndGArePositive) {
    Synthetic s;
    s.rho = -1e308;
    expectCleanFailure("rho.nc", &s, "", "rho.nc: rho: found -1e+308, expected a positive water density (kg/m^3)");
    Synthetic t;
    t.g = 0;
    expectCleanFailure("g.nc", &t, "", "g.nc: g: found 0, expected a positive gravitational acceleration (m/s^2)");
}

// Body names taken from the dataset's DOF names follow core/Names' rule and are quoted (review finding 9): a
// terminal escape in a DOF name (the reviewer's twoCylinders.nc with cyl1__ patched to c\x1b[1__) is one message
// with the byte shown as \x1b, never the raw ESC.
TEST(CapytaineBadInput, BodyNameFromTheDofNamesIsCheckedAndQuoted) {
    Synthetic s;
    s.dofs = {"c\x1b[1__Surge", "c\x1b[1__Heave", "cyl2__Surge", "cyl2__Heave"};
    s.rotationCentres = {{"c\x1b[1", {0, 0, 0}}, {"cyl2", {0, 0, 0}}};
    expectCleanFailure("esc.nc", &s, "",
                       "found the body name 'c\\x1b[1', expected letters, digits, '_', '-' and '.' (not first), at "
                       "most 100 characters, since it names a file or folder; it holds '\\x1b' (in the DOF names: "
                       "rename with -bodies (a b ...))");
}

TEST(CapytaineBadInput, CommandLine) {
    Synthetic s;
    expectCleanFailure("ok.nc", &s, "-referencePoint '(1 2)'",
                       "-referencePoint: found 2 numbers in '(1 2)', expected x y z per body: '((x y z) ...)', "
                       "'(x y z)' or 'NAME (x y z)' (m)");
    expectCleanFailure("ok.nc", &s, "-bodies '(a b)'",
                       "-bodies: found -bodies for a single-body dataset (ok.nc), expected -body NAME");
    expectCleanFailure("ok.nc", &s, "-body 9lives",
                       "-body: found the body name '9lives', expected a name that starts with a letter or '_': it is "
                       "also a keyword of constant/bodies, where a name that starts with '9' can read as a number");
    // The one rule for names that become paths (core/Names), quoting at most 80 characters of the name.
    expectCleanFailure("ok.nc", &s, "-body ../x",
                       "-body: found the body name '../x', expected letters, digits, '_', '-' and '.' (not first), at "
                       "most 100 characters, since it names a file or folder; it starts with '.'");
    expectCleanFailure("ok.nc", &s, "-body " + std::string(300, 'x'),
                       "-body: found the body name '" + std::string(80, 'x') +
                           "... (300 bytes)', expected letters, digits, '_', '-' and '.' (not first), at most 100 "
                           "characters, since it names a file or folder; it has 300 characters");
    // Every option once (review finding 10: a repeat was silently last-wins); -referencePoint 'NAME (x y z)'
    // once per body, an unnamed point or list once.
    expectCleanFailure("ok.nc", &s, "-hydroOnly -hydroOnly", "-hydroOnly: found it twice, expected it once");
    expectCleanFailure("ok.nc", &s, "-body a -body b", "-body: found it twice (a, b), expected it once");
    expectCleanFailure("ok.nc", &s, "-referencePoint '(0 0 -0.5)' -referencePoint '(0 0 -0.5)'",
                       "-referencePoint: found it twice (-referencePoint (0 0 -0.5), -referencePoint (0 0 -0.5)), "
                       "expected it once");
    expectCleanFailure("ok.nc", &s, "-referencePoint 'ok (0 0 -0.5)' -referencePoint 'ok (0 0 -0.5)'",
                       "-referencePoint: found two points for body ok, expected one");
    expectCleanFailure("ok.nc", &s, "-body a -bodies '(b)'", "-bodies: found -body and -bodies, expected one of them");
    expectCleanFailure("ok.nc", &s, "-frobnicate",
                       "found the unknown option -frobnicate, expected one of -case -body -bodies -referencePoint "
                       "-hydroOnly -symmetry -help -version (capytaineToOFreq -help lists them)");
}

TEST(CapytaineCommandLine, WritesTheCaseAndLogsWhatItDid) {
    const fs::path dir = scratch("cli-ok");
    fs::remove_all(dir);
    fs::create_directories(dir);
    Synthetic s;
    s.direction = {pi / 4};
    capytaineTest::writeSynthetic(s, dir / "box.nc");
    const CliRun r = runImporter("-case newCase box.nc -body hull", dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    for (const char* line : {"Capytaine 3.0.0 dataset, netCDF-4, 3 DOFs, 1 body\n",
                             "frequencies: 2 from 0.5 to 1 rad/s (dimension omega)\n",
                             "wave directions: 1, (45) degrees, converted from radians\n",
                             "body hull: dofs (surge heave pitch), referencePoint (0 0 -0.5) from rotation_center\n",
                             "constant/bodies: not written (the dataset has no inertia_matrix)\n",
                             "wrote constant/hydroData/hull\n", "End\n"})
        EXPECT_NE(r.out.find(line), std::string::npos) << line << " not in\n" << r.out;
    EXPECT_TRUE(fs::is_regular_file(dir / "newCase/constant/hydroData/hull"));
    const CliRun help = runImporter("-help", dir);
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("Usage: capytaineToOFreq"), std::string::npos);
}
