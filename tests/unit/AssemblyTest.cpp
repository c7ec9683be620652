// Unit tests of the assembly module, one per step of the seed document: the momentum matrix (sec. 4, about an
// offset reference point), the user force sums (eq. 2.6-2.8), the hydrodynamic matrices (eq. 3.1-3.5), the global
// assembly (eq. 5.1-5.4) and the sum over derivative orders (eq. 6.1). The case model is built in code, so these
// tests do not depend on the parser.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <functional>

#include "TestSupport.hpp"
#include "assembly/GlobalSystem.hpp"
#include "assembly/HydroMatrices.hpp"
#include "assembly/MomentumMatrix.hpp"
#include "assembly/UserForces.hpp"

using namespace ofreq;

namespace {

const std::vector<Dof> allSix{Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};

Body makeBody(const std::string& name, double mass, const Matrix3& inertia, const Vector3& centreOfMass,
              const Vector3& referencePoint, std::vector<Dof> dofs) {
    Body b;
    b.name = name;
    b.mass = mass;
    b.inertia = inertia;
    b.centreOfMass = centreOfMass;
    b.referencePoint = referencePoint;
    b.dofs = std::move(dofs);
    return b;
}

MatrixX mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> values) {
    MatrixX m(rows, cols);
    auto it = values.begin();
    for (Eigen::Index i = 0; i < rows; ++i)
        for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
    return m;
}

void expectNear(const MatrixX& actual, const MatrixX& expected, double relTol, const std::string& what) {
    ASSERT_EQ(actual.rows(), expected.rows()) << what;
    ASSERT_EQ(actual.cols(), expected.cols()) << what;
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    for (Eigen::Index i = 0; i < expected.rows(); ++i)
        for (Eigen::Index j = 0; j < expected.cols(); ++j)
            EXPECT_NEAR(actual(i, j), expected(i, j), relTol * scale) << what << " (" << i << ", " << j << ")";
}

void expectNearC(const MatrixXc& actual, const MatrixXc& expected, double relTol, const std::string& what) {
    expectNear(MatrixX(actual.real()), MatrixX(expected.real()), relTol, what + " real part");
    expectNear(MatrixX(actual.imag()), MatrixX(expected.imag()), relTol, what + " imaginary part");
}

// A rigid body made of point masses, for an independent momentum matrix.
struct PointMass {
    double m;
    Vector3 x;
};

// The mass matrix about p from the kinetic energy: a point at x moves with u' + theta' x (x - p), i.e.
// v = J q' with J = [I, columns e_k x (x - p)], so T = 1/2 q'^T (sum m J^T J) q'.
Matrix6 kineticEnergyMassMatrix(const std::vector<PointMass>& points, const Vector3& p) {
    Matrix6 M = Matrix6::Zero();
    for (const PointMass& pm : points) {
        const Vector3 r = pm.x - p;
        Eigen::Matrix<double, 3, 6> J;
        J.leftCols<3>() = Matrix3::Identity();
        J.col(3) = Vector3::UnitX().cross(r);
        J.col(4) = Vector3::UnitY().cross(r);
        J.col(5) = Vector3::UnitZ().cross(r);
        M += pm.m * J.transpose() * J;
    }
    return M;
}

// Total mass, centre of mass and the inertia tensor about it: sum m (|d|^2 I - d d^T), d = x - G.
Body bodyOfPoints(const std::vector<PointMass>& points, const Vector3& referencePoint, std::vector<Dof> dofs) {
    double m = 0;
    Vector3 g = Vector3::Zero();
    for (const PointMass& pm : points) {
        m += pm.m;
        g += pm.m * pm.x;
    }
    g /= m;
    Matrix3 inertia = Matrix3::Zero();
    for (const PointMass& pm : points) {
        const Vector3 d = pm.x - g;
        inertia += pm.m * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
    }
    return makeBody("points", m, inertia, g, referencePoint, std::move(dofs));
}

const std::vector<PointMass> fourPoints{{1, {1, 0, 0}}, {2, {0, 1, 1}}, {3, {-1, 2, 0.5}}, {4, {0.5, -1, -2}}};

}  // namespace

// ------------------------------------------------------------------------------------------------ section 4

