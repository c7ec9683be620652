#pragma once
// The Force Control File (-frc FILE), in WAMIT's alternative form 2 (IALTFRC=2) or 1, read as Fortran's
// list-directed input does (a record may continue on the next lines; text after a record's values is a
// comment):
//   header line
//   IOPTN(1..9)
//   RHO
//   XCG YCG ZCG                         one triple per body, in body coordinates (about the body's XBODY origin)
//   IMASS     then, if 1, EXMASS: 6N rows of 6N numbers (kg, kg m, kg m^2)
//   IDAMP     then, if 1, EXDAMP: 6N rows of 6N numbers (N s/m, N s, N m s)
//   ISTIF     then, if 1, EXSTIF: 6N rows of 6N numbers (N/m, N, N m)
//   NBETAH ... NFIELD ...               (not read)
// The matrices are dimensional. Alternative form 1 (WAMIT's default) holds per body VCG and the 3x3 radii of
// gyration XPRDCT, the mass being rho times the displaced volume, and no external matrices; it is read for its
// layout, and the mass matrix WAMIT computed from it comes from the .mmx file (MassMatrixFile.hpp).
#include <cstddef>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"
#include "importers/wamit/RunConfig.hpp"

namespace ofreq::import::wamit {

struct ForceControl {
    int form = 2;
    std::string formSource;  // why this form was taken, for the log
    double rho = 0;
    std::vector<Vector3> cg;  // per body, body coordinates
    struct Matrix {
        MatrixX value;                                          // 6N x 6N, empty when the flag was 0
        std::size_t flagLine = 0, firstLine = 0, lastLine = 0;  // 0-based
        std::vector<std::size_t> rowLines;                      // where each row begins
    };
    Matrix mass, damping, stiffness;  // form 2
    std::vector<double> vcg;          // form 1, per body
    std::vector<Matrix3> radii;       // form 1, per body: XPRDCT, m
    std::size_t rhoLine = 0, cgLine = 0;
    std::string massName = "EXMASS";  // how messages call the mass matrix
};

// bodies: N from the numeric files. IALTFRC is taken from the configuration when it is set there; otherwise
// the layout decides (a one-number record after RHO/VCG and one more record is IMASS: form 2).
ForceControl readForceControlFile(const import::TextFile& f, int bodies, const RunConfig& config);

}  // namespace ofreq::import::wamit
