#pragma once
// The frequency and heading grid shared by PREFIX.1 and PREFIX.3: the same first-column values in the same
// order (within 1e-6 relative, the files' print precision), strictly monotonic, converted to rad/s and put in
// increasing order; headings put in increasing order.
#include <cstddef>
#include <vector>

#include "importers/TextFile.hpp"
#include "importers/wamit/ExcitationFile.hpp"
#include "importers/wamit/RadiationFile.hpp"

namespace ofreq::import::wamit {

struct FrequencyGrid {
    std::vector<double> omega;                 // rad/s, strictly increasing
    std::vector<std::size_t> radiationBlock;   // per omega: the RadiationData block
    std::vector<std::size_t> excitationBlock;  // per omega: the ExcitationData block
    std::vector<double> directions;            // degrees, strictly increasing
    std::vector<std::size_t> headingIndex;     // per direction: the ExcitationData heading
    bool fileOrderDecreasing = false;          // the files list frequencies from high to low (periods rising)
    // The zero- and infinite-frequency added mass: indices into RadiationData::limits, or -1. With periods in
    // the first column (IPEROUT 1), PER < 0 (WAMIT writes -1) is the infinite period, omega = 0, and PER = 0 the
    // zero period, omega -> infinity (WAMIT's convention for PER in the .pot file, which its numeric output
    // repeats; the tanker's rows confirm it: A(PER -1) is its longest period's A, A(PER 0) its shortest's).
    // Other first columns: not interpreted (-1), and the rows are skipped with a log line.
    int zeroLimit = -1, infiniteLimit = -1;
};

// Checks the .1 grid is strictly monotonic and that the .3 has the same grid; errors name the file and line.
FrequencyGrid makeFrequencyGrid(const import::TextFile& radiationFile, const RadiationData& radiation,
                                const import::TextFile& excitationFile, const ExcitationData& excitation,
                                const FrequencyColumn& column, const Scales& scales);

}  // namespace ofreq::import::wamit
