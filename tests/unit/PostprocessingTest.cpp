// postprocessing/: what is derived from the solved motions, each against a hand-computed or analytic value
// (docs/output.md): spectral moments and Rayleigh statistics, the response spectrum, point motions, the force
// of a reactive term, the energy flux and the absorbed power of a relative damper, the force balance.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.hpp"
#include "assembly/GlobalSystem.hpp"
#include "model/CaseModel.hpp"
#include "postprocessing/ForceBalance.hpp"
#include "postprocessing/Points.hpp"
#include "postprocessing/Power.hpp"
#include "postprocessing/Statistics.hpp"

namespace ofreq {
namespace {

using testsupport::TempDir;
using testsupport::writeFile;

const double pi = 3.14159265358979323846;

std::string header(const std::string& location, const std::string& object) {
    return "FoamFile { version 2.0; format ascii; class dictionary; location \"" + location + "\"; object " + object +
           "; }\n";
}

// ------------------------------------------------------------------------------------------------ statistics

TEST(PostStatistics, TrapezoidalMomentsOfAnUnsortedGrid) {
    // S = 1 at omega 2, 0, 1 (sorted: 0 1 2): m0 = 2, m1 = 1/2 + 3/2 = 2, m2 = 1/2 + 5/2 = 3, m4 = 1/2 + 17/2 = 9.
    const SpectralMoments m = spectralMoments({2, 0, 1}, {1, 1, 1});
    EXPECT_DOUBLE_EQ(m.m0, 2);
    EXPECT_DOUBLE_EQ(m.m1, 2);
    EXPECT_DOUBLE_EQ(m.m2, 3);
    EXPECT_DOUBLE_EQ(m.m4, 9);
    // S = omega on (0, 1, 3): m0 = 1/2 + (1 + 3) = 4.5; the values follow their frequencies when sorted.
    EXPECT_DOUBLE_EQ(spectralMoments({3, 0, 1}, {3, 0, 1}).m0, 4.5);
}

TEST(PostStatistics, RayleighStatisticsFromTheMoments) {
    SpectralMoments m;
    m.m0 = 4;
    m.m2 = 1;
    const ResponseStatistics s = responseStatistics(m, 100);
    EXPECT_DOUBLE_EQ(s.rms, 2);
    EXPECT_DOUBLE_EQ(s.significantAmplitude, 4);
    EXPECT_DOUBLE_EQ(s.significantDoubleAmplitude, 8);
    EXPECT_DOUBLE_EQ(s.tz, 4 * pi);  // 2 pi sqrt(4 / 1)
    EXPECT_NEAR(s.mostProbableMaximum, std::sqrt(2 * 4 * std::log(100 / (4 * pi))), 1e-14);
    EXPECT_EQ(responseStatistics(m, 0).mostProbableMaximum, 0);   // no duration
    EXPECT_EQ(responseStatistics(m, 12).mostProbableMaximum, 0);  // duration <= Tz
    m.m2 = 0;
    EXPECT_EQ(responseStatistics(m, 100).tz, 0);
}

TEST(PostStatistics, ResponseSpectrumWeighsEachDirection) {
    VectorXc x(2);
    x << Complex(1, 1), Complex(2, 0);
    // (0.25 |1+i|^2 + 0.75 |2|^2) S = (0.5 + 3) 2 = 7
    EXPECT_DOUBLE_EQ(responseSpectrum(x, {0.25, 0.75}, 2), 7);
}

// ------------------------------------------------------------------------------------------------ points

TEST(PostPoints, TranslationPlusRotationCrossLever) {
    Body b;
    b.referencePoint = Vector3(1, 0, 0);
    b.dofs = {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
    BodyPoint p;
    p.position = Vector3(1, 2, 3);  // lever d = (0, 2, 3)
    MatrixXc x(6, 1);
    x << Complex(1, 0), Complex(0, 1), Complex(2, 0), Complex(0.1, 0), Complex(0, 0.2), Complex(0.3, 0);
    // theta x d = (ty dz - tz dy, tz dx - tx dz, tx dy - ty dx) = (0.6i - 0.6, -0.3, 0.2)
    const MatrixXc r = pointResponse(p, b, x);
    ASSERT_EQ(r.rows(), 3);
    EXPECT_NEAR(std::abs(r(0, 0) - Complex(1 - 0.6, 0.6)), 0, 1e-15);
    EXPECT_NEAR(std::abs(r(1, 0) - Complex(-0.3, 1)), 0, 1e-15);
    EXPECT_NEAR(std::abs(r(2, 0) - Complex(2.2, 0)), 0, 1e-15);
}

TEST(PostPoints, ADofTheBodyDoesNotHaveContributesNothing) {
    Body b;
    b.referencePoint = Vector3(0, 0, 0);
    b.dofs = {Dof::heave, Dof::pitch};  // pitch theta_y = 0.5 at lever (2, 0, 0): z = -0.5 * 2
    BodyPoint p;
    p.position = Vector3(2, 0, 0);
    MatrixXc x(2, 2);
    x << Complex(1, 0), Complex(0, 0), Complex(0.5, 0), Complex(0, 1);
    const MatrixXc r = pointResponse(p, b, x);
    EXPECT_NEAR(std::abs(r(0, 0)), 0, 1e-15);
    EXPECT_NEAR(std::abs(r(2, 0) - Complex(1 - 1, 0)), 0, 1e-15);
    EXPECT_NEAR(std::abs(r(2, 1) - Complex(0, -2)), 0, 1e-15);
}

// ------------------------------------------------------------------------------------------------ forces, power

TEST(PostForces, ReactiveForceIsMinusTheSumOverOrders) {
    // -(K0 + i omega K1 + (i omega)^2 K2) x with scalars 3, 2, 5 at omega 2: -(3 + 4i - 20) x = (17 - 4i) x
    const std::vector<OrderMatrix> orders = {
        {0, MatrixX::Constant(1, 1, 3)}, {1, MatrixX::Constant(1, 1, 2)}, {2, MatrixX::Constant(1, 1, 5)}};
    const MatrixXc x = MatrixXc::Constant(1, 1, Complex(0, 1));
    const MatrixXc f = reactiveForce(orders, 2, x);
    EXPECT_NEAR(std::abs(f(0, 0) - Complex(17, -4) * Complex(0, 1)), 0, 1e-13);
}

TEST(PostPower, EnergyFluxOfADeepWaterRegularWave) {
    PowerSettings s;
    s.rho = 1000;
    s.g = 10;
    EXPECT_DOUBLE_EQ(energyFlux(s, 2), 1000 * 100 / 8.0);  // rho g^2 / (4 omega)
}

// Two heave-only bodies joined by a relative damper c: the reactive `pto` on each and the crossBody `ptoCross`
// (-c) on each, linked to the other. docs/output.md: P = 1/2 c omega^2 |X1 - X2|^2.
struct DamperCase {
    TempDir dir;
    CaseModel model;
    DamperCase() {
        writeFile(dir / "system/controlDict",
                  header("system", "controlDict") + "application oFreq; frequencies (1); outputs (motion power);\n");
        const std::string body = "mass 1; centreOfMass (0 0 0); dofs (heave); forces (pto);";
        writeFile(dir / "constant/bodies", header("constant", "bodies") + "a { " + body +
                                               " crossBodyForces { ptoCross b; } }\nb { " + body +
                                               " referencePoint (0 0 0); crossBodyForces { ptoCross a; } }\n");
        writeFile(dir / "constant/forces", header("constant", "forces") +
                                               "pto { type reactive; damping { heave { heave 40; } } }\n" +
                                               "ptoCross { type crossBody; damping { heave { heave -40; } } }\n");
        writeFile(dir / "constant/power", header("constant", "power") + "damper { forces (pto ptoCross); }\n");
        model = readCase(dir.path());
    }
};

TEST(PostPower, RelativeDamperAbsorbsHalfCOmegaSquaredTimesTheRelativeMotionSquared) {
    DamperCase c;
    Log log;
    const PowerSettings s = readPower(c.dir.path(), c.model, log);
    ASSERT_EQ(s.absorbers.size(), 1u);
    EXPECT_EQ(s.rho, 1025);  // the defaults, logged
    EXPECT_EQ(s.g, 9.81);
    EXPECT_EQ(log.notes().size(), 2u);
    const GlobalLayout layout = globalLayout(c.model);
    MatrixXc x(2, 2);  // two directions
    x << Complex(1, 2), Complex(0.5, 0), Complex(-1, 0.5), Complex(0.5, 0);
    const double omega = 1.5;
    const VectorX p = absorbedPower(c.model, layout, s.absorbers[0], omega, x);
    ASSERT_EQ(p.size(), 2);
    EXPECT_NEAR(p(0), 0.5 * 40 * omega * omega * std::norm(Complex(2, 1.5)), 1e-12);
    EXPECT_NEAR(p(1), 0, 1e-12);  // the bodies move together: nothing absorbed
}

TEST(PostForces, TheCategoriesOfTheForceBalanceHoldTheirTerms) {
    DamperCase c;
    const GlobalLayout layout = globalLayout(c.model);
    MatrixXc x(2, 1);
    x << Complex(1, 2), Complex(-1, 0.5);
    const double omega = 1.5;
    const BodyForces f = bodyForces(c.model, layout, 0, omega, x);
    ASSERT_EQ(f.userReactive.size(), 1u);
    ASSERT_EQ(f.crossBody.size(), 1u);
    // pto: -i omega 40 X_a; ptoCross: +i omega 40 X_b; inertial: omega^2 m X_a
    EXPECT_NEAR(std::abs(f.userReactive[0].value(0, 0) - Complex(0, -omega * 40) * x(0, 0)), 0, 1e-12);
    EXPECT_EQ(f.crossBody[0].linkedBody, "b");
    EXPECT_NEAR(std::abs(f.crossBody[0].value(0, 0) - Complex(0, omega * 40) * x(1, 0)), 0, 1e-12);
    EXPECT_NEAR(std::abs(f.inertial(0, 0) - omega * omega * x(0, 0)), 0, 1e-12);
    // these x do not solve the equation of motion, so the sum is the residual of the terms above
    EXPECT_NEAR(std::abs(f.sum(0, 0) - (f.userReactive[0].value(0, 0) + f.crossBody[0].value(0, 0) + f.inertial(0, 0))),
                0, 1e-12);
}

}  // namespace
}  // namespace ofreq
