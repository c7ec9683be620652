// Unit tests of the solver (seed section 7, eq. 7.3 without the inverse): known systems, badly scaled rows,
// singular systems, several right-hand sides; and one end-to-end check of the singleBody tutorial's known answer.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "TestSupport.hpp"
#include "assembly/GlobalSystem.hpp"
#include "model/CaseModel.hpp"
#include "solver/Solver.hpp"

using namespace ofreq;
using testsupport::thrown;

namespace {

const Complex I(0, 1);

std::vector<std::string> labels(std::initializer_list<const char*> names) {
    return {names.begin(), names.end()};
}

void expectComplexNear(Complex actual, Complex expected, double tol, const std::string& what) {
    EXPECT_NEAR(actual.real(), expected.real(), tol) << what;
    EXPECT_NEAR(actual.imag(), expected.imag(), tol) << what;
}

}  // namespace

TEST(SolverKnown, TwoByTwoComplexSystemByCramersRule) {
    // A = ((2, i), (1, 3)), det A = 6 - i, 1 / det = (6 + i) / 37.
    // b1 = (1, 0): x = (3, -1) / det = ((18 + 3i) / 37, -(6 + i) / 37)
    // b2 = (0, 1): x = (-i, 2) / det = ((1 - 6i) / 37, (12 + 2i) / 37)
    MatrixXc a(2, 2);
    a << 2, I, 1, 3;
    MatrixXc b(2, 2);
    b << 1, 0, 0, 1;
    const Solution s = solveEquationOfMotion(a, b, labels({"b:surge", "b:heave"}), 0.5);
    ASSERT_EQ(s.x.rows(), 2);
    ASSERT_EQ(s.x.cols(), 2);
    expectComplexNear(s.x(0, 0), Complex(18, 3) / 37.0, 1e-15, "x1 of b1");
    expectComplexNear(s.x(1, 0), Complex(-6, -1) / 37.0, 1e-15, "x2 of b1");
    expectComplexNear(s.x(0, 1), Complex(1, -6) / 37.0, 1e-15, "x1 of b2");
    expectComplexNear(s.x(1, 1), Complex(12, 2) / 37.0, 1e-15, "x2 of b2");
    EXPECT_GT(s.rcond, 0.1);
    EXPECT_LE(s.rcond, 1.0);
}

TEST(SolverKnown, ThreeByThreeRealSystem) {
    // A x = b with x = (1, 2, 3): b = (4 - 4 + 3, -2 + 8 - 6, 1 - 4 + 12) = (3, 0, 9).
    MatrixXc a(3, 3);
    a << 4, -2, 1, -2, 4, -2, 1, -2, 4;
    MatrixXc b(3, 1);
    b << 3, 0, 9;
    const Solution s = solveEquationOfMotion(a, b, labels({"a", "b", "c"}), 1.0);
    for (int i = 0; i < 3; ++i) expectComplexNear(s.x(i, 0), Complex(i + 1, 0), 1e-14, "x" + std::to_string(i));
}

