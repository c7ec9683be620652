#pragma once
// How the importers' messages, notes and metadata show a point: "(x y z)", each coordinate with `digits`
// significant digits (core/NumberFormat). One definition, so that every importer's log reads alike.
#include <string>

#include "core/NumberFormat.hpp"
#include "core/Types.hpp"

namespace ofreq::import {

inline std::string pointText(const Vector3& p, int digits = 10) {
    return "(" + formatNumber(p.x(), digits) + " " + formatNumber(p.y(), digits) + " " + formatNumber(p.z(), digits) +
           ")";
}

}  // namespace ofreq::import
