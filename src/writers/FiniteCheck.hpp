#pragma once
// Before anything reaches the case, every value a run would write is finite: what an output's execute checks.
#include <cmath>
#include <string>

#include "core/Errors.hpp"
#include "core/Types.hpp"
#include "model/CaseModel.hpp"

namespace ofreq {

// SolveError: a value that is not finite was found in `what` (of which body, point or absorber, and DOF or
// component) `at` (which frequency and direction, or sea state).
[[noreturn]] void notFinite(const std::string& what, double value, const std::string& at);

// " at <omega> rad/s, direction <direction> deg", for notFinite.
std::string atFrequency(double omega, double direction);

// The first entry of `values` (rows: DOFs or components, columns: directions) that is not finite, named by
// name(row), or nothing.
template <class Name>
void checkValues(const Eigen::Ref<const MatrixXc>& values, const CaseModel& model, double omega, Name name) {
    if (values.allFinite()) return;
    for (Eigen::Index j = 0; j < values.cols(); ++j)
        for (Eigen::Index i = 0; i < values.rows(); ++i) {
            const Complex z = values(i, j);
            if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
                notFinite(name(i), std::isfinite(z.real()) ? z.imag() : z.real(),
                          atFrequency(omega, model.control.directions[static_cast<std::size_t>(j)]));
        }
}

}  // namespace ofreq
