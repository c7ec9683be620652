#pragma once
#include "core/CrossProduct.hpp"
#include "model/CaseModel.hpp"

namespace ofreq {

// Seed eq. 4.1, about the body's referencePoint: with r = centreOfMass - referencePoint and S(r) the
// cross-product matrix (S(r) w = r x w),
//   [[m I, -m S(r)], [m S(r), I_G - m S(r) S(r)]]
// (kg, kg m, kg m^2), restricted to the body's DOFs in the body's order. With r = 0 it is the seed's
// diag(m, m, m) plus the inertia tensor.
MatrixX momentumMatrix(const Body& body);

}  // namespace ofreq
