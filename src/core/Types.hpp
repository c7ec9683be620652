#pragma once
// One header of aliases for the Eigen and complex types used throughout oFreq. Eigen/Core only (matrices and
// their arithmetic): a file that factorises (Eigen/LU), solves an eigenproblem (Eigen/Eigenvalues) or takes a
// cross product (Eigen/Geometry) includes that module itself, which keeps the other files' build short.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace ofreq {

using Complex = std::complex<double>;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using MatrixX = Eigen::MatrixXd;
using VectorX = Eigen::VectorXd;
using MatrixXc = Eigen::MatrixXcd;
using VectorXc = Eigen::VectorXcd;

}  // namespace ofreq
