#include "solver/Solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Errors.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {

namespace {

std::string frequencyText(double omega) {
    return formatG(omega, 10) + " rad/s";
}

// z / |z|, and 1 for z = 0: the complex sign vector of Higham's estimator.
VectorXc signs(const VectorXc& y) {
    VectorXc s(y.size());
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        const double a = std::abs(y(i));
        s(i) = a > 0 ? y(i) / a : Complex(1, 0);
    }
    return s;
}

Eigen::Index argmaxAbs(const VectorXc& z) {
    Eigen::Index j = 0;
    z.cwiseAbs().maxCoeff(&j);
    return j;
}

// The DOFs whose components of |A^-1| E |x| are within a factor 10 of the largest, largest first (at most 6).
std::vector<std::string> dominantDofs(const VectorX& rows, const std::vector<std::string>& labels) {
    std::vector<Eigen::Index> order(static_cast<std::size_t>(rows.size()));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return rows(a) > rows(b); });
    std::vector<std::string> out;
    for (Eigen::Index i : order)
        if (out.size() < 6 && rows(i) >= 0.1 * rows(order.front())) out.push_back(labels[static_cast<std::size_t>(i)]);
    return out;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

}  // namespace

double estimateAbsInverseTimes(const Eigen::PartialPivLU<MatrixXc>& lu, const VectorX& rowScale,
                               const VectorX& colScale, const VectorX& g, Eigen::Index& row, VectorX& rows) {
    // || |A^-1| g ||_inf = || A^-1 diag(g) ||_inf (g >= 0) = || C ||_1 with C = diag(g) A^-H. With A^-1 =
    // Dc S^-1 Dr: C w = g .* (Dr .* S^-H (Dc .* w)) and C^H w = Dc .* S^-1 (Dr .* g .* w).
    const Eigen::Index n = g.size();
    const auto applyC = [&](const VectorXc& w) -> VectorXc {
        const VectorXc t = lu.adjoint().solve(VectorXc(colScale.cwiseProduct(w)));
        return g.cwiseProduct(rowScale.cwiseProduct(t));
    };
    const auto applyCH = [&](const VectorXc& w) -> VectorXc {
        const VectorXc t = lu.solve(VectorXc(rowScale.cwiseProduct(g.cwiseProduct(w))));
        return colScale.cwiseProduct(t);
    };
    rows = VectorX::Zero(n);
    VectorXc x = VectorXc::Constant(n, Complex(1.0 / static_cast<double>(n), 0));
    VectorXc y = applyC(x);
    double est = y.cwiseAbs().sum();
    if (n == 1) {
        row = 0;
        rows(0) = est;
        return est;
    }
    VectorXc z = applyCH(signs(y));
    rows = rows.cwiseMax(z.cwiseAbs());  // |(A^-1 (g .* xi))_i| <= (|A^-1| g)_i for |xi_i| <= 1
    Eigen::Index j = argmaxAbs(z);
    row = j;
    for (int iter = 2; iter <= 5; ++iter) {
        x = VectorXc::Unit(n, j);
        y = applyC(x);
        const double column = y.cwiseAbs().sum();  // = (|A^-1| g)_j exactly
        rows(j) = std::max(rows(j), column);
        if (column <= est) break;
        est = column;
        row = j;
        z = applyCH(signs(y));
        rows = rows.cwiseMax(z.cwiseAbs());
        const Eigen::Index last = j;
        j = argmaxAbs(z);
        if (std::abs(z(last)) == std::abs(z(j))) break;
    }
    // Higham's extra test vector, for the matrices on which the iteration stalls.
    for (Eigen::Index i = 0; i < n; ++i)
        x(i) = Complex((i % 2 ? -1.0 : 1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1)), 0);
    const double alternative = 2.0 * applyC(x).cwiseAbs().sum() / (3.0 * static_cast<double>(n));
    return std::max(est, alternative);
}

Solution solveEquationOfMotion(const MatrixXc& reactive, const MatrixXc& active, const std::vector<std::string>& labels,
                               double omega, const SolverLimits& limits) {
    return solveEquationOfMotion(reactive, MatrixX(reactive.cwiseAbs()), active, labels, omega, limits);
}