TEST(AssemblyMomentum, OffsetReferencePointMatchesTheKineticEnergyOfPointMasses) {
    const Vector3 p(0.3, -0.2, 1.5);
    const Body b = bodyOfPoints(fourPoints, p, allSix);
    ASSERT_GT((b.centreOfMass - p).norm(), 1.0);  // a real offset
    const Matrix6 expected = kineticEnergyMassMatrix(fourPoints, p);
    expectNear(momentumMatrix(b), MatrixX(expected), 1e-13, "momentum matrix");
    // A mass matrix is symmetric positive definite.
    const MatrixX m = momentumMatrix(b);
    EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(m).eigenvalues().minCoeff(), 0.0);
}

TEST(AssemblyMomentum, CentreOfMassBelowTheReferencePointByHand) {
    // m = 2, I_G = diag(1, 2, 3), G one metre below the reference point: r = (0, 0, -1).
    // Pitch theta moves G by theta e_y x r = (-theta, 0, 0): surge-pitch coupling m (-1) = -2.
    // Roll phi moves G by phi e_x x r = (0, phi, 0): sway-roll coupling m (+1) = +2.
    // Roll and pitch gain m |r|^2 = 2 (parallel axes); yaw and heave are unaffected.
    const Body b = makeBody("b", 2, Vector3(1, 2, 3).asDiagonal(), Vector3(4, 5, -1), Vector3(4, 5, 0), allSix);
    const MatrixX expected = mat(6, 6, {2,  0, 0, 0, -2, 0,    // surge
                                        0,  2, 0, 2, 0,  0,    // sway
                                        0,  0, 2, 0, 0,  0,    // heave
                                        0,  2, 0, 3, 0,  0,    // roll:  1 + 2
                                        -2, 0, 0, 0, 4,  0,    // pitch: 2 + 2
                                        0,  0, 0, 0, 0,  3});  // yaw
    expectNear(momentumMatrix(b), expected, 1e-15, "momentum matrix");
}

TEST(AssemblyMomentum, AtTheCentreOfMassItIsTheSeedsMassPlusInertia) {
    Matrix3 inertia;
    inertia << 2, 0.1, 0.2, 0.1, 3, 0.3, 0.2, 0.3, 4;
    const Body b = makeBody("b", 5, inertia, Vector3(1, 2, 3), Vector3(1, 2, 3), allSix);
    MatrixX expected = MatrixX::Zero(6, 6);  // seed eq. 4.1
    expected.topLeftCorner(3, 3) = 5 * Matrix3::Identity();
    expected.bottomRightCorner(3, 3) = inertia;
    EXPECT_EQ(momentumMatrix(b), expected);
}

TEST(AssemblyMomentum, DofSubsetKeepsItsRowsAndColumnsInTheOrderGiven) {
    const Vector3 p(0.3, -0.2, 1.5);
    const std::vector<Dof> dofs{Dof::pitch, Dof::surge, Dof::heave, Dof::roll};
    const Body b = bodyOfPoints(fourPoints, p, dofs);
    const Matrix6 full = kineticEnergyMassMatrix(fourPoints, p);
    MatrixX expected(4, 4);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) expected(i, j) = full(dofIndex(dofs[i]), dofIndex(dofs[j]));
    expectNear(momentumMatrix(b), expected, 1e-13, "momentum matrix of (pitch surge heave roll)");
    // By hand from the full matrix's meaning: entry (surge, pitch) sits at (1, 0) and (0, 1).
    EXPECT_NEAR(momentumMatrix(b)(1, 0), full(0, 4), 1e-12);
}

TEST(AssemblyMomentum, CrossProductMatrix) {
    const Vector3 r(1, -2, 3), w(0.5, 4, -1);
    expectNear(MatrixX(crossProductMatrix(r) * w), MatrixX(r.cross(w)), 1e-15, "S(r) w = r x w");
}

// ------------------------------------------------------------------------------------------------ section 2.4

