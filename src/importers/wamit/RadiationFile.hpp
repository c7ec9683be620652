#pragma once
// PREFIX.1: added mass and damping, one row per period and mode pair,  PER I J Abar(I,J) Bbar(I,J).
// WAMIT writes only the pairs that are not zero by symmetry, the same pairs for every period; a pair not
// written is zero. The zero- and infinite-frequency rows (PER <= 0; -1 and 0 when the column holds periods)
// carry Abar only; they are kept apart (`limits`); FrequencyGrid says which is omega = 0 and which infinity.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "importers/TextFile.hpp"
#include "importers/wamit/FrequencyColumn.hpp"
#include "importers/wamit/NumericFile.hpp"

namespace ofreq::import::wamit {

// A block of consecutive rows with one first-column value (.1: one period; .3: one period, all headings).
struct BlockOfRows {
    double column = 0;                        // the first column, as written
    std::string columnText;                   // its text, for messages
    std::size_t firstLine = 0, lastLine = 0;  // 0-based
};

struct RadiationBlock : BlockOfRows {
    MatrixX abar, bbar;              // N x N, non-dimensional, rows I (force), columns J (motion)
    std::vector<std::size_t> lines;  // N x N row-major: 1 + the line of (I,J), 0 if absent
};

struct RadiationData {
    int headerLines = 0;
    int modes = 0;                       // N, the largest I or J: 6 per body
    std::vector<RadiationBlock> blocks;  // PER > 0, in file order
    std::vector<RadiationBlock> limits;  // PER <= 0 (Abar only)
    std::size_t pairs = 0;               // (I,J) entries in each block
};

// expectedModes > 0: the mode count must be exactly that (6 x the bodies named on the command line, by
// bodiesOption, the option as the user typed it: -bodies or -body); otherwise any multiple of 6. Errors name the
// file and line.
RadiationData readRadiationFile(const import::TextFile& f, const FrequencyColumn& column, int expectedModes,
                                const std::string& bodiesOption = "-bodies");

// "period 1.05 s", "frequency 0.2 rad/s": a first-column value as the messages and the log show it.
std::string columnValueText(const FrequencyColumn& column, const std::string& text);

// The readers hold dense arrays per block of rows (modes^2 entries per frequency in .1, modes per frequency and
// heading in .3) whatever rows are present. WAMIT omits only entries that are zero, so that a real file fills a
// fair share of what it asks for: `entries` beyond 2^20 plus 64 per row, or beyond 2^28 (a mode index no real
// file of this size has; one row "-0. 60000 1 ..." asks for two 60000 x 60000 matrices) is an error at `where`,
// before anything is allocated.
void checkDenseStorage(const NumericFile& nf, const NumericRow& where, int modes, double entries,
                       const std::string& entriesText);

// WAMIT marks the zero- and infinite-frequency rows with a first column of -1 and 0 (whatever IPEROUT is); any
// other value below zero is damaged data, an error naming the line (`text` is the value as the messages show it).
void rejectNegativeColumn(const NumericFile& nf, const NumericRow& r, const FrequencyColumn& column,
                          const std::string& text);

// The head of the block that starts at row `first`: its first-column value and text, checked by
// rejectNegativeColumn.
BlockOfRows blockHead(const import::TextFile& f, const NumericFile& nf, const NumericRow& first,
                      const FrequencyColumn& column);

// A block's value may stand once in a file (`seen`: value -> first line of its block): WAMIT writes the rows of
// each period together; the same value again is a damaged or concatenated file, an error naming both lines.
void checkBlockOnce(const NumericFile& nf, const NumericRow& first, const FrequencyColumn& column,
                    const BlockOfRows& head, std::map<double, std::size_t>& seen);

}  // namespace ofreq::import::wamit
