#include "hydro/Symmetry.hpp"

#include <algorithm>
#include <cmath>

#include "core/NumberFormat.hpp"
#include "hydro/HydroDatabase.hpp"

namespace ofreq {

namespace {

// The worst contradiction of the symmetry found so far: its size relative to the threshold, and what it is.
struct Worst {
    double excess = 1.0;  // |value| / threshold; only values above 1 are contradictions
    std::string what;
    std::size_t count = 0;
};

// Couplings of opposite parity in one matrix (rows `rowDofs`, columns `colDofs`) against 1e-3 sqrt(|M_ii M_jj|),
// the diagonals taken from rowDiag (rows) and colDiag (columns). A coupling of a DOF whose diagonal vanishes
// (sway or yaw in the hydrostatic stiffness) is held to the matrix's round-off, 1e-9 of its largest entry.
void checkCouplings(const MatrixX& m, const MatrixX& rowDiag, const MatrixX& colDiag, const std::vector<Dof>& rowDofs,
                    const std::vector<Dof>& colDofs, const std::string& term, const std::string& at, Worst& worst) {
    if (m.size() == 0) return;
    const double floor = 1e-9 * m.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            const Dof di = rowDofs[static_cast<std::size_t>(i)], dj = colDofs[static_cast<std::size_t>(j)];
            if (xzParity(di) == xzParity(dj)) continue;
            const double scale = std::sqrt(std::abs(rowDiag(i, i) * colDiag(j, j)));
            const double threshold = std::max(1e-3 * scale, floor);
            const double v = std::abs(m(i, j));
            if (!(threshold > 0) || !(v > threshold)) continue;
            ++worst.count;
            if (v / threshold <= worst.excess) continue;
            worst.excess = v / threshold;
            worst.what = term + "(" + std::string(dofName(di)) + ", " + std::string(dofName(dj)) +
                         ") = " + formatG(m(i, j), 4) + at + ", " +
                         (scale > 0 ? formatE(v / scale, 2) +
                                          " of the geometric mean of the two DOFs' diagonal terms (more than 1e-3)"
                                    : "where a diagonal term is 0");
        }
}

std::string atFrequency(double omega) {
    return " at " + formatG(omega, 10) + " rad/s";
}

std::optional<std::string> warningText(const HydroDatabase& db, const Worst& worst) {
    if (worst.count == 0) return std::nullopt;
    return db.file + ": declares symmetry xz, but its data are not symmetric about y = 0: " + worst.what +
           (worst.count > 1 ? " (the worst of " + std::to_string(worst.count) + " such entries)" : "") +
           "; the headings it mirrors will be wrong by as much. Check the hull and its mesh, or remove symmetry xz";
}

}  // namespace

std::string_view symmetryName(HydroSymmetry s) {
    return s == HydroSymmetry::xz ? "xz" : "none";
}

std::optional<HydroSymmetry> parseSymmetry(std::string_view word) {
    if (word == "none") return HydroSymmetry::none;
    if (word == "xz") return HydroSymmetry::xz;
    return std::nullopt;
}

int xzParity(Dof d) {
    return d == Dof::sway || d == Dof::roll || d == Dof::yaw ? -1 : 1;
}

bool onMirrorPlane(const Vector3& referencePoint) {
    return std::abs(referencePoint.y()) <= 1e-9 * std::max(1.0, referencePoint.norm());
}

std::optional<double> mirroredHeading(const std::vector<double>& directions, double beta) {
    if (directions.empty() || !std::isfinite(beta)) return std::nullopt;
    // -beta + 360 k in [first, first + 360) by an exact remainder (no k that would lose digits for large beta);
    // the candidate one turn lower covers a value within the tolerance below `first`.
    const double first = directions.front();
    double r = std::fmod(-beta - first, 360.0);
    if (r < 0) r += 360.0;
    for (const double candidate : {first + r, first + r - 360.0})
        if (bracket(directions, candidate)) return candidate;
    return std::nullopt;
}

std::optional<HeadingSource> headingSource(const std::vector<double>& directions, HydroSymmetry symmetry, double beta) {
    if (const auto b = bracket(directions, beta)) return HeadingSource{*b, false};
    if (symmetry != HydroSymmetry::xz) return std::nullopt;
    const std::optional<double> mirror = mirroredHeading(directions, beta);
    if (!mirror) return std::nullopt;
    return HeadingSource{*bracket(directions, *mirror), true};
}

