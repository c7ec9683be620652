#include "importers/wamit/HydrostaticFile.hpp"

#include <vector>

#include "importers/wamit/NumericFile.hpp"

namespace ofreq::import::wamit {

HydrostaticData readHydrostaticFile(const import::TextFile& f, int modes, const std::string& modesSource) {
    const NumericFile nf = readNumericFile(f, {3}, "I J Cbar(I,J)");
    HydrostaticData out;
    out.headerLines = nf.headerLines;
    out.cbar = MatrixX::Zero(modes, modes);
    std::vector<std::size_t> lineOf(static_cast<std::size_t>(modes) * modes, 0);
    for (const NumericRow& r : nf.rows) {
        const int i = nf.index(r, 0, "I"), j = nf.index(r, 1, "J");
        if (i > modes || j > modes)
            nf.fail(r, "found mode " + std::to_string(i > modes ? i : j) + ", expected at most " + modesSource);
        std::size_t& at = lineOf[static_cast<std::size_t>(i - 1) * modes + (j - 1)];
        if (at)
            nf.fail(r, "found (I,J) = (" + std::to_string(i) + "," + std::to_string(j) + ") again (first at line " +
                           std::to_string(at) + "), expected each mode pair once");
        at = r.line + 1;
        out.cbar(i - 1, j - 1) = r.v[2];
    }
    for (int i = 1; i <= modes; ++i)
        for (int j = 1; j <= modes; ++j)
            if (!lineOf[static_cast<std::size_t>(i - 1) * modes + (j - 1)])
                f.fail(nf.rows.back().line, "found no (I,J) = (" + std::to_string(i) + "," + std::to_string(j) +
                                                ") row, expected all " + std::to_string(modes * modes) +
                                                " mode pairs of " + modesSource + " (a truncated file?)");
    out.lines = std::move(lineOf);
    return out;
}

}  // namespace ofreq::import::wamit
