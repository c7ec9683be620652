#include "importers/wamit/FrequencyGrid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ofreq::import::wamit {

namespace {
std::string ordinal(std::size_t k) {
    return "the " + std::to_string(k + 1) + (k == 0 ? "st" : k == 1 ? "nd" : k == 2 ? "rd" : "th");
}
}  // namespace

FrequencyGrid makeFrequencyGrid(const import::TextFile& radiationFile, const RadiationData& radiation,
                                const import::TextFile& excitationFile, const ExcitationData& excitation,
                                const FrequencyColumn& column, const Scales& scales) {
    const std::size_t nf = radiation.blocks.size();
    std::vector<double> omega(nf);
    for (std::size_t k = 0; k < nf; ++k) {
        const RadiationBlock& b = radiation.blocks[k];
        omega[k] = column.omega(b.column, scales);
        if (!(std::isfinite(omega[k]) && omega[k] > 0))
            radiationFile.fail(b.firstLine, "found " + columnValueText(column, b.columnText) +
                                                ", expected a value that gives a positive, finite frequency");
        if (k < 2) continue;
        const bool up = omega[1] > omega[0];
        const bool columnUp = radiation.blocks[1].column > radiation.blocks[0].column;
        if ((omega[k] > omega[k - 1]) != up || omega[k] == omega[k - 1])
            radiationFile.fail(b.firstLine, "found " + columnValueText(column, b.columnText) + " after " +
                                                radiation.blocks[k - 1].columnText + " and " +
                                                radiation.blocks[k - 2].columnText + ", expected a monotonic grid (" +
                                                column.name() + "s strictly " +
                                                (columnUp ? "increasing" : "decreasing") + " like the first two)");
    }

    // The .3 must list the same grid in the same order.
    for (std::size_t k = 0; k < std::max(nf, excitation.blocks.size()); ++k) {
        if (k >= excitation.blocks.size())
            excitationFile.fail(excitation.blocks.back().lastLine,
                                "found " + std::to_string(excitation.blocks.size()) + " " + column.name() +
                                    "s, expected the " + std::to_string(nf) + " of " + radiationFile.name() +
                                    " (a truncated file, or the files of two runs?)");
        const ExcitationBlock& e = excitation.blocks[k];
        if (k >= nf)
            excitationFile.fail(e.firstLine, "found " + columnValueText(column, e.columnText) + ", " + ordinal(k) +
                                                 " " + column.name() + ", expected only the " + std::to_string(nf) +
                                                 " of " + radiationFile.name());
        const RadiationBlock& r = radiation.blocks[k];
        if (std::abs(e.column - r.column) > 1e-6 * std::abs(r.column))
            excitationFile.fail(e.firstLine, "found " + columnValueText(column, e.columnText) + " as " + ordinal(k) +
                                                 " " + column.name() + ", expected " + r.columnText + " as in " +
                                                 radiationFile.name() + ":" + std::to_string(r.firstLine + 1) +
                                                 ": the two files must hold the same grid");
    }

    FrequencyGrid g;
    g.fileOrderDecreasing = nf > 1 && omega[1] < omega[0];
    std::vector<std::size_t> order(nf);
    std::iota(order.begin(), order.end(), 0);
    if (g.fileOrderDecreasing) std::reverse(order.begin(), order.end());
    for (std::size_t k : order) {
        g.omega.push_back(omega[k]);
        g.radiationBlock.push_back(k);
        g.excitationBlock.push_back(k);
    }
    g.headingIndex.resize(excitation.headings.size());
    std::iota(g.headingIndex.begin(), g.headingIndex.end(), 0);
    std::sort(g.headingIndex.begin(), g.headingIndex.end(),
              [&](std::size_t a, std::size_t b) { return excitation.headings[a] < excitation.headings[b]; });
    for (std::size_t h : g.headingIndex) g.directions.push_back(excitation.headings[h]);
    if (column.iperout() == 1) {
        for (std::size_t k = 0; k < radiation.limits.size(); ++k) {
            const RadiationBlock& b = radiation.limits[k];
            int& limit = b.column < 0 ? g.zeroLimit : g.infiniteLimit;
            if (limit >= 0)
                radiationFile.fail(b.firstLine, "found " + columnValueText(column, b.columnText) + " after " +
                                                    radiation.limits[static_cast<std::size_t>(limit)].columnText +
                                                    ", expected one zero-frequency block (period -1)");
            limit = static_cast<int>(k);
        }
    }
    return g;
}

}  // namespace ofreq::import::wamit
