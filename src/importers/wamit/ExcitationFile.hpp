#pragma once
// PREFIX.3 (diffraction) or PREFIX.2 (Haskind): wave excitation, one row per period, heading and mode,
//   PER BETA I Mod(Xbar_I) Pha(Xbar_I) Re(Xbar_I) Im(Xbar_I)
// BETA in degrees (the direction the waves travel, from +x towards +y), phases for exp(+i omega t) relative
// to the incident wave at the origin. The real and imaginary columns are used; Mod and Pha are not read.
#include <cstddef>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"
#include "importers/wamit/FrequencyColumn.hpp"
#include "importers/wamit/RadiationFile.hpp"

namespace ofreq::import::wamit {

struct ExcitationBlock : BlockOfRows {
    std::vector<VectorXc> xbar;                   // per heading (the order of ExcitationData::headings), N modes
    std::vector<std::vector<std::size_t>> lines;  // per heading, per mode: 1 + its line, 0 if absent
};

struct ExcitationData {
    int headerLines = 0;
    std::vector<double> headings;         // degrees, in file order (the same for every period)
    std::vector<ExcitationBlock> blocks;  // PER > 0, in file order
    std::size_t skippedLimitRows = 0;     // rows with PER <= 0 (none in WAMIT's own files)
};

// modes: N from the .1 file; modesSource names it for messages ("the 12 modes of rm3.1").
ExcitationData readExcitationFile(const import::TextFile& f, const FrequencyColumn& column, int modes,
                                  const std::string& modesSource);

}  // namespace ofreq::import::wamit