std::string headingCoverage(const std::vector<double>& directions, HydroSymmetry symmetry) {
    const double first = directions.front(), last = directions.back();
    std::string s = "its range [" + formatG(first, 10) + ", " + formatG(last, 10) + "] degrees";
    // The mirrored range [-last, -first], shifted by whole turns to start in [first, first + 360).
    double lo = -last;
    lo += 360.0 * std::ceil((first - lo) / 360.0);
    if (lo >= first + 360.0) lo -= 360.0;
    const std::string mirrored =
        "[" + formatG(lo, 10) + ", " + formatG(lo + (last - first), 10) + "] degrees (+ 360 k)";
    if (symmetry == HydroSymmetry::xz) return s + " or, by its symmetry xz, the mirrored range " + mirrored;
    return s + " (a database of a hull symmetric about the xz plane may declare `symmetry xz;` to cover also " +
           mirrored + ", docs/hydro-data.md)";
}

std::optional<std::string> symmetryWarning(const HydroDatabase& db, const std::vector<const HydroDatabase*>& others) {
    if (db.symmetry != HydroSymmetry::xz) return std::nullopt;
    Worst worst;
    const MatrixX& c = db.hydrostaticStiffness;
    checkCouplings(c, c, c, db.dofs, db.dofs, "hydrostaticStiffness", "", worst);
    for (std::size_t k = 0; k < db.frequencies.size(); ++k) {
        const std::string at = atFrequency(db.frequencies[k]);
        checkCouplings(db.addedMass[k], db.addedMass[k], db.addedMass[k], db.dofs, db.dofs, "addedMass", at, worst);
        checkCouplings(db.damping[k], db.damping[k], db.damping[k], db.dofs, db.dofs, "damping", at, worst);
    }
    const MatrixX& z = db.addedMassZero;
    const MatrixX& inf = db.addedMassInfinite;
    checkCouplings(z, z, z, db.dofs, db.dofs, "addedMassZero", "", worst);
    checkCouplings(inf, inf, inf, db.dofs, db.dofs, "addedMassInfinite", "", worst);

    // A heading that is its own mirror (0, 180, ... degrees) sees a symmetric problem: no sway, roll or yaw force.
    for (std::size_t j = 0; j < db.directions.size(); ++j) {
        const double beta = db.directions[j];
        const double turns = beta / 180.0;
        if (std::abs(turns - std::round(turns)) > 1e-9 * std::max(1.0, std::abs(turns))) continue;
        const MatrixXc& x = db.excitation[j];
        for (Eigen::Index k = 0; k < x.cols(); ++k) {
            double even = 0;
            for (Eigen::Index i = 0; i < x.rows(); ++i)
                if (xzParity(db.dofs[static_cast<std::size_t>(i)]) > 0) even = std::max(even, std::abs(x(i, k)));
            const double threshold = 1e-3 * even;
            for (Eigen::Index i = 0; i < x.rows(); ++i) {
                const Dof d = db.dofs[static_cast<std::size_t>(i)];
                const double v = std::abs(x(i, k));
                if (xzParity(d) > 0 || !(threshold > 0) || !(v > threshold)) continue;
                ++worst.count;
                if (v / threshold <= worst.excess) continue;
                worst.excess = v / threshold;
                worst.what = "the " + std::string(dofName(d)) + " excitation at heading " + formatG(beta, 10) +
                             " degrees" + atFrequency(db.frequencies[static_cast<std::size_t>(k)]) + " is " +
                             formatG(v, 4) + ", " + formatE(v / even, 2) +
                             " of the largest surge, heave or pitch excitation there (more than 1e-3; a heading "
                             "along x drives no sway, roll or yaw of a symmetric hull)";
            }
        }
    }
    // The couplings to the other bodies: the diagonals are the two databases' own.
    for (std::size_t c = 0; c < db.crossBody.size() && c < others.size(); ++c) {
        if (!others[c]) continue;
        const HydroDatabase& other = *others[c];
        const HydroCrossBlock& b = db.crossBody[c];
        const std::string term = "crossBody/" + b.otherName + "/";
        checkCouplings(b.stiffness, db.hydrostaticStiffness, other.hydrostaticStiffness, db.dofs, other.dofs,
                       term + "stiffness", "", worst);
        for (std::size_t k = 0; k < db.frequencies.size(); ++k) {
            // The other database's diagonal at the same frequency (the nearer grid point when the grids differ).
            const std::optional<Bracket> o = bracket(other.frequencies, db.frequencies[k]);
            if (!o) continue;
            const std::size_t ok = o->weight < 0.5 ? o->lower : o->upper;
            const std::string at = atFrequency(db.frequencies[k]);
            checkCouplings(b.addedMass[k], db.addedMass[k], other.addedMass[ok], db.dofs, other.dofs,
                           term + "addedMass", at, worst);
            checkCouplings(b.damping[k], db.damping[k], other.damping[ok], db.dofs, other.dofs, term + "damping", at,
                           worst);
        }
    }
    return warningText(db, worst);
}

}  // namespace ofreq