namespace {

void checkShapesAndFinite(const MatrixXc& reactive, const MatrixX& termMagnitude, const MatrixXc& active,
                          const std::vector<std::string>& labels, double omega) {
    const Eigen::Index n = reactive.rows();
    if (reactive.cols() != n || active.rows() != n || static_cast<Eigen::Index>(labels.size()) != n ||
        termMagnitude.rows() != n || termMagnitude.cols() != n)
        throw std::invalid_argument("solveEquationOfMotion: expected n x n matrices, n x m forces and n labels");
    if (!reactive.allFinite() || !active.allFinite() || !termMagnitude.allFinite())
        throw SolveError("the equation of motion at " + frequencyText(omega) + " has non-finite coefficients");
}

// The row and column scales Dr, Dc of S = Dr A Dc (docs/mathematics.md section 7).
struct Equilibration {
    VectorX rowScale, colScale;
};

// The DOFs whose rows or columns vanish, by cause: the message of a structurally singular system names them.
struct EmptyLines {
    std::string zeroRows, zeroCols, cancelled;
    bool any() const { return !zeroRows.empty() || !zeroCols.empty() || !cancelled.empty(); }
};

SolveError structurallySingular(const EmptyLines& empty, double omega) {
    std::string msg = "the equation of motion at " + frequencyText(omega) + " is singular:";
    if (!empty.cancelled.empty())
        msg += " the terms of the equations of" + empty.cancelled + " cancel exactly (an undamped resonance?);";
    if (!empty.zeroRows.empty()) msg += " no force acts in the equations of" + empty.zeroRows + ";";
    if (!empty.zeroCols.empty()) msg += " no equation depends on the motions" + empty.zeroCols + ";";
    msg += empty.cancelled.empty() ? " give these DOFs mass, stiffness or damping, or leave them out of the body's dofs"
                                   : " give these DOFs damping, or leave this frequency out";
    return SolveError(msg);
}

// Equilibrate: rows first, then columns of the row-scaled matrix. The size of an entry is |re| + |im|
// (within a factor sqrt 2 of its modulus, which is all a scaling needs, and without a hypot per entry).
Equilibration equilibrate(const MatrixXc& reactive, const MatrixX& termMagnitude,
                          const std::vector<std::string>& labels, double omega) {
    const Eigen::Index n = reactive.rows();
    const auto size = [](const Complex& z) { return std::abs(z.real()) + std::abs(z.imag()); };
    VectorX rowScale(n), colScale(n);
    EmptyLines empty;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double m = reactive.row(i).unaryExpr(size).maxCoeff();
        rowScale(i) = m > 0 ? 1.0 / m : 1.0;
        if (m > 0) continue;
        // A row of terms that sum to exactly zero is an exact cancellation, not a missing force.
        (termMagnitude.row(i).maxCoeff() > 0 ? empty.cancelled : empty.zeroRows) +=
            " " + labels[static_cast<std::size_t>(i)];
    }
    for (Eigen::Index j = 0; j < n; ++j) {
        const double m = (rowScale.asDiagonal() * reactive.col(j)).unaryExpr(size).maxCoeff();
        colScale(j) = m > 0 ? 1.0 / m : 1.0;
        if (!(m > 0) && termMagnitude.col(j).maxCoeff() == 0)
            empty.zeroCols += " " + labels[static_cast<std::size_t>(j)];
    }
    if (empty.any()) throw structurallySingular(empty, omega);
    return {rowScale, colScale};
}

// The reciprocal condition number of the scaled matrix against the error limit.
void checkReciprocalCondition(Solution& s, const Eigen::PartialPivLU<MatrixXc>& lu, const SolverLimits& limits,
                              double omega) {
    s.rcond = lu.rcond();
    if (!std::isfinite(s.rcond)) s.rcond = 0;  // a zero pivot makes Eigen's estimate 0/0
    if (!(s.rcond >= limits.singular))
        throw SolveError("the equation of motion at " + frequencyText(omega) +
                         " is singular: reciprocal condition number " +
                         (s.rcond > 0 ? formatG(s.rcond, 3) : std::string("0 (a zero pivot)")) +
                         " (after scaling) is below " + formatG(limits.singular, 3) +
                         "; check for a free DOF with no mass or stiffness, or two bodies locked together");
}

