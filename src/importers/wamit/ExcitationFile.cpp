#include "importers/wamit/ExcitationFile.hpp"

#include <map>

#include "core/Text.hpp"
#include "importers/wamit/NumericFile.hpp"
#include "importers/wamit/RadiationFile.hpp"

namespace ofreq::import::wamit {

namespace {

// The row with the largest mode index I, which must be the N of the .1 file.
const NumericRow& checkModeCount(const NumericFile& nf, int modes, const std::string& modesSource) {
    int largest = 0;
    const NumericRow* largestAt = nullptr;
    for (const NumericRow& r : nf.rows) {
        const int m = nf.index(r, 2, "I");
        if (m > largest) largest = m, largestAt = &r;
    }
    if (largest != modes)
        nf.fail(*largestAt, "found modes up to " + std::to_string(largest) + ", expected " + modesSource);
    return *largestAt;
}

// What the blocks read so far fix for the next: the headings of the first period, and the modes of its first
// heading. WAMIT writes the same headings in the same order, and the same modes, for every period.
class ExcitationReader {
public:
    ExcitationReader(const import::TextFile& f, const NumericFile& nf, const FrequencyColumn& column, int modes,
                     ExcitationData& out)
        : f_(f), nf_(nf), column_(column), modes_(modes), out_(out) {}

    // The period block from row k on; returns the row after it.
    std::size_t readPeriod(std::size_t k) {
        const NumericRow& first = nf_.rows[k];
        ExcitationBlock b;
        static_cast<BlockOfRows&>(b) = blockHead(f_, nf_, first, column_);
        if (b.column <= 0) {  // no excitation at the limits; skip such rows
            for (; k < nf_.rows.size() && nf_.rows[k].v[0] == b.column; ++k) ++out_.skippedLimitRows;
            return k;
        }
        checkBlockOnce(nf_, first, column_, b, seen_);
        const bool firstBlock = out_.blocks.empty();
        std::size_t h = 0;
        for (; k < nf_.rows.size() && nf_.rows[k].v[0] == b.column; ++h) k = readHeading(k, h, firstBlock, b);
        if (h != out_.headings.size())
            f_.fail(b.lastLine, "found " + std::to_string(h) + " headings for " + periodText(b) + ", expected the " +
                                    std::to_string(out_.headings.size()) +
                                    " of the first period (a truncated or damaged file?)");
        out_.blocks.push_back(std::move(b));
        return k;
    }

private:
    std::string periodText(const ExcitationBlock& b) const { return columnValueText(column_, b.columnText); }

    // Heading h of a period: in the first period a new heading, in the others the first period's h-th.
    void checkHeading(const NumericRow& hr, std::size_t h, bool firstBlock, const ExcitationBlock& b,
                      const std::string& betaText) {
        const double beta = hr.v[1];
        if (firstBlock) {
            for (std::size_t q = 0; q < out_.headings.size(); ++q)
                if (out_.headings[q] == beta)
                    nf_.fail(hr, "found heading " + betaText + " twice for " + periodText(b) +
                                     ", expected the rows of each heading together, once");
            out_.headings.push_back(beta);
            headingTexts_.push_back(betaText);
        } else if (h >= out_.headings.size() || out_.headings[h] != beta) {
            nf_.fail(hr, "found heading " + betaText + " for " + periodText(b) + ", expected " +
                             (h < out_.headings.size() ? "heading " + headingTexts_[h]
                                                       : "the next period (the first period has " +
                                                             std::to_string(out_.headings.size()) + " headings)") +
                             ", the headings of the first period in the same order");
        }
    }

    // The rows of heading h from row k on into b: Xbar_I from Re and Im, each mode once, the modes of the first
    // heading of the first period. Returns the row after them.
    std::size_t readHeading(std::size_t k, std::size_t h, bool firstBlock, ExcitationBlock& b) {
        const NumericRow& hr = nf_.rows[k];
        const double beta = hr.v[1];
        const std::string betaText = quoteInput(f_.fields(hr.line)[1]);
        checkHeading(hr, h, firstBlock, b, betaText);
        VectorXc x = VectorXc::Zero(modes_);
        std::vector<std::size_t> modeLines(static_cast<std::size_t>(modes_), 0);
        for (; k < nf_.rows.size() && nf_.rows[k].v[0] == b.column && nf_.rows[k].v[1] == beta; ++k) {
            const NumericRow& r = nf_.rows[k];
            const int i = static_cast<int>(r.v[2]);
            if (modeLines[i - 1])
                nf_.fail(r, "found mode " + std::to_string(i) + " twice for " + periodText(b) + " heading " + betaText +
                                ", expected each mode once");
            modeLines[i - 1] = r.line + 1;
            x(i - 1) = Complex(r.v[5], r.v[6]);
            b.lastLine = r.line;
        }
        checkModeSet(modeLines, b, betaText);
        b.xbar.push_back(std::move(x));
        b.lines.push_back(std::move(modeLines));
        return k;
    }

    void checkModeSet(const std::vector<std::size_t>& modeLines, const ExcitationBlock& b,
                      const std::string& betaText) {
        if (modeLinesFirst_.empty()) modeLinesFirst_ = modeLines;
        for (int i = 1; i <= modes_; ++i)
            if ((modeLinesFirst_[i - 1] > 0) != (modeLines[i - 1] > 0))
                f_.fail(modeLines[i - 1] ? modeLines[i - 1] - 1 : b.lastLine,
                        std::string(modeLines[i - 1] ? "found" : "found no") + " mode " + std::to_string(i) + " for " +
                            periodText(b) + " heading " + betaText + ", expected the " +
                            "modes of the first period and heading (line " + std::to_string(nf_.rows.front().line + 1) +
                            ") (a truncated or damaged file?)");
    }

    const import::TextFile& f_;
    const NumericFile& nf_;
    const FrequencyColumn& column_;
    const int modes_;
    ExcitationData& out_;
    std::map<double, std::size_t> seen_;       // value -> first line of its block
    std::vector<std::size_t> modeLinesFirst_;  // the mode set of the first heading of the first period
    std::vector<std::string> headingTexts_;    // the headings of the first period as written
};

}  // namespace

ExcitationData readExcitationFile(const import::TextFile& f, const FrequencyColumn& column, int modes,
                                  const std::string& modesSource) {
    const NumericFile nf = readNumericFile(f, {7}, "PER BETA I Mod(Xi) Pha(Xi) Re(Xi) Im(Xi)");
    ExcitationData out;
    out.headerLines = nf.headerLines;

    const NumericRow& largestAt = checkModeCount(nf, modes, modesSource);
    std::size_t groups = 0;  // (period, heading) blocks of rows: one vector of `modes` each
    for (std::size_t k = 0; k < nf.rows.size(); ++k)
        groups += k == 0 || nf.rows[k].v[0] != nf.rows[k - 1].v[0] || nf.rows[k].v[1] != nf.rows[k - 1].v[1];
    checkDenseStorage(nf, largestAt, modes, static_cast<double>(modes) * static_cast<double>(groups),
                      std::to_string(modes) + " x " + std::to_string(groups) + " period-heading blocks");

    ExcitationReader reader(f, nf, column, modes, out);
    for (std::size_t k = 0; k < nf.rows.size();) k = reader.readPeriod(k);
    if (out.blocks.empty())
        throw InputError({f.name(), 0, 0, ""}, std::string("found no rows with ") + column.name() + " > 0, expected " +
                                                   "the excitation at the periods of the radiation file");
    return out;
}

}  // namespace ofreq::import::wamit