TEST(SolverKnown, ManyRightHandSidesEachSolveTheirOwnSystem) {
    // Six equations, five directions: each column must satisfy A x = b (residual checked here, not by the solver).
    MatrixXc a(6, 6), b(6, 5);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) a(i, j) = Complex((i == j ? 10.0 : 0.0) + 0.3 * (i - j), 0.1 * (i + 2 * j) - 0.4);
    for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 5; ++k) b(i, k) = Complex(i - k, (i + 1) * (k + 1) * 0.01);
    const Solution s = solveEquationOfMotion(a, b, labels({"1", "2", "3", "4", "5", "6"}), 2.0);
    ASSERT_EQ(s.x.cols(), 5);
    for (int k = 0; k < 5; ++k) {
        const VectorXc r = a * s.x.col(k) - b.col(k);
        EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-13) << "direction " << k;
        // Solving that column on its own gives the same answer.
        const Solution one = solveEquationOfMotion(a, b.col(k), labels({"1", "2", "3", "4", "5", "6"}), 2.0);
        EXPECT_LT((one.x.col(0) - s.x.col(k)).cwiseAbs().maxCoeff(), 1e-14) << "direction " << k;
    }
    // Linearity: the solution of b1 + 2 b2 is x1 + 2 x2.
    const MatrixXc combined = b.col(1) + 2.0 * b.col(2);
    const Solution sum = solveEquationOfMotion(a, combined, labels({"1", "2", "3", "4", "5", "6"}), 2.0);
    EXPECT_LT((sum.x.col(0) - (s.x.col(1) + 2.0 * s.x.col(2))).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(SolverScaling, MixedUnitsStillSolveAccurately) {
    // A = D1 B D2 with the well-conditioned B = ((2, 1, 0), (1, 3, 1), (0, 1, 4)), row scales D1 = (1e9, 1, 1e-7)
    // (N beside N m beside a tiny unit) and column scales D2 = (1, 1e-5, 1e4). With y = (1, -1, 2):
    // B y = (1, 0, 7), so b = D1 B y = (1e9, 0, 7e-7) and x = D2^-1 y = (1, -1e5, 2e-4).
    MatrixXc a(3, 3);
    const double d1[3] = {1e9, 1, 1e-7}, d2[3] = {1, 1e-5, 1e4};
    const double bm[3][3] = {{2, 1, 0}, {1, 3, 1}, {0, 1, 4}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a(i, j) = d1[i] * bm[i][j] * d2[j];
    MatrixXc b(3, 1);
    b << 1e9, 0, 7e-7;
    // Unscaled, this matrix would look singular (reciprocal condition number below 1e-14).
    ASSERT_LT(Eigen::PartialPivLU<MatrixXc>(a).rcond(), 1e-14);

    const Solution s = solveEquationOfMotion(a, b, labels({"f:surge", "f:pitch", "f:heave"}), 0.7);
    const double x[3] = {1, -1e5, 2e-4};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.x(i, 0).real(), x[i], 1e-13 * std::abs(x[i])) << i;
        EXPECT_NEAR(s.x(i, 0).imag(), 0, 1e-13 * std::abs(x[i])) << i;
    }
    // After scaling rows and columns the mixed units no longer count: no warning (rcond >= 1e-8). (One pass of
    // row-then-column scaling does not recover B exactly, so only the warning level is asserted.)
    EXPECT_GT(s.rcond, 1e-8);
}