namespace {

// Two bodies: A (surge heave pitch) and B (yaw heave), derivative orders up to 3.
CaseModel twoBodyUserModel() {
    CaseModel m;
    m.control.frequencies = {1.0};
    m.control.directions = {30, 90};
    m.bodies.push_back(makeBody("A", 10, Vector3(1, 2, 3).asDiagonal(), Vector3::Zero(), Vector3::Zero(),
                                {Dof::surge, Dof::heave, Dof::pitch}));
    m.bodies.push_back(
        makeBody("B", 4, Vector3(5, 6, 7).asDiagonal(), Vector3(5, 0, 0), Vector3(5, 0, 0), {Dof::yaw, Dof::heave}));
    Body& a = m.bodies[0];
    Body& b = m.bodies[1];
    a.reactiveForces.push_back(
        {"kA", {{0, mat(3, 3, {1, 0, 0, 0, 2, 0, 0, 0, 3})}, {1, mat(3, 3, {0.1, 0, 0, 0, 0, 0, 0, 0, 0})}}, {}});
    a.reactiveForces.push_back({"kA2", {{0, mat(3, 3, {0, 0.5, 0, 0, 0, 0, 0, 0, 0})}}, {}});
    b.reactiveForces.push_back({"kB", {{3, mat(2, 2, {0, 0, 0, 0.25})}}, {}});
    a.crossBodyForces.push_back({"xAB1", 1, {{0, mat(3, 2, {1, 2, 3, 4, 5, 6})}}, {}});
    a.crossBodyForces.push_back(
        {"xAB2", 1, {{0, mat(3, 2, {10, 0, 0, 0, 0, 0})}, {2, mat(3, 2, {0, 0, 0, 7, 0, 0})}}, {}});
    b.crossBodyForces.push_back({"xBA", 0, {{1, mat(2, 3, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})}}, {}});
    ActiveUserForce wind{"wind", {}, MatrixXc::Zero(3, 1), {}};
    wind.values(0, 0) = Complex(1, 1);
    a.activeForces.push_back(wind);
    ActiveUserForce pump{"pump", {0.0, 2.0}, MatrixXc::Zero(2, 2), {}};
    pump.values(1, 1) = Complex(2, 0);  // heave: 0 at omega 0, 2 at omega 2
    b.activeForces.push_back(pump);
    m.maxOrder = 3;
    return m;
}

}  // namespace

