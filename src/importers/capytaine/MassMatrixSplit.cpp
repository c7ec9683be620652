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

namespace {

// The block with the names its messages use: entries by DOF pair, the body, the tolerance of a rigid body's zeros.
struct Block {
    const MatrixX& m;
    const std::vector<Dof>& dofs;
    std::string of;  // " of body <name>"
    double tol;      // 1e-6 of the largest entry
    Eigen::Index n() const { return static_cast<Eigen::Index>(dofs.size()); }
    bool rotation(Eigen::Index i) const { return isRotation(dofs[static_cast<std::size_t>(i)]); }
    std::string entry(Eigen::Index i, Eigen::Index j) const {
        return num(m(i, j)) + " at " + at(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]);
    }
};

void checkSymmetric(const Block& b) {
    for (Eigen::Index i = 0; i < b.n(); ++i)
        for (Eigen::Index j = 0; j < i; ++j)
            if (std::abs(b.m(i, j) - b.m(j, i)) > b.tol)
                throw std::runtime_error("found " + b.entry(i, j) + " and " + b.entry(j, i) + b.of +
                                         ", expected a symmetric matrix");
}

// The translational block m I: one positive mass on its diagonal, zero off it.
double rigidMass(const Block& b) {
    double mass = 0;
    Eigen::Index first = -1;  // the first translation: its diagonal is the mass
    for (Eigen::Index i = 0; i < b.n(); ++i) {
        if (b.rotation(i)) continue;
        if (first < 0) {
            first = i;
            mass = b.m(i, i);
            if (!(mass > 0))
                throw std::runtime_error("found the mass " + b.entry(i, i) + b.of + ", expected a positive mass");
        } else if (std::abs(b.m(i, i) - mass) > b.tol) {
            throw std::runtime_error("found " + b.entry(i, i) + " and " + b.entry(first, first) + b.of +
                                     ", expected one mass on every translational diagonal (a rigid body)");
        }
        for (Eigen::Index j = 0; j < i; ++j)
            if (!b.rotation(j) && std::abs(b.m(i, j)) > b.tol)
                throw std::runtime_error("found " + b.entry(i, j) + b.of +
                                         ", expected 0 (a rigid body's translations do not couple)");
    }
    if (first < 0)
        throw std::runtime_error("found only rotational DOFs" + b.of + ", expected a translation (the mass)");
    return mass;
}

// The components of r = G - p that the couplings m S(r) hold; each may be held by two entries, which must agree.
struct Offset {
    Vector3 r = Vector3::Zero();
    Eigen::Index from[3] = {-1, -1, -1};  // the translation row that gave r_j, with its column in fromCol
    Eigen::Index fromCol[3] = {-1, -1, -1};
};

// One coupling (translation row i, rotation column c) into the offset.
void addCoupling(const Block& b, double mass, Eigen::Index i, Eigen::Index c, Offset& o) {
    const int t = dofIndex(b.dofs[static_cast<std::size_t>(i)]);
    const int k = dofIndex(b.dofs[static_cast<std::size_t>(c)]) - 3;
    if (k == t) {
        if (std::abs(b.m(i, c)) > b.tol)
            throw std::runtime_error("found " + b.entry(i, c) + b.of + ", expected 0 (a force along an axis " +
                                     "has no moment about it: a rigid body's " +
                                     at(b.dofs[static_cast<std::size_t>(i)], b.dofs[static_cast<std::size_t>(c)]) +
                                     " coupling is zero)");
        return;
    }
    const int j = 3 - t - k;
    const double rj = b.m(i, c) / (mass * levi(t, k, j));  // M(t, k) = m eps_tkj r_j
    if (o.from[j] >= 0 && std::abs(rj - o.r(j)) * mass > b.tol)
        throw std::runtime_error("found " + b.entry(i, c) + " and " + b.entry(o.from[j], o.fromCol[j]) + b.of +
                                 ", expected one centre of mass: they give the offset " + axisName[j] + " = " +
                                 num(rj) + " m and " + num(o.r(j)) + " m from the reference point");
    if (o.from[j] < 0) {
        o.r(j) = rj;
        o.from[j] = i;
        o.fromCol[j] = c;
    }
}

Offset offsetFromCouplings(const Block& b, double mass) {
    Offset o;
    for (Eigen::Index i = 0; i < b.n(); ++i)
        for (Eigen::Index c = 0; c < b.n(); ++c)
            if (!b.rotation(i) && b.rotation(c)) addCoupling(b, mass, i, c, o);
    return o;
}

// I_G = J + m S(r) S(r) = J - m (|r|^2 I - r r^T), on the rotations kept.
Matrix3 inertiaAboutCentre(const Block& b, double mass, const Vector3& r) {
    const Matrix3 shift = mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
    Matrix3 inertia = Matrix3::Zero();
    for (Eigen::Index a = 0; a < b.n(); ++a)
        for (Eigen::Index c = 0; c < b.n(); ++c) {
            if (!b.rotation(a) || !b.rotation(c)) continue;
            const int k = dofIndex(b.dofs[static_cast<std::size_t>(a)]) - 3;
            const int l = dofIndex(b.dofs[static_cast<std::size_t>(c)]) - 3;
            inertia(k, l) = 0.5 * (b.m(a, c) + b.m(c, a)) - shift(k, l);
        }
    // Components of rotations not kept are zero, so the eigenvalues are those of the kept part and zeros.
    const Eigen::SelfAdjointEigenSolver<Matrix3> es(inertia, Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() < -b.tol)
        throw std::runtime_error("found an inertia about the centre of mass with principal moments (" +
                                 num(es.eigenvalues()(0)) + " " + num(es.eigenvalues()(1)) + " " +
                                 num(es.eigenvalues()(2)) + ") kg m^2" + b.of +
                                 ", expected a positive semi-definite tensor (the rotational block is smaller " +
                                 "than the mass's own moment about the reference point)");
    return inertia;
}

}  // namespace

MassSplit splitMassMatrix(const MatrixX& block, const std::vector<Dof>& dofs, const Vector3& referencePoint,
                          const Vector3& otherwise, const std::string& body) {
    const Block b{block, dofs, " of body " + body, 1e-6 * block.cwiseAbs().maxCoeff()};
    checkSymmetric(b);
    MassSplit s;
    s.mass = rigidMass(b);
    Offset o = offsetFromCouplings(b, s.mass);
    for (int j = 0; j < 3; ++j) {
        s.centreFound[static_cast<std::size_t>(j)] = o.from[j] >= 0;
        if (o.from[j] < 0) o.r(j) = otherwise(j) - referencePoint(j);
    }
    s.centreOfMass = referencePoint + o.r;
    s.inertia = inertiaAboutCentre(b, s.mass, o.r);
    return s;
}

}  // namespace ofreq::import::capytaine
