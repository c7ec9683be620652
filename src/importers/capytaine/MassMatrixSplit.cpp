#include "importers/capytaine/MassMatrixSplit.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "core/NumberFormat.hpp"

namespace ofreq::import::capytaine {

namespace {

std::string num(double x) {
    return formatNumber(x, 10);
}

// "(surge, pitch)": an entry of the block by its DOFs.
std::string at(Dof a, Dof b) {
    return "(" + std::string(dofName(a)) + ", " + std::string(dofName(b)) + ")";
}

// The Levi-Civita symbol of three distinct axes: +1 for (x y z) and its cyclic shifts, -1 otherwise.
int levi(int t, int k, int j) {
    return ((t + 1) % 3 == k && (k + 1) % 3 == j) ? 1 : -1;
}

constexpr const char* axisName[3] = {"x", "y", "z"};

}  // namespace

std::string couplingsOf(int axis) {
    // r_j sits in the entries (t, rotation k) with {t, k, j} = {x, y, z}.
    std::string s;
    for (int t = 0; t < 3; ++t)
        for (int k = 0; k < 3; ++k)
            if (t != k && t != axis && k != axis)
                s += (s.empty() ? "" : " or ") + at(static_cast<Dof>(t), static_cast<Dof>(k + 3));
    return s;
}

MassSplit splitMassMatrix(const MatrixX& block, const std::vector<Dof>& dofs, const Vector3& referencePoint,
                          const Vector3& otherwise, const std::string& body) {
    const auto n = static_cast<Eigen::Index>(dofs.size());
    const double tol = 1e-6 * block.cwiseAbs().maxCoeff();
    const std::string of = " of body " + body;
    auto entry = [&](Eigen::Index i, Eigen::Index j) { return num(block(i, j)) + " at " + at(dofs[i], dofs[j]); };
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < i; ++j)
            if (std::abs(block(i, j) - block(j, i)) > tol)
                throw std::runtime_error("found " + entry(i, j) + " and " + entry(j, i) + of +
                                         ", expected a symmetric matrix");

    MassSplit s;
    Eigen::Index first = -1;  // the first translation: its diagonal is the mass
    for (Eigen::Index i = 0; i < n; ++i) {
        if (isRotation(dofs[i])) continue;
        if (first < 0) {
            first = i;
            s.mass = block(i, i);
            if (!(s.mass > 0))
                throw std::runtime_error("found the mass " + entry(i, i) + of + ", expected a positive mass");
        } else if (std::abs(block(i, i) - s.mass) > tol) {
            throw std::runtime_error("found " + entry(i, i) + " and " + entry(first, first) + of +
                                     ", expected one mass on every translational diagonal (a rigid body)");
        }
        for (Eigen::Index j = 0; j < i; ++j)
            if (!isRotation(dofs[j]) && std::abs(block(i, j)) > tol)
                throw std::runtime_error("found " + entry(i, j) + of +
                                         ", expected 0 (a rigid body's translations do not couple)");
    }
    if (first < 0) throw std::runtime_error("found only rotational DOFs" + of + ", expected a translation (the mass)");

    // r from the couplings; each component may be held by two entries, which must agree.
    Vector3 r = Vector3::Zero();
    Eigen::Index from[3] = {-1, -1, -1};  // the translation row that gave r_j, with its column in fromCol
    Eigen::Index fromCol[3] = {-1, -1, -1};
    for (Eigen::Index i = 0; i < n; ++i) {
        if (isRotation(dofs[i])) continue;
        const int t = dofIndex(dofs[i]);
        for (Eigen::Index c = 0; c < n; ++c) {
            if (!isRotation(dofs[c])) continue;
            const int k = dofIndex(dofs[c]) - 3;
            if (k == t) {
                if (std::abs(block(i, c)) > tol)
                    throw std::runtime_error("found " + entry(i, c) + of + ", expected 0 (a force along an axis " +
                                             "has no moment about it: a rigid body's " + at(dofs[i], dofs[c]) +
                                             " coupling is zero)");
                continue;
            }
            const int j = 3 - t - k;
            const double rj = block(i, c) / (s.mass * levi(t, k, j));  // M(t, k) = m eps_tkj r_j
            if (from[j] >= 0 && std::abs(rj - r(j)) * s.mass > tol)
                throw std::runtime_error("found " + entry(i, c) + " and " + entry(from[j], fromCol[j]) + of +
                                         ", expected one centre of mass: they give the offset " + axisName[j] + " = " +
                                         num(rj) + " m and " + num(r(j)) + " m from the reference point");
            if (from[j] < 0) {
                r(j) = rj;
                from[j] = i;
                fromCol[j] = c;
            }
        }
    }
    for (int j = 0; j < 3; ++j) {
        s.centreFound[static_cast<std::size_t>(j)] = from[j] >= 0;
        if (from[j] < 0) r(j) = otherwise(j) - referencePoint(j);
    }
    s.centreOfMass = referencePoint + r;

    // I_G = J + m S(r) S(r) = J - m (|r|^2 I - r r^T), on the rotations kept.
    const Matrix3 shift = s.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
    for (Eigen::Index a = 0; a < n; ++a)
        for (Eigen::Index b = 0; b < n; ++b) {
            if (!isRotation(dofs[a]) || !isRotation(dofs[b])) continue;
            const int k = dofIndex(dofs[a]) - 3, l = dofIndex(dofs[b]) - 3;
            s.inertia(k, l) = 0.5 * (block(a, b) + block(b, a)) - shift(k, l);
        }
    // Components of rotations not kept are zero, so the eigenvalues are those of the kept part and zeros.
    const Eigen::SelfAdjointEigenSolver<Matrix3> es(s.inertia, Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() < -tol)
        throw std::runtime_error("found an inertia about the centre of mass with principal moments (" +
                                 num(es.eigenvalues()(0)) + " " + num(es.eigenvalues()(1)) + " " +
                                 num(es.eigenvalues()(2)) + ") kg m^2" + of +
                                 ", expected a positive semi-definite tensor (the rotational block is smaller " +
                                 "than the mass's own moment about the reference point)");
    return s;
}

}  // namespace ofreq::import::capytaine
