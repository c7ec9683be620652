#pragma once
// From the 6N-mode WAMIT matrices to one hydroData per body: body b owns modes 6b+1..6b+6 (surge..yaw about
// its own XBODY origin, which is its referencePoint). The diagonal block (b, b) is the body's own database;
// the block (b, c), rows b's modes and columns c's modes, is its crossBody entry towards c (WAMIT gives both
// (b, c) and (c, b), so neither is a transpose of the other). All-zero cross blocks are left out.
#include <string>
#include <vector>

#include "hydro/HydroDatabase.hpp"
#include "importers/wamit/ExcitationFile.hpp"
#include "importers/wamit/FrequencyGrid.hpp"
#include "importers/wamit/HydrostaticFile.hpp"
#include "importers/wamit/RadiationFile.hpp"

namespace ofreq::import::wamit {

struct BodyLayout {
    std::vector<std::string> names;        // one per body
    std::vector<Vector3> referencePoints;  // global, m: each body's XBODY origin
};

// Dimensional databases (rho, g, ULEN as in Nondimensional.hpp). metadata: lines common to every database;
// each also gets its body number, modes and reference point.
// Every entry of the .1, .3 and .hst times its factor (Nondimensional.hpp) must be finite in SI units: a huge but
// finite Abar, Cbar or Xbar, or a huge rho or ULEN, overflows to inf. Throws InputError at the file and line of
// the first that does, naming the value, its factor and the keyword of constant/hydroData it was going to.
void checkFiniteInSI(const import::TextFile& radiationFile, const RadiationData& radiation,
                     const import::TextFile& excitationFile, const ExcitationData& excitation,
                     const import::TextFile& hydrostaticFile, const HydrostaticData& hydrostatics,
                     const FrequencyGrid& grid, const Scales& scales, const BodyLayout& layout);

std::vector<HydroDatabase> splitIntoBodies(const RadiationData& radiation, const ExcitationData& excitation,
                                           const HydrostaticData& hydrostatics, const FrequencyGrid& grid,
                                           const Scales& scales, const BodyLayout& layout,
                                           const std::vector<std::string>& metadata);

}  // namespace ofreq::import::wamit
