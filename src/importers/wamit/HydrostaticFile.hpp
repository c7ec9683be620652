#pragma once
// PREFIX.hst: hydrostatic and gravitational restoring, one row per mode pair,  I J Cbar(I,J).
// WAMIT writes every pair of the N modes (zeros included), so a missing pair is an error (a truncated file).
// The matrix already holds the gravitational terms of the body mass WAMIT was given; it is not symmetric in
// general (C46, C56).
#include <cstddef>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import::wamit {

struct HydrostaticData {
    int headerLines = 0;
    MatrixX cbar;                    // N x N, non-dimensional
    std::vector<std::size_t> lines;  // N x N row-major: 1 + the line of (I,J)
};

HydrostaticData readHydrostaticFile(const import::TextFile& f, int modes, const std::string& modesSource);

}  // namespace ofreq::import::wamit
