#pragma once
// The cross-product matrix, shared by the momentum matrix (assembly) and the importers' mass-matrix splits.
#include "core/Types.hpp"

namespace ofreq {

// S(r) with S(r) w = r x w.
inline Matrix3 crossProductMatrix(const Vector3& r) {
    Matrix3 s;
    s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    return s;
}

}  // namespace ofreq
