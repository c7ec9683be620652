#include "assembly/MomentumMatrix.hpp"

namespace ofreq {

MatrixX momentumMatrix(const Body& body) {
    const Vector3 r = body.centreOfMass - body.referencePoint;
    const Matrix3 s = crossProductMatrix(r);
    const double m = body.mass;
    Matrix6 full;
    full.topLeftCorner<3, 3>() = m * Matrix3::Identity();
    full.topRightCorner<3, 3>() = -m * s;
    full.bottomLeftCorner<3, 3>() = m * s;
    full.bottomRightCorner<3, 3>() = body.inertia - m * s * s;
    const auto n = static_cast<Eigen::Index>(body.dofs.size());
    MatrixX out(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            out(i, j) = full(dofIndex(body.dofs[static_cast<std::size_t>(i)]),
                             dofIndex(body.dofs[static_cast<std::size_t>(j)]));
    return out;
}

}  // namespace ofreq
