#include "importers/wamit/MassProperties.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

#include "core/CrossProduct.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq::import::wamit {

namespace {

std::string num(double x) {
    return formatNumber(x, 6);
}
std::string vec(const Vector3& v) {
    return "(" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + ")";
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
        const std::string& name = layout.names[static_cast<std::size_t>(b)];
        const Vector3& ref = layout.referencePoints[static_cast<std::size_t>(b)];
        const Matrix6 m = frc.mass.value.block<6, 6>(6 * b, 6 * b);
        const Vector3 cg = ref + frc.cg[static_cast<std::size_t>(b)];
        const std::string where =
            f.name() + ":" + std::to_string(frc.mass.rowLines[6 * static_cast<std::size_t>(b)] + 1);
        import::ImportedBody body;
        Matrix6 residual = Matrix6::Zero();
        try {
            body = import::rigidBodyFromMassMatrix(m, ref, where + ": " + frc.massName + " of " + name);
            if ((body.centreOfMass - cg).norm() > 1e-6 * std::max(1.0, cg.norm()))
                out.warnings.push_back(where + ": the centre of mass of " + frc.massName + ", " +
                                       vec(body.centreOfMass) + ", is not the centre of gravity " + vec(cg) +
                                       " (line " + std::to_string(frc.cgLine + 1) +
                                       "), which WAMIT used for the gravitational terms of the .hst file");
        } catch (const std::runtime_error&) {
            // Not of rigid-body form: keep WAMIT's matrix exactly as rigid part plus a residual.
            const double mass = m(0, 0);
            if (!(mass > 0))
                f.fail(frc.mass.rowLines[6 * static_cast<std::size_t>(b)],
                       "found " + entry(frc.massName.c_str(), 6 * b, 6 * b) + " = " + num(mass) +
                           ", expected a positive mass");
            const Vector3 r = frc.cg[static_cast<std::size_t>(b)];
            const Matrix3 s = crossProductMatrix(r);
            Matrix3 inertia = m.bottomRightCorner<3, 3>() + mass * s * s;
            inertia = (0.5 * (inertia + inertia.transpose())).eval();
            const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
            roundToSemiDefinite(inertia, scale);
            if (Eigen::SelfAdjointEigenSolver<Matrix3>(inertia).eigenvalues().minCoeff() < -1e-9 * scale)
                f.fail(frc.mass.rowLines[6 * static_cast<std::size_t>(b) + 3],
                       "found a rotational block of " + frc.massName + " of " + name +
                           " whose inertia about the centre of mass " + vec(cg) +
                           " is not positive semi-definite, expected a physical body");
            body.mass = mass;
            body.centreOfMass = cg;
            body.referencePoint = ref;
            body.inertia = inertia;
            residual = m - rigidBodyMassMatrix(mass, r, inertia);
            std::string differs;
            int shown = 0;
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j)
                    if (residual(i, j) != 0 && std::abs(residual(i, j)) > 1e-9 * m.cwiseAbs().maxCoeff() && shown < 4) {
                        differs += (shown++ ? ", " : "") + entry("M", i, j) + " = " + num(m(i, j)) +
                                   " (rigid body: " + num(m(i, j) - residual(i, j)) + ")";
                    }
            out.warnings.push_back(where + ": " + frc.massName + " of " + name +
                                   " is not a rigid body's mass matrix: " + differs + " for the centre of gravity " +
                                   vec(cg) + " (XCG YCG ZCG, line " + std::to_string(frc.cgLine + 1) +
                                   "); constant/bodies has the rigid-body part and "
                                   "the difference is the reactive force " +
                                   name +
                                   "MassResidual (order 2), so that "
                                   "oFreq solves with WAMIT's matrix exactly");
        }
        if (roundToSemiDefinite(body.inertia, m.cwiseAbs().maxCoeff()))
            out.notes.push_back("the inertia of " + name +
                                " about its centre of mass came out a hair below positive "
                                "semi-definite (round-off of " +
                                frc.massName + "); rounded to (" + num(body.inertia(0, 0)) + " " +
                                num(body.inertia(0, 1)) + " " + num(body.inertia(0, 2)) + " " +
                                num(body.inertia(1, 1)) + " " + num(body.inertia(1, 2)) + " " +
                                num(body.inertia(2, 2)) + ") kg m^2");
        if (body.inertia.isZero(0))
            out.warnings.push_back(where + ": " + name +
                                   " has no inertia (zero radii of gyration): oFreq can solve its "
                                   "rotations only where hydrostatics or added inertia hold them; give constant/bodies "
                                   "the body's real inertia");
        body.name = name;
        body.hydroBody = name;
        body.comment = "from " + f.name() + " (IALTFRC=" + std::to_string(frc.form) + "): " + frc.massName +
                       " about the XBODY origin " + vec(ref);
        const auto addForce = [&](const std::string& suffix, int order, const MatrixX& k, const std::string& what) {
            if (k.isZero(0)) return false;
            import::ImportedForce force;
            force.name = name + suffix;
            force.orders[order] = k;
            force.comment = what;
            out.forces.push_back(std::move(force));
            body.forces.push_back(name + suffix);
            return true;
        };
        if (frc.damping.value.size() > 0 && !addForce("ExternalDamping", 1, frc.damping.value.block<6, 6>(6 * b, 6 * b),
                                                      "EXDAMP of " + f.name() + " (N s/m, N s, N m s)"))
            out.notes.push_back("EXDAMP of " + name + " is zero: no force written");
        if (frc.stiffness.value.size() > 0 &&
            !addForce("ExternalStiffness", 0, frc.stiffness.value.block<6, 6>(6 * b, 6 * b),
                      "EXSTIF of " + f.name() + " (N/m, N, N m)"))
            out.notes.push_back("EXSTIF of " + name + " is zero: no force written");
        addForce("MassResidual", 2, residual,
                 frc.massName + " of " + f.name() +
                     " minus the rigid-body mass matrix of constant/bodies (kg, kg m, kg m^2)");
        out.bodies.push_back(std::move(body));
    }
    return out;
}

}  // namespace ofreq::import::wamit
