#include "postprocessing/NaturalFrequencies.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/NumberFormat.hpp"

namespace ofreq {

namespace {

// The eigenproblem K0 v = lambda (M + A(omega)) v at one omega, solved as the standard eigenproblem of
// (M + A)^{-1} K0 (right eigenvectors of the pencil; neither matrix need be symmetric), eigenvalues ordered by
// their real part so that the j-th one is a continuous function of omega.
class ModalProblem {
public:
    explicit ModalProblem(const GlobalAssembler& a) : assembler_(a), ws_(a.workspace()) {}

    // False when M + A(omega) is singular (no natural frequencies can be defined).
    bool evaluate(double omega, bool vectors) {
        assembler_.assembleReactive(omega, ws_);
        const Eigen::PartialPivLU<MatrixX> lu(ws_.reactive[2]);
        if (!(lu.rcond() > 1e-13)) return false;
        solver_.compute(lu.solve(ws_.reactive[0]), vectors);
        if (solver_.info() != Eigen::Success) return false;
        order_.resize(static_cast<std::size_t>(solver_.eigenvalues().size()));
        std::iota(order_.begin(), order_.end(), Eigen::Index{0});
        std::stable_sort(order_.begin(), order_.end(), [&](Eigen::Index x, Eigen::Index y) {
            return solver_.eigenvalues()(x).real() < solver_.eigenvalues()(y).real();
        });
        return true;
    }
    Eigen::Index size() const { return static_cast<Eigen::Index>(order_.size()); }
    Complex lambda(std::size_t j) const { return solver_.eigenvalues()(order_[j]); }
    // The j-th eigenvector, turned so that its largest entry is real and +1.
    VectorX shape(std::size_t j) const {
        const VectorXc v = solver_.eigenvectors().col(order_[j]);
        Eigen::Index at = 0;
        v.cwiseAbs().maxCoeff(&at);
        return (v / v(at)).real();
    }
    const MatrixX& stiffness() const { return ws_.reactive[0]; }
    const MatrixX& damping() const { return ws_.reactive[1]; }
    const MatrixX& mass() const { return ws_.reactive[2]; }

private:
    const GlobalAssembler& assembler_;
    FrequencySystem ws_;
    Eigen::EigenSolver<MatrixX> solver_;
    std::vector<Eigen::Index> order_;
};

// Brent's method (zeroin) for g(x) = 0 in [a, b] with g(a), g(b) of opposite signs, to |x - root| <= tol.
template <class G>
double brent(G g, double a, double b, double ga, double gb, double tol, int& evaluations) {
    double c = a, gc = ga, d = b - a, e = d;
    for (int it = 0; it < 300; ++it) {
        if ((gb > 0) == (gc > 0)) {
            c = a, gc = ga;
            d = e = b - a;
        }
        if (std::abs(gc) < std::abs(gb)) {
            a = b, b = c, c = a;
            ga = gb, gb = gc, gc = ga;
        }
        const double tol1 = 2 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * tol;
        const double m = 0.5 * (c - b);
        if (std::abs(m) <= tol1 || gb == 0) return b;
        if (std::abs(e) >= tol1 && std::abs(ga) > std::abs(gb)) {
            // Inverse quadratic interpolation, or the secant when only two points are distinct.
            const double s = gb / ga;
            double p, q;
            if (a == c) {
                p = 2 * m * s;
                q = 1 - s;
            } else {
                const double qa = ga / gc, r = gb / gc;
                p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
                q = (qa - 1) * (r - 1) * (s - 1);
            }
            if (p > 0)
                q = -q;
            else
                p = -p;
            if (2 * p < std::min(3 * m * q - std::abs(tol1 * q), std::abs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = e = m;
            }
        } else {
            d = e = m;  // bisection
        }
        a = b, ga = gb;
        b += std::abs(d) > tol1 ? d : (m > 0 ? tol1 : -tol1);
        gb = g(b);
        ++evaluations;
    }
    return b;
}

// M + A(omega) singular at `omega`: no natural frequencies at all. Thrown from the stage that meets it, caught once.
struct SingularMass {
    double omega;
};

// The roots omega_j of g_j(omega) = omega^2 - Re lambda_j(omega), one search per branch of K0 v = lambda M v.
class NaturalFrequencySearch {
public:
    NaturalFrequencySearch(const GlobalAssembler& assembler, NaturalFrequencies& result)
        : problem_(assembler), labels_(assembler.layout().labels), grid_(assembler.radiationGrid()), result_(result) {}

    void run() {
        // Without databases M and K0 do not depend on omega: one evaluation gives every root.
        const double first = constant() ? 1.0 : grid_.front();
        evaluate(first, false);
        classifyBranches();
        sampleBranches();
        for (std::size_t j : branches_) {
            if (constant())
                constantRoot(j);
            else
                gridRoots(j);
        }
    }

private:
    bool constant() const { return grid_.empty(); }

    void evaluate(double omega, bool vectors) {
        if (!problem_.evaluate(omega, vectors)) throw SingularMass{omega};
    }

    // Branches without restoring (free modes) or with negative restoring are classified once: their count is
    // the nullity (negative inertia) of K0 and does not depend on omega.
    void classifyBranches() {
        const auto n = static_cast<std::size_t>(problem_.size());
        double scale = 0;
        for (std::size_t j = 0; j < n; ++j) scale = std::max(scale, std::abs(problem_.lambda(j)));
        scale = std::max(scale, 1e-300);
        int unstable = 0;
        for (std::size_t j = 0; j < n; ++j) {
            const double re = problem_.lambda(j).real();
            if (std::abs(re) <= 1e-9 * scale)
                ++result_.freeModes;
            else if (re < 0)
                ++unstable;
            else
                branches_.push_back(j);
        }
        if (unstable)
            result_.notes.push_back("natural frequencies: " + std::to_string(unstable) +
                                    " eigenvalue(s) of K0 v = lambda M v are negative (negative restoring: the system "
                                    "is statically unstable in those modes), no natural frequency");
    }

    // Values of g_j(omega) = omega^2 - Re lambda_j(omega) on the grid, all branches at once.
    void sampleBranches() {
        g_.assign(static_cast<std::size_t>(problem_.size()), std::vector<double>(grid_.size()));
        for (std::size_t k = 0; k < grid_.size(); ++k) {
            evaluate(grid_[k], false);
            for (std::size_t j : branches_) g_[j][k] = grid_[k] * grid_[k] - problem_.lambda(j).real();
        }
    }

    // The mode of branch j at omega, from the eigenvectors there.
    NaturalMode modeAt(std::size_t j, double omega) {
        evaluate(omega, true);
        return evaluatedMode(j, omega);
    }

    // The mode of branch j from the eigenproblem last evaluated (with vectors), at omega.
    NaturalMode evaluatedMode(std::size_t j, double omega) const {
        NaturalMode mode;
        const Complex lambda = problem_.lambda(j);
        const VectorX v = problem_.shape(j);
        const VectorX kv = problem_.stiffness() * v;
        const double mm = v.dot(problem_.mass() * v), kk = v.dot(kv);
        mode.shape = v;
        mode.dampingRatio = mm > 0 && omega > 0 ? v.dot(problem_.damping() * v) / (2 * omega * mm) : 0.0;
        Eigen::Index at = 0;
        const VectorX share = v.cwiseProduct(kv) / kk;
        share.maxCoeff(&at);
        mode.dominantDof = labels_[static_cast<std::size_t>(at)];
        mode.energyShare = share(at);
        if (std::abs(lambda.imag()) > 1e-6 * std::abs(lambda))
            mode.note = "complex eigenvalue " + formatG(lambda.real(), 6) + (lambda.imag() < 0 ? " - " : " + ") +
                        formatG(std::abs(lambda.imag()), 6) + "i (unsymmetric K0 or M): root of its real part";
        return mode;
    }

    void constantRoot(std::size_t j) {
        const double omega = std::sqrt(problem_.lambda(j).real());
        NaturalMode mode = modeAt(j, omega);
        mode.frequency = omega;
        mode.iterations = 1;
        mode.converged = true;
        result_.modes.push_back(std::move(mode));
    }

    // A root outside the grid: estimated with A and B at the grid's end k, and said so.
    void outside(std::size_t j, std::size_t k, const std::string& note) {
        if (!problem_.evaluate(grid_[k], true)) return;  // no estimate, but the roots inside the grid stand
        NaturalMode mode = evaluatedMode(j, grid_[k]);
        mode.frequency = std::sqrt(std::max(0.0, problem_.lambda(j).real()));
        mode.note = note + (mode.note.empty() ? "" : "; " + mode.note);
        result_.modes.push_back(std::move(mode));
    }

    // A sign change of g_j between grid[k] and grid[k + 1]: the root by Brent's method.
    void bracketedRoot(std::size_t j, std::size_t k) {
        const double ga = g_[j][k], gb = g_[j][k + 1];
        int iterations = 0;
        double omega = ga == 0 ? grid_[k] : gb == 0 ? grid_[k + 1] : 0;
        if (ga != 0 && gb != 0) {
            bool failed = false;
            const auto gOf = [&](double w) {
                if (problem_.evaluate(w, false)) return w * w - problem_.lambda(j).real();
                failed = true;
                return 0.0;  // ends the search; reported below
            };
            omega = brent(gOf, grid_[k], grid_[k + 1], ga, gb, 1e-13 * grid_[k + 1], iterations);
            if (failed) throw SingularMass{omega};
        }
        NaturalMode mode = modeAt(j, omega);
        mode.iterations = iterations;
        mode.frequency = omega;
        mode.converged = true;
        result_.modes.push_back(std::move(mode));
    }

    void gridRoots(std::size_t j) {
        const std::vector<double>& gj = g_[j];
        // A grid that starts at 0 (every database has A(0)) has g_j(0) = -lambda_j(0) < 0: nothing lies below.
        if (gj.front() > 0)
            outside(j, 0,
                    "below the database's lowest frequency " + formatG(grid_.front(), 6) +
                        " rad/s; A(0) not available: frequency, shape and damping ratio estimated with the added "
                        "mass and damping at " +
                        formatG(grid_.front(), 6) + " rad/s");
        for (std::size_t k = 0; k + 1 < grid_.size(); ++k) {
            const double ga = gj[k], gb = gj[k + 1];
            const bool root = (ga <= 0 && gb > 0) || (ga >= 0 && gb < 0) || (k + 2 == grid_.size() && gb == 0);
            if (root) bracketedRoot(j, k);
        }
        if (gj.back() < 0)
            outside(j, grid_.size() - 1,
                    "above the database's highest frequency " + formatG(grid_.back(), 6) +
                        " rad/s: frequency, shape and damping ratio estimated with the added mass "
                        "and damping at " +
                        formatG(grid_.back(), 6) + " rad/s");
    }

    ModalProblem problem_;
    const std::vector<std::string>& labels_;
    const std::vector<double> grid_;
    NaturalFrequencies& result_;
    std::vector<std::size_t> branches_;
    std::vector<std::vector<double>> g_;
};

}  // namespace

NaturalFrequencies naturalFrequencies(const GlobalAssembler& assembler) {
    NaturalFrequencies result;
    if (assembler.maxOrder() > 2)
        result.notes.push_back("natural frequencies: orders above 2 are left out of K0 - omega^2 M");
    try {
        NaturalFrequencySearch(assembler, result).run();
    } catch (const SingularMass& s) {
        result.notes.push_back("natural frequencies: M + A(omega) is singular at omega = " + formatG(s.omega, 6) +
                               " rad/s (a DOF without mass?): no modes");
        result.modes.clear();
        return result;
    }
    std::stable_sort(result.modes.begin(), result.modes.end(),
                     [](const NaturalMode& a, const NaturalMode& b) { return a.frequency < b.frequency; });
    return result;
}

}  // namespace ofreq