// Largest normwise backward error over the directions, |A x - b| / (|A| |x| + |b|) in the infinity norm.
double backwardError(const MatrixXc& reactive, const MatrixXc& active, const MatrixXc& x) {
    double worst = 0;
    const double normA = reactive.cwiseAbs().rowwise().sum().maxCoeff();
    for (Eigen::Index j = 0; j < active.cols(); ++j) {
        const double r = (reactive * x.col(j) - active.col(j)).cwiseAbs().maxCoeff();
        const double d = normA * x.col(j).cwiseAbs().maxCoeff() + active.col(j).cwiseAbs().maxCoeff();
        if (d > 0) worst = std::max(worst, r / d);
    }
    return worst;
}

// Componentwise condition with respect to the terms (docs/mathematics.md section 7): one estimate for all the
// directions, || |A^-1| E xbar ||_inf / ||xbar||_inf with xbar_i = max over the directions of |x_i|, which
// bounds every direction's |A^-1| E |x| (and is the per-solution measure when there is one direction).
void componentwiseCondition(Solution& s, const Eigen::PartialPivLU<MatrixXc>& lu, const Equilibration& eq,
                            const MatrixX& termMagnitude, const std::vector<std::string>& labels,
                            const SolverLimits& limits, double omega) {
    const VectorX xbar = s.x.cwiseAbs().rowwise().maxCoeff();
    const double normX = xbar.maxCoeff();
    if (normX > 0) {
        Eigen::Index row = 0;
        VectorX rows;
        s.condition = estimateAbsInverseTimes(lu, eq.rowScale, eq.colScale, termMagnitude * xbar, row, rows) / normX;
        s.sensitiveDofs = dominantDofs(rows, labels);
    }
    if (!(s.condition <= limits.conditionError))
        throw SolveError("the equation of motion at " + frequencyText(omega) +
                         " is singular in effect: the motions' componentwise condition number " +
                         formatG(s.condition, 3) + " (with respect to the coefficient terms) is above " +
                         formatG(limits.conditionError, 3) + ", from the DOFs " + joined(s.sensitiveDofs) +
                         "; an undamped resonance? give these DOFs damping, or leave this frequency out");
}

}  // namespace

std::vector<std::string> conditionWarnings(const Solution& s, double omega, const SolverLimits& limits) {
    std::vector<std::string> out;
    const std::string at = frequencyText(omega);
    if (s.rcond < limits.warn)
        out.push_back("warning: the equation of motion at omega = " + at + " is ill-conditioned (rcond " +
                      formatE(s.rcond, 3) + " < " + formatShortest(limits.warn) +
                      "): its motions may carry large round-off");
    if (s.condition > limits.conditionWarn) {
        std::string dofs;
        for (const std::string& d : s.sensitiveDofs) dofs += " " + d;
        out.push_back("warning: the motions at omega = " + at +
                      " are sensitive to the coefficients (componentwise condition " + formatE(s.condition, 3) + " > " +
                      formatShortest(limits.conditionWarn) + "), from the DOFs" + dofs +
                      ": a resonance with little damping?");
    }
    return out;
}

// Seed eq. 7.3 solved as X = Dc S^-1 Dr F_Active with S = Dr F_React Dc, then checked (docs/mathematics.md 7).
Solution solveEquationOfMotion(const MatrixXc& reactive, const MatrixX& termMagnitude, const MatrixXc& active,
                               const std::vector<std::string>& labels, double omega, const SolverLimits& limits) {
    checkShapesAndFinite(reactive, termMagnitude, active, labels, omega);
    const Equilibration eq = equilibrate(reactive, termMagnitude, labels, omega);
    const MatrixXc scaled = eq.rowScale.asDiagonal() * reactive * eq.colScale.asDiagonal();
    const Eigen::PartialPivLU<MatrixXc> lu(scaled);
    Solution s;
    checkReciprocalCondition(s, lu, limits, omega);
    s.x = eq.colScale.asDiagonal() * lu.solve(eq.rowScale.asDiagonal() * active);
    if (!s.x.allFinite())
        throw SolveError("the equation of motion at " + frequencyText(omega) +
                         " has a solution that is not finite (the motions overflow)");
    s.backwardError = backwardError(reactive, active, s.x);
    componentwiseCondition(s, lu, eq, termMagnitude, labels, limits, omega);
    return s;
}

}  // namespace ofreq