TEST(AssemblyUserForces, ReactiveAndCrossBodySumsPerOrder) {
    const CaseModel m = twoBodyUserModel();
    const UserForceSums a = sumUserForces(m.bodies[0], m);
    ASSERT_EQ(a.reactive.size(), 4u);  // orders 0..3
    // Eq. 2.7: kA + kA2 per order; orders no force gives are zero.
    EXPECT_EQ(a.reactive[0], mat(3, 3, {1, 0.5, 0, 0, 2, 0, 0, 0, 3}));
    EXPECT_EQ(a.reactive[1], mat(3, 3, {0.1, 0, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(a.reactive[2], MatrixX::Zero(3, 3));
    EXPECT_EQ(a.reactive[3], MatrixX::Zero(3, 3));
    // Eq. 2.8: xAB1 + xAB2, both towards B, one 3 x 2 matrix per order.
    ASSERT_EQ(a.cross.size(), 1u);
    EXPECT_EQ(a.cross[0].linkedBody, 1u);
    ASSERT_EQ(a.cross[0].orders.size(), 4u);
    EXPECT_EQ(a.cross[0].orders[0], mat(3, 2, {11, 2, 3, 4, 5, 6}));
    EXPECT_EQ(a.cross[0].orders[1], MatrixX::Zero(3, 2));
    EXPECT_EQ(a.cross[0].orders[2], mat(3, 2, {0, 0, 0, 7, 0, 0}));

    const UserForceSums b = sumUserForces(m.bodies[1], m);
    EXPECT_EQ(b.reactive[0], MatrixX::Zero(2, 2));
    EXPECT_EQ(b.reactive[3], mat(2, 2, {0, 0, 0, 0.25}));
    ASSERT_EQ(b.cross.size(), 1u);
    EXPECT_EQ(b.cross[0].linkedBody, 0u);
    EXPECT_EQ(b.cross[0].orders[1], mat(2, 3, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
}

TEST(AssemblyUserForces, ActiveSumInterpolatesTabulatedForces) {
    // Eq. 2.6 with the tabulated pump: frequencies (0.1 0.5 1.0), heave ((1 0) (2 0.5) (3 1)),
    // plus a constant force on heave (10 -1) and one on surge (0 2).
    Body b = makeBody("b", 1, Matrix3::Zero(), Vector3::Zero(), Vector3::Zero(), {Dof::surge, Dof::heave});
    ActiveUserForce constant{"c", {}, MatrixXc::Zero(2, 1), {}};
    constant.values(0, 0) = Complex(0, 2);
    constant.values(1, 0) = Complex(10, -1);
    ActiveUserForce pump{"pump", {0.1, 0.5, 1.0}, MatrixXc::Zero(2, 3), {}};
    pump.values(1, 0) = Complex(1, 0);
    pump.values(1, 1) = Complex(2, 0.5);
    pump.values(1, 2) = Complex(3, 1);
    b.activeForces = {constant, pump};

    struct Point {
        double omega;
        Complex heavePump;
    };
    for (const Point& p : {
             Point{0.1, {1, 0}},                                                 // table points
             Point{0.5, {2, 0.5}}, Point{1.0, {3, 1}}, Point{0.3, {1.5, 0.25}},  // halfway between 0.1 and 0.5
             Point{0.2, {1.25, 0.125}},                                          // a quarter of the way
             Point{0.75, {2.5, 0.75}},                                           // halfway between 0.5 and 1.0
         }) {
        VectorXc out(2);
        sumUserActive(b, p.omega, out);
        EXPECT_NEAR(out(0).real(), 0, 1e-15) << p.omega;
        EXPECT_NEAR(out(0).imag(), 2, 1e-15) << p.omega;
        EXPECT_NEAR(out(1).real(), 10 + p.heavePump.real(), 1e-14) << p.omega;
        EXPECT_NEAR(out(1).imag(), -1 + p.heavePump.imag(), 1e-14) << p.omega;
    }
    // No active force: zero (and the output is overwritten, not accumulated).
    b.activeForces.clear();
    VectorXc out = VectorXc::Constant(2, Complex(9, 9));
    sumUserActive(b, 0.5, out);
    EXPECT_EQ(out, VectorXc::Zero(2));
}

// ------------------------------------------------------------------------------------------------ section 3

namespace {

int e(Dof d) {
    return dofIndex(d);
}

using MatrixFn = std::function<double(Dof, Dof, double)>;          // (row DOF, column DOF, omega)
using ExcitationFn = std::function<Complex(Dof, double, double)>;  // (DOF, omega, direction)

// A database whose every entry is a function of the DOF names, so that an expected value can be written for a
// body's DOFs without knowing where the database keeps them.
HydroDatabase makeDb(const std::string& name, const std::vector<Dof>& dofs, const std::vector<double>& freqs,
                     const std::vector<double>& dirs, const MatrixFn& stiffness, const MatrixFn& damping,
                     const MatrixFn& addedMass, const ExcitationFn& excitation) {
    HydroDatabase db;
    db.name = name;
    db.dofs = dofs;
    db.frequencies = freqs;
    db.directions = dirs;
    const auto n = static_cast<Eigen::Index>(dofs.size());
    db.hydrostaticStiffness.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) db.hydrostaticStiffness(i, j) = stiffness(dofs[i], dofs[j], 0);
    for (double w : freqs) {
        MatrixX b(n, n), a(n, n);
        for (Eigen::Index i = 0; i < n; ++i)
            for (Eigen::Index j = 0; j < n; ++j) {
                b(i, j) = damping(dofs[i], dofs[j], w);
                a(i, j) = addedMass(dofs[i], dofs[j], w);
            }
        db.damping.push_back(b);
        db.addedMass.push_back(a);
    }
    for (double beta : dirs) {
        MatrixXc f(n, static_cast<Eigen::Index>(freqs.size()));
        for (Eigen::Index i = 0; i < n; ++i)
            for (std::size_t k = 0; k < freqs.size(); ++k)
                f(i, static_cast<Eigen::Index>(k)) = excitation(dofs[i], freqs[k], beta);
        db.excitation.push_back(f);
    }
    return db;
}

HydroCrossBlock makeCross(const std::string& other, const HydroDatabase& owner, const std::vector<Dof>& otherDofs,
                          const MatrixFn& stiffness, const MatrixFn& damping, const MatrixFn& addedMass) {
    HydroCrossBlock c;
    c.otherName = other;
    const auto n = static_cast<Eigen::Index>(owner.dofs.size()), m = static_cast<Eigen::Index>(otherDofs.size());
    auto fill = [&](const MatrixFn& f, double w) {
        MatrixX x(n, m);
        for (Eigen::Index i = 0; i < n; ++i)
            for (Eigen::Index j = 0; j < m; ++j) x(i, j) = f(owner.dofs[i], otherDofs[j], w);
        return x;
    };
    if (stiffness) c.stiffness = fill(stiffness, 0);
    for (double w : owner.frequencies) {
        c.damping.push_back(fill(damping, w));
        c.addedMass.push_back(fill(addedMass, w));
    }
    return c;
}

std::vector<Eigen::Index> indexIn(const std::vector<Dof>& dbDofs, const std::vector<Dof>& bodyDofs) {
    std::vector<Eigen::Index> index;
    for (Dof d : bodyDofs) index.push_back(std::find(dbDofs.begin(), dbDofs.end(), d) - dbDofs.begin());
    return index;
}

// Database A: every entry linear in omega (and in the direction), so linear interpolation must reproduce it
// exactly at any frequency and direction in range.
double K0(Dof p, Dof q, double) {
    return 1000 + 10 * e(p) + e(q);
}
double B1(Dof p, Dof q, double w) {
    return w * (20 * e(p) + e(q));
}
double A2(Dof p, Dof q, double w) {
    return 3 + w * (e(p) + 100 * e(q));
}
Complex F(Dof p, double w, double beta) {
    return {1 + e(p) + 2 * w + beta / 45, w * beta / 90 - e(p)};
}

const std::vector<Dof> dbADofs{Dof::pitch, Dof::surge, Dof::heave, Dof::roll};

HydroDatabase databaseA() {
    return makeDb("dbA", dbADofs, {0.5, 1.5}, {0, 90}, K0, B1, A2, F);
}

}  // namespace

TEST(AssemblyHydro, MatricesAreInterpolatedInFrequencyAndDirectionAndPickedByDofName) {
    const HydroDatabase db = databaseA();
    const std::vector<Dof> body{Dof::heave, Dof::pitch};  // a subset, in another order than the database's
    const std::vector<Eigen::Index> index = indexIn(db.dofs, body);
    const std::vector<double> directions{30, 90, 0, 67.5};
    const std::vector<HeadingSource> dirs = directionBrackets(db, directions);
    for (double omega : {0.5, 0.625, 1.0, 1.5}) {
        HydroMatrices h;
        hydroMatrices(db, index, omega, dirs, h);
        MatrixX k(2, 2), b(2, 2), a(2, 2);
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                k(i, j) = K0(body[i], body[j], omega);
                b(i, j) = B1(body[i], body[j], omega);
                a(i, j) = A2(body[i], body[j], omega);
            }
        expectNear(h.stiffness, k, 1e-15, "stiffness");
        expectNear(h.damping, b, 1e-15, "damping");
        expectNear(h.addedMass, a, 1e-15, "added mass");
        ASSERT_EQ(h.excitation.rows(), 2);
        ASSERT_EQ(h.excitation.cols(), 4);
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 4; ++j) {
                const Complex want = F(body[i], omega, directions[j]);
                EXPECT_NEAR(h.excitation(i, j).real(), want.real(), 1e-13) << omega << " " << directions[j];
                EXPECT_NEAR(h.excitation(i, j).imag(), want.imag(), 1e-13) << omega << " " << directions[j];
            }
    }
    // By hand at omega = 1, heave (2) row, pitch (4) column: damping 1 (20 * 2 + 4) = 44; added mass
    // 3 + 1 (2 + 400) = 405; excitation of pitch at 30 degrees: (1 + 4 + 2 + 30/45, 30/90 - 4).
    HydroMatrices h;
    hydroMatrices(db, index, 1.0, dirs, h);
    EXPECT_NEAR(h.damping(0, 1), 44, 1e-12);
    EXPECT_NEAR(h.addedMass(0, 1), 405, 1e-12);
    EXPECT_NEAR(h.excitation(1, 0).real(), 7 + 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(h.excitation(1, 0).imag(), 1.0 / 3.0 - 4, 1e-12);
}

TEST(AssemblyHydro, InterpolationIsPiecewiseLinearNotAGlobalFit) {
    // Added mass 0, 10, 0 at omega 1, 2, 3: at 1.5 and 2.5 it is 5, at 2 it is 10.
    const std::vector<Dof> dofs{Dof::heave};
    const MatrixFn zero = [](Dof, Dof, double) { return 0.0; };
    const MatrixFn tent = [](Dof, Dof, double w) { return w == 2.0 ? 10.0 : 0.0; };
    const ExcitationFn exc = [](Dof, double w, double beta) {
        return Complex(w == 2.0 ? 4.0 : 0.0, beta == 90 ? -8 : 0);
    };
    const HydroDatabase db = makeDb("tent", dofs, {1, 2, 3}, {0, 90, 180}, zero, zero, tent, exc);
    const std::vector<HeadingSource> dirs = directionBrackets(db, {45, 135, 90});
    for (auto [omega, want] : std::vector<std::pair<double, double>>{{1.5, 5}, {2.5, 5}, {2, 10}, {1, 0}, {3, 0}}) {
        HydroMatrices h;
        hydroMatrices(db, {0}, omega, dirs, h);
        EXPECT_NEAR(h.addedMass(0, 0), want, 1e-14) << omega;
        EXPECT_NEAR(h.excitation(0, 0).real(), 0.4 * want, 1e-14) << omega;  // 4/10 of the tent
        EXPECT_NEAR(h.excitation(0, 0).imag(), -4, 1e-14) << omega;          // halfway from 0 to -8
        EXPECT_NEAR(h.excitation(0, 1).imag(), -4, 1e-14) << omega;          // halfway from -8 to 0
        EXPECT_NEAR(h.excitation(0, 2).imag(), -8, 1e-14) << omega;
    }
}

TEST(AssemblyHydro, CrossBodyBlocksWithAndWithoutStiffness) {
    const HydroDatabase db = databaseA();
    const std::vector<Dof> otherDofs{Dof::heave, Dof::yaw};
    const MatrixFn ck = [](Dof p, Dof q, double) { return 7 + e(p) + 3 * e(q); };
    const MatrixFn cb = [](Dof p, Dof q, double w) { return 2 + w * e(p) * e(q); };
    const MatrixFn ca = [](Dof p, Dof q, double w) { return 0.5 + w * (e(p) - e(q)); };
    const std::vector<Dof> rows{Dof::surge, Dof::heave, Dof::pitch};
    const std::vector<Dof> cols{Dof::yaw, Dof::heave};
    for (bool withStiffness : {true, false}) {
        const HydroCrossBlock block = makeCross("dbB", db, otherDofs, withStiffness ? ck : MatrixFn(), cb, ca);
        MatrixX out[3];
        hydroCross(db, block, indexIn(db.dofs, rows), indexIn(otherDofs, cols), 1.25, out);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 2; ++j) {
                EXPECT_NEAR(out[0](i, j), withStiffness ? ck(rows[i], cols[j], 0) : 0.0, 1e-14);
                EXPECT_NEAR(out[1](i, j), cb(rows[i], cols[j], 1.25), 1e-13);
                EXPECT_NEAR(out[2](i, j), ca(rows[i], cols[j], 1.25), 1e-13);
            }
        EXPECT_EQ(out[0].rows(), 3);
        EXPECT_EQ(out[0].cols(), 2);
    }
}

// ------------------------------------------------------------------------------------------------ sections 5, 6

namespace {

// Database B: one frequency (1.0), two directions.
double KB(Dof p, Dof q, double) {
    return 500 + 10 * e(p) + e(q);
}
double BB(Dof p, Dof q, double w) {
    return w * (e(p) + e(q));
}
double AB(Dof, Dof, double) {
    return 0.25;
}
Complex FB(Dof p, double w, double beta) {
    return {static_cast<double>(e(p)), w + beta / 90};
}
// Cross-body A -> B.
double CK(Dof p, Dof q, double) {
    return 7 + e(p) + 3 * e(q);
}
double CB(Dof p, Dof q, double w) {
    return 2 + w * e(p) * e(q);
}
double CA(Dof p, Dof q, double w) {
    return 0.5 + w * (e(p) - e(q));
}

CaseModel twoBodyFullModel() {
    CaseModel m = twoBodyUserModel();
    m.hydro.push_back(databaseA());
    const std::vector<Dof> dbBDofs{Dof::heave, Dof::yaw};
    m.hydro.push_back(makeDb("dbB", dbBDofs, {1.0}, {0, 90}, KB, BB, AB, FB));
    m.hydro[0].crossBody.push_back(makeCross("dbB", m.hydro[0], dbBDofs, CK, CB, CA));
    m.bodies[0].hydro = 0;
    m.bodies[0].hydroIndex = indexIn(m.hydro[0].dofs, m.bodies[0].dofs);
    m.bodies[1].hydro = 1;
    m.bodies[1].hydroIndex = indexIn(m.hydro[1].dofs, m.bodies[1].dofs);
    m.hydroLinks.push_back({0, 1, 0});
    return m;
}

}  // namespace

TEST(AssemblyGlobal, LayoutFollowsTheBodiesAndTheirDofs) {
    const CaseModel m = twoBodyFullModel();
    const GlobalAssembler g(m);
    EXPECT_EQ(g.layout().size, 5);
    EXPECT_EQ(g.layout().offset, (std::vector<Eigen::Index>{0, 3}));
    EXPECT_EQ(g.layout().labels, (std::vector<std::string>{"A:surge", "A:heave", "A:pitch", "B:yaw", "B:heave"}));
    EXPECT_EQ(g.maxOrder(), 3);
}

TEST(AssemblyGlobal, BlocksOfTwoBodiesWithCrossBodyUserAndHydroTerms) {
    const CaseModel m = twoBodyFullModel();
    const GlobalAssembler g(m);
    FrequencySystem ws = g.workspace();
    const double w = 1.0;
    g.assemble(w, ws);

    // Global rows: 0 A:surge, 1 A:heave, 2 A:pitch | 3 B:yaw, 4 B:heave. A's block starts at 0, B's at 3.
    const Dof a[3] = {Dof::surge, Dof::heave, Dof::pitch};
    const Dof b[2] = {Dof::yaw, Dof::heave};
    std::vector<MatrixX> R(4, MatrixX::Zero(5, 5));
    // Eq. 5.1, order 0: user reactive + hydrostatic on the diagonal blocks, user + hydro cross-body A -> B.
    R[0].block(0, 0, 3, 3) = mat(3, 3, {1, 0.5, 0, 0, 2, 0, 0, 0, 3});
    R[0].block(0, 3, 3, 2) = mat(3, 2, {11, 2, 3, 4, 5, 6});
    // Order 1: user damping of A, user cross-body B -> A.
    R[1].block(0, 0, 3, 3) = mat(3, 3, {0.1, 0, 0, 0, 0, 0, 0, 0, 0});
    R[1].block(3, 0, 2, 3) = mat(2, 3, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
    // Order 2, eq. 5.2-5.3: momentum matrices (G at the reference point) diag(m, m, Iyy) and diag(Izz, m),
    // and user cross-body A -> B.
    R[2].block(0, 0, 3, 3) = Vector3(10, 10, 2).asDiagonal();
    R[2].block(3, 3, 2, 2) = Eigen::Vector2d(7, 4).asDiagonal();
    R[2].block(0, 3, 3, 2) = mat(3, 2, {0, 0, 0, 7, 0, 0});
    // Order 3: user force on B heave.
    R[3](4, 4) = 0.25;
    // Hydrodynamic terms (eq. 3.2-3.5) by DOF name.
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            R[0](i, j) += K0(a[i], a[j], w);
            R[1](i, j) += B1(a[i], a[j], w);
            R[2](i, j) += A2(a[i], a[j], w);
        }
        for (int j = 0; j < 2; ++j) {
            R[0](i, 3 + j) += CK(a[i], b[j], w);
            R[1](i, 3 + j) += CB(a[i], b[j], w);
            R[2](i, 3 + j) += CA(a[i], b[j], w);
        }
    }
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            R[0](3 + i, 3 + j) += KB(b[i], b[j], w);
            R[1](3 + i, 3 + j) += BB(b[i], b[j], w);
            R[2](3 + i, 3 + j) += AB(b[i], b[j], w);
        }
    ASSERT_EQ(ws.reactive.size(), 4u);
    for (int v = 0; v < 4; ++v) expectNear(ws.reactive[v], R[v], 1e-15, "order " + std::to_string(v));

    // Spot checks by hand:
    //   order 0, A heave row, B heave column: user 4 + 7 + 2 + 3 * 2 = 19
    //   order 2, A pitch, A pitch: momentum Iyy 2 + added mass 3 + (4 + 400) = 409
    //   order 1, B heave row, A heave column: user cross-body 0.5 (no hydro block B -> A)
    EXPECT_NEAR(ws.reactive[0](1, 4), 19, 1e-12);
    EXPECT_NEAR(ws.reactive[2](2, 2), 409, 1e-12);
    EXPECT_NEAR(ws.reactive[1](4, 1), 0.5, 1e-15);
    EXPECT_EQ(ws.reactive[3](4, 4), 0.25);
    EXPECT_EQ(ws.reactive[0](3, 0), 0.0);

    // Eq. 6.1 at omega = 1: (i)^v = 1, i, -1, -i.
    const MatrixXc total = R[0].cast<Complex>() + Complex(0, 1) * R[1].cast<Complex>() - R[2].cast<Complex>() -
                           Complex(0, 1) * R[3].cast<Complex>();
    expectNearC(ws.total, total, 1e-15, "total");

    // Eq. 5.4: one column per run direction (30 and 90 degrees); user active forces on every direction.
    MatrixXc F_active(5, 2);
    const double beta[2] = {30, 90};
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 3; ++i) F_active(i, j) = F(a[i], w, beta[j]);
        F_active(0, j) += Complex(1, 1);  // wind on A surge
        for (int i = 0; i < 2; ++i) F_active(3 + i, j) = FB(b[i], w, beta[j]);
        F_active(4, j) += Complex(1, 0);  // the pump halfway between (0 0) at omega 0 and (2 0) at omega 2
    }
    expectNearC(ws.active, F_active, 1e-14, "active");
    // By hand: A surge at 30 degrees = (1 + 1i) + (1 + 0 + 2 + 2/3, 1/3 - 0).
    EXPECT_NEAR(ws.active(0, 0).real(), 4 + 2.0 / 3.0, 1e-13);
    EXPECT_NEAR(ws.active(0, 0).imag(), 1 + 1.0 / 3.0, 1e-13);

    // Assembling again into the same workspace gives the same system (nothing accumulates).
    g.assemble(w, ws);
    for (int v = 0; v < 4; ++v) expectNear(ws.reactive[v], R[v], 1e-15, "again, order " + std::to_string(v));
    expectNearC(ws.active, F_active, 1e-14, "again, active");
}