TEST(SolverSingular, AllZeroRowsAreNamedWithTheFrequency) {
    // The heave equation has no coefficient at all (nor does any equation depend on heave).
    MatrixXc a = MatrixXc::Zero(3, 3);
    a(0, 0) = 1;
    a(2, 2) = 2;
    a(0, 2) = 0.5;
    const MatrixXc b = MatrixXc::Ones(3, 2);
    const SolveError e = thrown<SolveError>([&] {
        solveEquationOfMotion(a, b, labels({"float:surge", "float:heave", "float:pitch"}), 0.5);
    });
    EXPECT_CONTAINS(e.what(), "0.5 rad/s");
    EXPECT_CONTAINS(e.what(), "singular");
    EXPECT_CONTAINS(e.what(), "float:heave");
    EXPECT_EQ(std::string(e.what()).find("float:surge"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("float:pitch"), std::string::npos) << e.what();
}

TEST(SolverSingular, ZeroColumnIsNamed) {
    // Both equations have coefficients, but no equation depends on the second motion.
    MatrixXc a(2, 2);
    a << 1, 0, 3, 0;
    const SolveError e = thrown<SolveError>([&] {
        solveEquationOfMotion(a, MatrixXc::Ones(2, 1), labels({"buoy:heave", "buoy:yaw"}), 1.25);
    });
    EXPECT_CONTAINS(e.what(), "1.25 rad/s");
    EXPECT_CONTAINS(e.what(), "buoy:yaw");
}

TEST(SolverSingular, RankDeficientWithoutZeroRowsIsAnError) {
    // Rows (1, 2) and (2, 4): singular although no row is zero.
    MatrixXc a(2, 2);
    a << 1, 2, 2, 4;
    const SolveError e = thrown<SolveError>([&] {
        solveEquationOfMotion(a, MatrixXc::Ones(2, 1), labels({"a:surge", "b:surge"}), 3);
    });
    EXPECT_CONTAINS(e.what(), "3 rad/s");
    EXPECT_CONTAINS(e.what(), "singular");
    EXPECT_CONTAINS(e.what(), "reciprocal condition number");
}

TEST(SolverSingular, IllConditionedButSolvableReturnsItsConditionNumber) {
    // ((1, 1), (1, 1 + 1e-10)) x = (2, 2 + 1e-10) has x = (1, 1); its condition number is about 4e10, between the
    // warning level (rcond 1e-8) and the error level (1e-14).
    MatrixXc a(2, 2);
    a << 1, 1, 1, 1 + 1e-10;
    MatrixXc b(2, 1);
    b << 2, 2 + 1e-10;
    const Solution s = solveEquationOfMotion(a, b, labels({"a", "b"}), 0.1);
    EXPECT_LT(s.rcond, 1e-8);
    EXPECT_GT(s.rcond, 1e-14);
    expectComplexNear(s.x(0, 0), 1, 1e-4, "x1");
    expectComplexNear(s.x(1, 0), 1, 1e-4, "x2");
    // The limits are parameters: with a stricter one the same system is an error.
    SolverLimits strict;
    strict.singular = 1e-9;
    EXPECT_THROW(solveEquationOfMotion(a, b, labels({"a", "b"}), 0.1, strict), SolveError);
}

TEST(SolverErrors, NonFiniteCoefficientsAndWrongShapes) {
    MatrixXc a = MatrixXc::Identity(2, 2);
    a(1, 0) = Complex(std::numeric_limits<double>::quiet_NaN(), 0);
    const SolveError nan = thrown<SolveError>([&] {
        solveEquationOfMotion(a, MatrixXc::Ones(2, 1), labels({"a", "b"}), 0.2);
    });
    EXPECT_CONTAINS(nan.what(), "non-finite");
    MatrixXc f = MatrixXc::Ones(2, 1);
    f(0, 0) = Complex(0, std::numeric_limits<double>::infinity());
    EXPECT_THROW(solveEquationOfMotion(MatrixXc::Identity(2, 2), f, labels({"a", "b"}), 0.2), SolveError);
    EXPECT_THROW(solveEquationOfMotion(MatrixXc::Identity(2, 3), MatrixXc::Ones(2, 1), labels({"a", "b"}), 0.2),
                 std::invalid_argument);
    EXPECT_THROW(solveEquationOfMotion(MatrixXc::Identity(2, 2), MatrixXc::Ones(3, 1), labels({"a", "b"}), 0.2),
                 std::invalid_argument);
    EXPECT_THROW(solveEquationOfMotion(MatrixXc::Identity(2, 2), MatrixXc::Ones(2, 1), labels({"a"}), 0.2),
                 std::invalid_argument);
}

// ------------------------------------------------------------------------------------------------ end to end

TEST(SolverEndToEnd, SingleBodyTutorialKnownAnswer) {
    // Issue 2: mass 5, inertia diag(2, 3, 4), stiffness diag(2 .. 7), active force (2i, 1, i, i, 1, 5i). Each DOF
    // is uncoupled: X = F / (K - M w^2), with M = (5, 5, 5, 2, 3, 4). At w = 1:
    //   X = (2i/-3, 1/-2, i/-1, i/3, 1/3, 5i/3) = (-2/3 i, -1/2, -i, 1/3 i, 1/3, 5/3 i)   (the answer)
    // At w = 2: X = (2i/-18, 1/-17, i/-16, i/-3, 1/-6, 5i/-9).
    testsupport::TempDir dir;
    testsupport::writeFile(dir / "system/controlDict", "frequencies (1 2);\n");
    testsupport::writeFile(dir / "constant/bodies",
                           "cube { mass 5; inertia (2 0 0 3 0 4); centreOfMass (0 0 0); forces (spring wave); }\n");
    testsupport::writeFile(dir / "constant/forces",
                           "spring { type reactive; order0 ((2 0 0 0 0 0) (0 3 0 0 0 0) (0 0 4 0 0 0)"
                           " (0 0 0 5 0 0) (0 0 0 0 6 0) (0 0 0 0 0 7)); }\n"
                           "wave { type active; values { surge (0 2); sway (1 0); heave (0 1); roll (0 1);"
                           " pitch (1 0); yaw (0 5); } }\n");
    const CaseModel model = readCase(dir.path());
    const GlobalAssembler g(model);
    FrequencySystem ws = g.workspace();

    g.assemble(1.0, ws);
    const Solution s1 = solveEquationOfMotion(ws.total, ws.active, g.layout().labels, 1.0);
    const Complex x1[6] = {-2.0 / 3.0 * I, -0.5, -I, 1.0 / 3.0 * I, 1.0 / 3.0, 5.0 / 3.0 * I};
    for (int i = 0; i < 6; ++i) expectComplexNear(s1.x(i, 0), x1[i], 1e-15, "w = 1, DOF " + std::to_string(i));

    g.assemble(2.0, ws);
    const Solution s2 = solveEquationOfMotion(ws.total, ws.active, g.layout().labels, 2.0);
    const Complex x2[6] = {-I / 9.0, -1.0 / 17.0, -I / 16.0, -I / 3.0, -1.0 / 6.0, -5.0 / 9.0 * I};
    for (int i = 0; i < 6; ++i) expectComplexNear(s2.x(i, 0), x2[i], 1e-15, "w = 2, DOF " + std::to_string(i));
}

TEST(SolverBackwardError, IsRoundOffForASoundSolveAndSeesAPerturbedAnswer) {
    // The backward error |A x - b| / (|A| |x| + |b|) of the returned solution is at round-off level, and the
    // same formula applied to a solution perturbed by 1e-6 gives about 1e-6: so the number the log shows can
    // tell a sound solve from a bad one.
    MatrixXc a(3, 3);
    a << 4, I, 0, -I, 3, 1, 0, 1, 2;
    MatrixXc b(3, 2);
    b << 1, 0, 0, I, 2, 1;
    const Solution s = solveEquationOfMotion(a, b, labels({"b:surge", "b:sway", "b:heave"}), 1.0);
    EXPECT_LT(s.backwardError, 1e-15);
    const MatrixXc bad = s.x * (1.0 + 1e-6);
    const double normA = a.cwiseAbs().rowwise().sum().maxCoeff();
    const double r = (a * bad.col(0) - b.col(0)).cwiseAbs().maxCoeff() /
                     (normA * bad.col(0).cwiseAbs().maxCoeff() + b.col(0).cwiseAbs().maxCoeff());
    EXPECT_GT(r, 1e-8);
}

// ------------------------------------------------------------------------------- componentwise condition

TEST(SolverCondition, EstimatorMatchesTheExplicitInverseOnASmallSystem) {
    // || |A^-1| g ||_inf by the estimator (a few solves) against the explicit inverse (for the test only): the
    // estimate is a lower bound, and on a small matrix it is attained.
    MatrixXc a(4, 4);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            a(i, j) = Complex(std::cos(1.0 + 3 * i + j), std::sin(2.0 * i - j)) + (i == j ? 2.0 : 0.0);
    VectorX g(4);
    g << 1, 0.5, 3, 0.25;
    const Eigen::PartialPivLU<MatrixXc> lu(a);
    Eigen::Index row = -1;
    VectorX rows;
    const double est = estimateAbsInverseTimes(lu, VectorX::Ones(4), VectorX::Ones(4), g, row, rows);
    const VectorX exact = a.inverse().cwiseAbs() * g;
    Eigen::Index worst = 0;
    EXPECT_NEAR(est, exact.maxCoeff(&worst), 1e-12 * exact.maxCoeff());
    EXPECT_EQ(row, worst);
    for (int i = 0; i < 4; ++i) EXPECT_LE(rows(i), exact(i) * (1 + 1e-12)) << i;
}

TEST(SolverCondition, CancellingTermsAreSeenThroughEquilibration) {
    // One DOF, stiffness 4 against -omega^2 m = -4 (1 - 1e-10): the sum is 4e-10, each term 4. Equilibration
    // makes the 1 x 1 matrix perfect (rcond 1), the componentwise condition is |A^-1| E = 8 / 4e-10 = 2e10.
    MatrixXc a(1, 1);
    a << Complex(4e-10, 0);
    MatrixX e(1, 1);
    e << 8.0;
    const Solution s = solveEquationOfMotion(a, e, MatrixXc::Ones(1, 1), labels({"buoy:heave"}), 0.9);
    EXPECT_NEAR(s.rcond, 1.0, 1e-15);
    EXPECT_NEAR(s.condition, 2e10, 1e-6 * 2e10);
    ASSERT_EQ(s.sensitiveDofs.size(), 1u);
    EXPECT_EQ(s.sensitiveDofs[0], "buoy:heave");
    // Past the error limit it is an error naming the DOF (here the limit is lowered to 1e9).
    SolverLimits strict;
    strict.conditionError = 1e9;
    const SolveError err = thrown<SolveError>(
        [&] { solveEquationOfMotion(a, e, MatrixXc::Ones(1, 1), labels({"buoy:heave"}), 0.9, strict); });
    EXPECT_CONTAINS(err.what(), "buoy:heave");
    EXPECT_CONTAINS(err.what(), "0.9 rad/s");
}

TEST(SolverCondition, DominantDofsAreTheResonantOnes) {
    // Three uncoupled DOFs; only pitch sits near its resonance (sum 1e-9 of terms of size 2 each).
    MatrixXc a = MatrixXc::Zero(3, 3);
    a(0, 0) = 3;
    a(1, 1) = 1e-9;
    a(2, 2) = Complex(0, 5);
    MatrixX e = MatrixX::Zero(3, 3);
    e(0, 0) = 3;
    e(1, 1) = 2;
    e(2, 2) = 5;
    const Solution s = solveEquationOfMotion(a, e, MatrixXc::Ones(3, 1), labels({"f:surge", "f:pitch", "f:yaw"}), 1.5);
    ASSERT_FALSE(s.sensitiveDofs.empty());
    EXPECT_EQ(s.sensitiveDofs[0], "f:pitch");
    EXPECT_EQ(s.sensitiveDofs.size(), 1u);
    EXPECT_NEAR(s.condition, 2e9, 1e-6 * 2e9);
}

TEST(SolverSingular, AZeroPivotNeverPrintsNan) {
    // Rows (1, 1) twice: the second pivot is exactly zero, where Eigen's estimate is 0/0.
    MatrixXc a(2, 2);
    a << 1, 1, 1, 1;
    const SolveError e = thrown<SolveError>([&] {
        solveEquationOfMotion(a, MatrixXc::Ones(2, 1), labels({"a:heave", "b:heave"}), 0);
    });
    EXPECT_EQ(std::string(e.what()).find("nan"), std::string::npos) << e.what();
    EXPECT_CONTAINS(e.what(), "singular");
}

TEST(SolverSingular, TermsThatCancelExactlyAreNamedAsSuch) {
    // The heave row sums to exactly zero although its terms do not vanish: a resonance, not a missing force.
    MatrixXc a = MatrixXc::Identity(2, 2);
    a(1, 1) = 0;
    MatrixX e = MatrixX::Identity(2, 2);
    e(1, 1) = 8;
    const SolveError err = thrown<SolveError>([&] {
        solveEquationOfMotion(a, e, MatrixXc::Ones(2, 1), labels({"b:surge", "b:heave"}), 2);
    });
    EXPECT_CONTAINS(err.what(), "b:heave");
    EXPECT_CONTAINS(err.what(), "cancel");
}

TEST(SolverBackwardError, IsTheProgramsOwnValueAboveZeroAndCloseToAnAccurateOne) {
    // x = A^-1 b has no exact binary representation (det A = 137 - 6i), so the computed x leaves a residual. The
    // program's value must be above zero and within a factor 3 of the same formula evaluated in long double (whose
    // own rounding is 2048 times smaller), on the very x the program returned.
    MatrixXc a(3, 3);
    a << 7, Complex(1, 2), 0, -3, 5, Complex(0, 1), 1, 2, 4;
    MatrixXc b(3, 1);
    b << Complex(1, 0), Complex(0, 1), Complex(-2, 3);
    const Solution s = solveEquationOfMotion(a, b, labels({"b:surge", "b:sway", "b:heave"}), 1.0);
    using C = std::complex<long double>;
    long double r = 0, normA = 0, normX = 0, normB = 0;
    for (int i = 0; i < 3; ++i) {
        C sum = -C(b(i, 0).real(), b(i, 0).imag());
        long double row = 0;
        for (int j = 0; j < 3; ++j) {
            sum += C(a(i, j).real(), a(i, j).imag()) * C(s.x(j, 0).real(), s.x(j, 0).imag());
            row += std::abs(C(a(i, j).real(), a(i, j).imag()));
        }
        r = std::max(r, std::abs(sum));
        normA = std::max(normA, row);
        normX = std::max(normX, std::abs(C(s.x(i, 0).real(), s.x(i, 0).imag())));
        normB = std::max(normB, std::abs(C(b(i, 0).real(), b(i, 0).imag())));
    }
    const double accurate = static_cast<double>(r / (normA * normX + normB));
    ASSERT_GT(accurate, 0.0);
    EXPECT_GT(s.backwardError, 0.0);
    EXPECT_GT(s.backwardError, accurate / 3) << accurate;
    EXPECT_LT(s.backwardError, accurate * 3) << accurate;
}

// The log's warnings quote the limits they were judged by (issue 8: no literal that can drift from SolverLimits).
TEST(SolverWarnings, QuoteTheLimitsInUse) {
    Solution s;
    s.rcond = 2.5e-9;
    s.condition = 3e9;
    s.sensitiveDofs = {"float:heave", "float:pitch"};
    const std::vector<std::string> byDefault = conditionWarnings(s, 0.5);
    ASSERT_EQ(byDefault.size(), 2u);
    EXPECT_EQ(byDefault[0],
              "warning: the equation of motion at omega = 0.5 rad/s is ill-conditioned (rcond 2.500e-09 "
              "< 1e-8): its motions may carry large round-off");
    EXPECT_EQ(byDefault[1],
              "warning: the motions at omega = 0.5 rad/s are sensitive to the coefficients (componentwise "
              "condition 3.000e+09 > 1e8), from the DOFs float:heave float:pitch: a resonance with "
              "little damping?");
    SolverLimits strict;
    strict.warn = 1e-6;
    strict.conditionWarn = 2.5e3;
    const std::vector<std::string> w = conditionWarnings(s, 0.5, strict);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[0].find("(rcond 2.500e-09 < 1e-6)"), std::string::npos) << w[0];
    EXPECT_NE(w[1].find("(componentwise condition 3.000e+09 > 2500)"), std::string::npos) << w[1];
    SolverLimits lax;
    lax.warn = 1e-12;
    lax.conditionWarn = 1e12;
    EXPECT_TRUE(conditionWarnings(s, 0.5, lax).empty());
}
