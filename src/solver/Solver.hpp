#pragma once
// Seed section 7: the solution of the equation of motion [F_React] X = [F_Active] (eq. 7.3), without forming
// the inverse (eq. 7.1): one LU factorisation with partial pivoting per frequency, every wave direction solved
// against it. The seed's determinant test (eq. 7.2) is replaced by two measures (docs/mathematics.md, section 7):
// the reciprocal condition number of the row- and column-equilibrated matrix, so that mixed units (N/m beside
// N m/rad) do not dominate, and the componentwise condition of the solution with respect to the individual
// coefficient terms, which sees what equilibration hides: terms that cancel (mass against stiffness at an
// undamped resonance).
#include <Eigen/LU>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace ofreq {

struct SolverLimits {
    double singular = 1e-14;       // rcond below this: error
    double warn = 1e-8;            // rcond below this: warning in the log
    double conditionWarn = 1e8;    // componentwise condition above this: warning in the log
    double conditionError = 1e14;  // componentwise condition above this: error
};

struct Solution {
    MatrixXc x;        // n x nDirections
    double rcond = 0;  // estimate of the reciprocal 1-norm condition number of the scaled matrix
    // Largest normwise backward error over the directions, |A x - b| / (|A| |x| + |b|) in the infinity norm:
    // round-off level (~1e-16) when the solve is sound.
    double backwardError = 0;
    // || |A^-1| E xbar ||_inf / ||xbar||_inf, E = sum_t |A_t| the sum of the magnitudes of the coefficient terms
    // and xbar_i the largest |x_i| over the directions (estimated; docs/mathematics.md section 7): with one
    // direction, the componentwise condition of x = A^-1 b with respect to the terms. 0 for a zero solution.
    double condition = 0;
    // The DOFs (labels) whose motions the condition comes from, most sensitive first.
    std::vector<std::string> sensitiveDofs;
};

// `labels` names the global rows (body:dof) in messages; `omega` names the frequency. `termMagnitude` is
// E = sum_t |A_t| over the terms A_t whose sum is `reactive` (every K_v (i omega)^v of every user force, the
// momentum matrix and every hydrodynamic term, entry by entry). Throws SolveError for a singular system, naming
// the DOFs whose rows (or columns) are all zero or whose terms cancel, and for a condition above the error limit.
Solution solveEquationOfMotion(const MatrixXc& reactive, const MatrixX& termMagnitude, const MatrixXc& active,
                               const std::vector<std::string>& labels, double omega, const SolverLimits& limits = {});

// The same with E = |reactive| (a single term per entry): the condition is then Skeel's cond(A, x).
Solution solveEquationOfMotion(const MatrixXc& reactive, const MatrixXc& active, const std::vector<std::string>& labels,
                               double omega, const SolverLimits& limits = {});

// The log's warnings for a solution at `omega` that is ill-conditioned (rcond below limits.warn) or sensitive to
// its coefficients (condition above limits.conditionWarn), each quoting the limit it passed; none for a sound one.
std::vector<std::string> conditionWarnings(const Solution& s, double omega, const SolverLimits& limits = {});

// || |A^-1| g ||_inf for g >= 0, with A = diag(rowScale)^-1 S diag(colScale)^-1 and `lu` the factorisation of
// S: Hager's estimator as refined by Higham (LAPACK xLACN2) on diag(g) A^-H, whose 1-norm it is; a handful of
// solves, no inverse. `row` receives the component (row of |A^-1| g) at which the estimate is attained, and
// `rows` an estimate of each component (a lower bound on it).
double estimateAbsInverseTimes(const Eigen::PartialPivLU<MatrixXc>& lu, const VectorX& rowScale,
                               const VectorX& colScale, const VectorX& g, Eigen::Index& row, VectorX& rows);

}  // namespace ofreq
