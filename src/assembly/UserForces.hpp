#pragma once
// Seed section 2.4: the user forces of one body summed per derivative order.
#include <vector>

#include "model/CaseModel.hpp"

namespace ofreq {

struct UserForceSums {
    std::vector<MatrixX> reactive;  // [v]: nDof x nDof, eq. 2.7
    struct Cross {
        std::size_t linkedBody;
        std::vector<MatrixX> orders;  // [v]: nDof x nDof(linked), eq. 2.8
    };
    std::vector<Cross> cross;  // one per linked body
};

// Eq. 2.7 and 2.8, for orders 0..maxOrder (orders that no force gives are zero matrices).
UserForceSums sumUserForces(const Body& body, const CaseModel& model);

// Eq. 2.6 at frequency omega: the sum of the body's active forces (tabulated ones interpolated linearly, real and
// imaginary parts separately). out has the body's nDof rows.
void sumUserActive(const Body& body, double omega, Eigen::Ref<VectorXc> out);

}  // namespace ofreq
