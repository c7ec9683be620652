#include "importers/wamit/RadiationFile.hpp"

#include <algorithm>
#include <map>

#include "core/Text.hpp"
#include "importers/wamit/NumericFile.hpp"

namespace ofreq::import::wamit {

std::string columnValueText(const FrequencyColumn& column, const std::string& text) {
    std::string s = std::string(column.name()) + " " + text;
    if (*column.unit()) s += std::string(" ") + column.unit();
    return s;
}

// The readers hold dense arrays per block of rows (modes^2 entries per frequency in .1, modes per frequency and
// heading in .3) whatever rows are present. WAMIT omits only pairs that are zero, so that a real file has a fair
// share of each block's entries: a mode index far beyond what its rows could fill (a damaged or hostile file; one
// row "-0. 60000 1 ..." asks for two 60000 x 60000 matrices) is refused before anything is allocated.
void checkDenseStorage(const NumericFile& nf, const NumericRow& where, int modes, double entries,
                       const std::string& entriesText) {
    constexpr double floor = 1 << 20;  // any file may ask for this many entries (16-24 MB)
    constexpr double perRow = 64;      // and this many more per row it holds
    constexpr double limit = 1 << 28;  // and never more (6.4 GB: 300 modes at 2900 frequencies)
    const double allowed = std::min(limit, floor + perRow * static_cast<double>(nf.rows.size()));
    if (entries > allowed)
        nf.fail(where, "found modes up to " + std::to_string(modes) + " in " + std::to_string(nf.rows.size()) +
                           " rows (" + entriesText + " entries), expected at most " +
                           std::to_string(static_cast<long long>(allowed)) +
                           " (2^20 plus 64 per row, at most 2^28): a damaged file?");
}

void rejectNegativeColumn(const NumericFile& nf, const NumericRow& r, const FrequencyColumn& column,
                          const std::string& text) {
    if (r.v[0] < 0 && r.v[0] != -1)
        nf.fail(r, "found " + columnValueText(column, text) + ", expected a positive " + column.name() +
                       ", or -1 or 0 (WAMIT's zero- and infinite-frequency rows)");
}

BlockOfRows blockHead(const import::TextFile& f, const NumericFile& nf, const NumericRow& first,
                      const FrequencyColumn& column) {
    BlockOfRows b;
    b.column = first.v[0];
    b.columnText = quoteInput(f.fields(first.line)[0]);  // for messages
    b.firstLine = first.line;
    rejectNegativeColumn(nf, first, column, b.columnText);
    return b;
}

void checkBlockOnce(const NumericFile& nf, const NumericRow& first, const FrequencyColumn& column,
                    const BlockOfRows& head, std::map<double, std::size_t>& seen) {
    if (const auto it = seen.find(head.column); it != seen.end())
        nf.fail(first, "found " + columnValueText(column, head.columnText) + " again (its rows began at line " +
                           std::to_string(it->second + 1) + "), expected the rows of each " + column.name() +
                           " together, once");
    seen.emplace(head.column, first.line);
}

namespace {

std::string pairText(int i, int j) {
    return "(I,J) = (" + std::to_string(i) + "," + std::to_string(j) + ")";
}

std::string linesText(std::size_t a, std::size_t b) {
    return a == b ? "line " + std::to_string(a + 1) : "lines " + std::to_string(a + 1) + "-" + std::to_string(b + 1);
}

// Checks the largest mode index against what the run needs; names the line where it was found.
int checkModeCount(const NumericFile& nf, int largest, const NumericRow* where, int expectedModes,
                   const std::string& bodiesOption) {
    const std::string given = bodiesOption == "-body"
                                  ? "the body of -body"
                                  : "the " + std::to_string(expectedModes / 6) + " bodies of " + bodiesOption;
    if (expectedModes > 0 && largest != expectedModes)
        nf.fail(*where, "found modes up to " + std::to_string(largest) + ", expected " + std::to_string(expectedModes) +
                            " (6 per body for " + given + ")");
    if (largest % 6 != 0)
        nf.fail(*where, "found modes up to " + std::to_string(largest) +
                            ", expected a multiple of 6 (6 rigid-body modes per body; generalized modes are not "
                            "supported)");
    return largest;
}

}  // namespace

namespace {

const std::string layout = "PER I J Abar(I,J) Bbar(I,J)";

// The largest mode index I or J, and the row that holds it; every row with PER > 0 has all five fields.
const NumericRow* largestModeRow(const NumericFile& nf, int& largest) {
    const NumericRow* largestAt = nullptr;
    for (const NumericRow& r : nf.rows) {
        for (std::size_t k : {1, 2}) {
            const int m = nf.index(r, k, k == 1 ? "I" : "J");
            if (m > largest) largest = m, largestAt = &r;
        }
        if (r.v[0] > 0 && r.v.size() != 5)
            nf.fail(r, "found " + std::to_string(r.v.size()) + " fields, expected 5 (" + layout +
                           "): only the zero- and infinite-frequency rows (PER <= 0) may omit Bbar");
    }
    return largestAt;
}

// The rows of one period from row k on into b (Abar, Bbar and the line of each pair); returns the row after them.
std::size_t readPeriodRows(const NumericFile& nf, std::size_t k, int n, const FrequencyColumn& column,
                           RadiationBlock& b) {
    b.abar = MatrixX::Zero(n, n);
    b.bbar = MatrixX::Zero(n, n);
    b.lines.assign(static_cast<std::size_t>(n) * n, 0);
    for (; k < nf.rows.size() && nf.rows[k].v[0] == b.column; ++k) {
        const NumericRow& r = nf.rows[k];
        const int i = static_cast<int>(r.v[1]), j = static_cast<int>(r.v[2]);
        std::size_t& m = b.lines[static_cast<std::size_t>(i - 1) * n + (j - 1)];
        if (m)
            nf.fail(r, "found " + pairText(i, j) + " twice for " + columnValueText(column, b.columnText) +
                           ", expected each mode pair once");
        m = r.line + 1;
        b.abar(i - 1, j - 1) = r.v[3];
        if (r.v.size() == 5) b.bbar(i - 1, j - 1) = r.v[4];
        b.lastLine = r.line;
    }
    return k;
}

// Every block has the pairs of the first: a missing pair is a truncated or damaged file.
void checkSamePairs(const import::TextFile& f, const FrequencyColumn& column, RadiationData& out) {
    const int n = out.modes;
    const std::vector<std::size_t>& ref = out.blocks.front().lines;
    out.pairs = static_cast<std::size_t>(std::count_if(ref.begin(), ref.end(), [](std::size_t x) { return x > 0; }));
    for (std::size_t b = 1; b < out.blocks.size(); ++b) {
        const RadiationBlock& blk = out.blocks[b];
        for (std::size_t at = 0; at < ref.size(); ++at) {
            if ((ref[at] > 0) == (blk.lines[at] > 0)) continue;
            const int i = static_cast<int>(at / static_cast<std::size_t>(n)) + 1;
            const int j = static_cast<int>(at % static_cast<std::size_t>(n)) + 1;
            const std::string blockText =
                columnValueText(column, blk.columnText) + " (" + linesText(blk.firstLine, blk.lastLine) + ")";
            const std::string firstText = "the " + std::to_string(out.pairs) + " of the first " + column.name() + " (" +
                                          linesText(out.blocks[0].firstLine, out.blocks[0].lastLine) + ")";
            if (ref[at])
                f.fail(blk.lastLine, "found no " + pairText(i, j) + " row for " + blockText + ", expected " +
                                         firstText + " (a truncated or damaged file?)");
            f.fail(blk.lines[at] - 1, "found " + pairText(i, j) + " for " + blockText + ", expected only " + firstText);
        }
    }
}

}  // namespace

RadiationData readRadiationFile(const import::TextFile& f, const FrequencyColumn& column, int expectedModes,
                                const std::string& bodiesOption) {
    const NumericFile nf = readNumericFile(f, {4, 5}, layout);
    RadiationData out;
    out.headerLines = nf.headerLines;

    int largest = 0;
    const NumericRow* largestAt = largestModeRow(nf, largest);
    const int n = out.modes = checkModeCount(nf, largest, largestAt, expectedModes, bodiesOption);
    std::size_t blocks = 0;
    for (std::size_t k = 0; k < nf.rows.size(); ++k) blocks += k == 0 || nf.rows[k].v[0] != nf.rows[k - 1].v[0];
    checkDenseStorage(nf, *largestAt, n, static_cast<double>(n) * n * static_cast<double>(blocks),
                      std::to_string(n) + "^2 x " + std::to_string(blocks) + " frequency blocks");

    // Blocks of consecutive rows with one first-column value; each value once.
    std::map<double, std::size_t> seen;  // value -> first line of its block
    for (std::size_t k = 0; k < nf.rows.size();) {
        const NumericRow& first = nf.rows[k];
        RadiationBlock b;
        static_cast<BlockOfRows&>(b) = blockHead(f, nf, first, column);
        checkBlockOnce(nf, first, column, b, seen);
        k = readPeriodRows(nf, k, n, column, b);
        (b.column > 0 ? out.blocks : out.limits).push_back(std::move(b));
    }
    if (out.blocks.empty())
        throw InputError(
            {f.name(), 0, 0, ""},
            std::string("found only zero- and infinite-frequency rows, expected rows with ") + column.name() + " > 0");
    checkSamePairs(f, column, out);
    return out;
}

}  // namespace ofreq::import::wamit
