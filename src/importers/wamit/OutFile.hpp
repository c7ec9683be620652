#pragma once
// PREFIX.out, WAMIT's run log: the constants of the run that the numeric files leave out, read from its header
// (everything before "Output from WAMIT"):
//    Gravity:     9.81000                Length scale:        1.00000
//    Water depth:        infinite       Water density:     1025.00000      (density: later versions only)
//    XBODY =    0.0000 YBODY =    0.0000 ZBODY =    0.0000 PHIBODY =   0.0  (one per body, in body order)
//    Volumes (VOLX,VOLY,VOLZ):           97960.9      97961.0      97960.8
//    Center of Buoyancy (Xb,Yb,Zb):     0.788631     0.000000    -5.922808
// g in m/s^2, ULEN and the depth in m, XBODY (the body's origin in global coordinates, as the .pot gives it) in
// m; volumes and the centre of buoyancy are WAMIT's non-dimensional output like the .hst (units ULEN^3, ULEN).
// Every other line is left alone; a line that starts like one of these but does not hold its numbers is an
// error naming the line, what was found and what was expected.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import::wamit {

struct OutBody {
    Vector3 xbody = Vector3::Zero();  // XBODY YBODY ZBODY, m
    double phibody = 0;               // PHIBODY, degrees
    std::size_t line = 0;             // of XBODY (0-based)
    std::optional<Vector3> volumes;   // VOLX VOLY VOLZ, ULEN^3
    std::size_t volumesLine = 0;
    std::optional<Vector3> buoyancy;  // Xb Yb Zb, ULEN, body coordinates
};

struct OutFileData {
    double g = 0, ulen = 0;
    std::size_t gLine = 0;        // of "Gravity:" (0-based)
    std::optional<double> depth;  // m; empty: infinite
    std::size_t depthLine = 0;
    bool haveDepth = false;     // a "Water depth:" line was found
    std::optional<double> rho;  // "Water density:", kg/m^3, where printed
    std::size_t rhoLine = 0;
    std::vector<OutBody> bodies;
};

// Throws InputError (file, line, found, expected); a header without the Gravity line is an error too.
OutFileData readOutFile(const import::TextFile& f);

}  // namespace ofreq::import::wamit
