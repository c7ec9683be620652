#pragma once
// The .mmx file WAMIT writes next to the Force Control File (FRC.mmx): per body its volumes, centres of buoyancy
// and gravity, and the mass matrix it used, "Normalized mass matrix: I J MASS(I,J)/RHO", sparse, about the body's
// XBODY origin. Needed for alternative form 1, whose mass (rho times the displaced volume) the numeric files do
// not carry. The matrix is non-dimensional like the added mass: M_ij = Mbar_ij rho L^k, k = 3 + n(i, j).
#include <cstddef>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import::wamit {

struct MassMatrixData {
    double g = 0, ulen = 0;               // as printed in its header (0 when absent)
    std::vector<MatrixX> mbar;            // per body, 6x6, MASS(I,J)/RHO
    std::vector<Vector3> cg;              // per body, "Center of Gravity" (body coordinates)
    std::vector<std::size_t> matrixLine;  // per body, the line of "Normalized mass matrix" (0-based)
};

MassMatrixData readMassMatrixFile(const import::TextFile& f, int bodies);

}  // namespace ofreq::import::wamit