TEST(AssemblyGlobal, BodiesWithoutDatabasesGetOnlyUserTermsAndTheMass) {
    CaseModel m = twoBodyUserModel();
    const GlobalAssembler g(m);
    FrequencySystem ws = g.workspace();
    g.assemble(0.5, ws);
    EXPECT_EQ(ws.reactive[0].block(0, 3, 3, 2), mat(3, 2, {11, 2, 3, 4, 5, 6}));
    EXPECT_EQ(ws.reactive[0].block(3, 0, 2, 3), MatrixX::Zero(2, 3));
    EXPECT_EQ(ws.reactive[2].block(3, 3, 2, 2), mat(2, 2, {7, 0, 0, 4}));
    // The pump at omega 0.5: a quarter of the way from 0 to 2.
    EXPECT_NEAR(ws.active(4, 0).real(), 0.5, 1e-15);
    EXPECT_NEAR(ws.active(4, 1).real(), 0.5, 1e-15);
    EXPECT_EQ(ws.active(0, 1), Complex(1, 1));
}

TEST(AssemblySumOrders, OrdersZeroToFour) {
    // sum_v K_v (i w)^v = K0 - w^2 K2 + w^4 K4 + i (w K1 - w^3 K3); at w = 2: K0 - 4 K2 + 16 K4 + i (2 K1 - 8 K3).
    std::vector<MatrixX> k{mat(2, 2, {1, 2, 3, 4}), mat(2, 2, {5, 0, 0, 6}), mat(2, 2, {0, 1, 1, 0}),
                           mat(2, 2, {0.5, 0, 0, 0}), mat(2, 2, {0, 0, 0, 0.25})};
    MatrixXc total;
    sumDerivativeOrders(k, 2.0, total);
    // real: K0 - 4 K2 + 16 K4 = ((1, 2 - 4), (3 - 4, 4 + 4)); imaginary: 2 K1 - 8 K3 = ((10 - 4, 0), (0, 12))
    MatrixXc expected(2, 2);
    expected << Complex(1, 6), Complex(-2, 0), Complex(-1, 0), Complex(8, 12);
    expectNearC(total, expected, 1e-15, "orders 0..4 at omega 2");

    // A single scalar at each order, at omega = 3: 1 + 3i - 9 - 27i + 81 = 73 - 24i.
    std::vector<MatrixX> ones(5, MatrixX::Ones(1, 1));
    sumDerivativeOrders(ones, 3.0, total);
    EXPECT_EQ(total(0, 0), Complex(73, -24));
}

TEST(AssemblySumOrders, AtOmegaZeroOnlyOrderZeroRemains) {
    std::vector<MatrixX> k{mat(2, 2, {1, 2, 3, 4}), mat(2, 2, {5, 0, 0, 6}), mat(2, 2, {7, 7, 7, 7}),
                           mat(2, 2, {8, 8, 8, 8}), mat(2, 2, {9, 9, 9, 9})};
    MatrixXc total;
    sumDerivativeOrders(k, 0.0, total);
    EXPECT_EQ(total.real(), k[0]);
    EXPECT_EQ(total.imag(), MatrixX::Zero(2, 2));
    EXPECT_TRUE(total.allFinite());
    // Only order 0 given.
    sumDerivativeOrders({mat(1, 1, {2})}, 5.0, total);
    EXPECT_EQ(total(0, 0), Complex(2, 0));
}
