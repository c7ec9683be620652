#include "importers/wamit/MassProperties.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

#include "core/CrossProduct.hpp"
#include "core/NumberFormat.hpp"
#include "importers/ImportText.hpp"

namespace ofreq::import::wamit {

namespace {

std::string num(double x) {
    return formatNumber(x, 6);
}
std::string vec(const Vector3& v) {
    return import::pointText(v, 6);
}
std::string entry(const char* m, int i, int j) {
    return std::string(m) + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

// Blocks coupling two bodies cannot be written as reactive forces: refuse them, naming the first entry.
void refuseCrossBlocks(const import::TextFile& f, const ForceControl::Matrix& m, const char* name, int nb) {
    if (m.value.size() == 0) return;
    for (int i = 0; i < 6 * nb; ++i)
        for (int j = 0; j < 6 * nb; ++j)
            if (i / 6 != j / 6 && m.value(i, j) != 0)
                f.fail(m.rowLines[static_cast<std::size_t>(i)],
                       "found " + entry(name, i, j) + " = " + num(m.value(i, j)) + ", coupling body " +
                           std::to_string(i / 6 + 1) + " to body " + std::to_string(j / 6 + 1) +
                           ", expected 0: external terms between bodies would be crossBody forces, which this "
                           "importer does not write (write them in constant/forces by hand)");
}

// An inertia tensor a hair below positive semi-definite (a mass matrix with zero radii of gyration and a
// centre of gravity 1e-6 m off the origin gives I_G = -m |r|^2 ~ -1e-6 kg m^2) is rounded to the nearest
// positive semi-definite one, its tiny entries set to zero: oFreq refuses a negative inertia. Larger
// negative eigenvalues are left for the caller's check. Returns whether it changed anything.
bool roundToSemiDefinite(Matrix3& inertia, double scale) {
    const Eigen::SelfAdjointEigenSolver<Matrix3> es(inertia);
    const double lowest = es.eigenvalues().minCoeff();
    if (lowest >= 0 && inertia.diagonal().minCoeff() >= 0) return false;
    if (lowest < -1e-9 * scale) return false;
    Matrix3 r = es.eigenvectors() * es.eigenvalues().cwiseMax(0).asDiagonal() * es.eigenvectors().transpose();
    r = r.unaryExpr([&](double x) { return std::abs(x) <= 1e-12 * scale ? 0.0 : x; });
    r = (0.5 * (r + r.transpose())).eval();
    inertia = r;
    return true;
}

}  // namespace

Matrix6 rigidBodyMassMatrix(double mass, const Vector3& r, const Matrix3& inertiaAboutCentre) {
    const Matrix3 s = crossProductMatrix(r);
    Matrix6 m;
    m << mass * Matrix3::Identity(), -mass * s, mass * s, inertiaAboutCentre - mass * s * s;
    return m;
}

namespace {

// Body b's block of the Force Control File, with what its messages and comments name.
struct BodyBlock {
    const import::TextFile& f;
    const ForceControl& frc;
    int b;
    std::string name;
    Vector3 ref;  // the XBODY origin, the referencePoint
    Matrix6 m;    // its block of EXMASS
    Vector3 cg;   // XCG YCG ZCG, global
    std::string where;
    std::size_t row(int k) const {
        return frc.mass.rowLines[6 * static_cast<std::size_t>(b) + static_cast<std::size_t>(k)];
    }
};

// The warning for a mass matrix that is not a rigid body's: its first four entries that differ from the rigid part.
std::string residualWarning(const BodyBlock& k, const Matrix6& residual) {
    std::string differs;
    int shown = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            if (residual(i, j) != 0 && std::abs(residual(i, j)) > 1e-9 * k.m.cwiseAbs().maxCoeff() && shown < 4) {
                differs += (shown++ ? ", " : "") + entry("M", i, j) + " = " + num(k.m(i, j)) +
                           " (rigid body: " + num(k.m(i, j) - residual(i, j)) + ")";
            }
    return k.where + ": " + k.frc.massName + " of " + k.name + " is not a rigid body's mass matrix: " + differs +
           " for the centre of gravity " + vec(k.cg) + " (XCG YCG ZCG, line " + std::to_string(k.frc.cgLine + 1) +
           "); constant/bodies has the rigid-body part and the difference is the reactive force " + k.name +
           "MassResidual (order 2), so that oFreq solves with WAMIT's matrix exactly";
}

// Not of rigid-body form: WAMIT's matrix kept exactly as the rigid part (m = M11, the centre of gravity, the
// inertia of the rotational block about it) plus a residual.
Matrix6 rigidPartAndResidual(const BodyBlock& k, import::ImportedBody& body) {
    const double mass = k.m(0, 0);
    if (!(mass > 0))
        k.f.fail(k.row(0), "found " + entry(k.frc.massName.c_str(), 6 * k.b, 6 * k.b) + " = " + num(mass) +
                               ", expected a positive mass");
    const Vector3 r = k.frc.cg[static_cast<std::size_t>(k.b)];
    const Matrix3 s = crossProductMatrix(r);
    Matrix3 inertia = k.m.bottomRightCorner<3, 3>() + mass * s * s;
    inertia = (0.5 * (inertia + inertia.transpose())).eval();
    const double scale = std::max(1.0, k.m.cwiseAbs().maxCoeff());
    roundToSemiDefinite(inertia, scale);
    if (Eigen::SelfAdjointEigenSolver<Matrix3>(inertia).eigenvalues().minCoeff() < -1e-9 * scale)
        k.f.fail(k.row(3), "found a rotational block of " + k.frc.massName + " of " + k.name +
                               " whose inertia about the centre of mass " + vec(k.cg) +
                               " is not positive semi-definite, expected a physical body");
    body.mass = mass;
    body.centreOfMass = k.cg;
    body.referencePoint = k.ref;
    body.inertia = inertia;
    return k.m - rigidBodyMassMatrix(mass, r, inertia);
}

// The body from its block: rigid-body form where it has it (a warning where its centre of mass is not the
// centre of gravity WAMIT used), otherwise rigidPartAndResidual. Returns the residual (zero for a rigid body).
Matrix6 bodyFromMassMatrix(const BodyBlock& k, import::ImportedBody& body, MassProperties& out) {
    try {
        body = import::rigidBodyFromMassMatrix(k.m, k.ref, k.where + ": " + k.frc.massName + " of " + k.name);
        if ((body.centreOfMass - k.cg).norm() > 1e-6 * std::max(1.0, k.cg.norm()))
            out.warnings.push_back(k.where + ": the centre of mass of " + k.frc.massName + ", " +
                                   vec(body.centreOfMass) + ", is not the centre of gravity " + vec(k.cg) + " (line " +
                                   std::to_string(k.frc.cgLine + 1) +
                                   "), which WAMIT used for the gravitational terms of the .hst file");
        return Matrix6::Zero();
    } catch (const std::runtime_error&) {
        const Matrix6 residual = rigidPartAndResidual(k, body);
        out.warnings.push_back(residualWarning(k, residual));
        return residual;
    }
}

// The inertia rounded to semi-definite (a note) and a body with none (a warning).
void checkInertia(const BodyBlock& k, import::ImportedBody& body, MassProperties& out) {
    if (roundToSemiDefinite(body.inertia, k.m.cwiseAbs().maxCoeff()))
        out.notes.push_back("the inertia of " + k.name +
                            " about its centre of mass came out a hair below positive semi-definite (round-off of " +
                            k.frc.massName + "); rounded to (" + num(body.inertia(0, 0)) + " " +
                            num(body.inertia(0, 1)) + " " + num(body.inertia(0, 2)) + " " + num(body.inertia(1, 1)) +
                            " " + num(body.inertia(1, 2)) + " " + num(body.inertia(2, 2)) + ") kg m^2");
    if (body.inertia.isZero(0))
        out.warnings.push_back(k.where + ": " + k.name +
                               " has no inertia (zero radii of gyration): oFreq can solve its "
                               "rotations only where hydrostatics or added inertia hold them; give constant/bodies "
                               "the body's real inertia");
}

// A reactive force <body><suffix> of one order, unless it is zero; returns whether it was written.
bool addForce(const BodyBlock& k, import::ImportedBody& body, MassProperties& out, const std::string& suffix, int order,
              const MatrixX& value, const std::string& what) {
    if (value.isZero(0)) return false;
    import::ImportedForce force;
    force.name = k.name + suffix;
    force.orders[order] = value;
    force.comment = what;
    out.forces.push_back(std::move(force));
    body.forces.push_back(k.name + suffix);
    return true;
}

// EXDAMP and EXSTIF (where the file has them; a note where the body's block is zero) and the mass residual.
void addExternalForces(const BodyBlock& k, const Matrix6& residual, import::ImportedBody& body, MassProperties& out) {
    const std::string& file = k.f.name();
    if (k.frc.damping.value.size() > 0 &&
        !addForce(k, body, out, "ExternalDamping", 1, k.frc.damping.value.block<6, 6>(6 * k.b, 6 * k.b),
                  "EXDAMP of " + file + " (N s/m, N s, N m s)"))
        out.notes.push_back("EXDAMP of " + k.name + " is zero: no force written");
    if (k.frc.stiffness.value.size() > 0 &&
        !addForce(k, body, out, "ExternalStiffness", 0, k.frc.stiffness.value.block<6, 6>(6 * k.b, 6 * k.b),
                  "EXSTIF of " + file + " (N/m, N, N m)"))
        out.notes.push_back("EXSTIF of " + k.name + " is zero: no force written");
    addForce(
        k, body, out, "MassResidual", 2, residual,
        k.frc.massName + " of " + file + " minus the rigid-body mass matrix of constant/bodies (kg, kg m, kg m^2)");
}

}  // namespace

MassProperties massPropertiesFromForceControl(const import::TextFile& f, const ForceControl& frc,
                                              const BodyLayout& layout) {
    const int nb = static_cast<int>(layout.names.size());
    MassProperties out;
    if (frc.mass.value.size() == 0)
        f.fail(frc.mass.flagLine,
               "found IMASS 0 (no mass matrix), expected IMASS 1: constant/bodies needs each body's "
               "mass (leave out -frc and write constant/bodies by hand)");
    refuseCrossBlocks(f, frc.mass, frc.massName.c_str(), nb);
    refuseCrossBlocks(f, frc.damping, "EXDAMP", nb);
    refuseCrossBlocks(f, frc.stiffness, "EXSTIF", nb);

    for (int b = 0; b < nb; ++b) {
        const std::size_t ub = static_cast<std::size_t>(b);
        const BodyBlock k{f,
                          frc,
                          b,
                          layout.names[ub],
                          layout.referencePoints[ub],
                          frc.mass.value.block<6, 6>(6 * b, 6 * b),
                          layout.referencePoints[ub] + frc.cg[ub],
                          f.name() + ":" + std::to_string(frc.mass.rowLines[6 * ub] + 1)};
        import::ImportedBody body;
        const Matrix6 residual = bodyFromMassMatrix(k, body, out);
        checkInertia(k, body, out);
        body.name = k.name;
        body.hydroBody = k.name;
        body.comment = "from " + f.name() + " (IALTFRC=" + std::to_string(frc.form) + "): " + frc.massName +
                       " about the XBODY origin " + vec(k.ref);
        addExternalForces(k, residual, body, out);
        out.bodies.push_back(std::move(body));
    }
    return out;
}

}  // namespace ofreq::import::wamit
