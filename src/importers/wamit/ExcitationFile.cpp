#include "importers/wamit/ExcitationFile.hpp"

#include <map>

#include "core/Text.hpp"
#include "importers/wamit/NumericFile.hpp"
#include "importers/wamit/RadiationFile.hpp"

namespace ofreq::import::wamit {

ExcitationData readExcitationFile(const import::TextFile& f, const FrequencyColumn& column, int modes,
                                  const std::string& modesSource) {
    const std::string layout = "PER BETA I Mod(Xi) Pha(Xi) Re(Xi) Im(Xi)";
    const NumericFile nf = readNumericFile(f, {7}, layout);
    ExcitationData out;
    out.headerLines = nf.headerLines;

    int largest = 0;
    const NumericRow* largestAt = nullptr;
    for (const NumericRow& r : nf.rows) {
        const int m = nf.index(r, 2, "I");
        if (m > largest) largest = m, largestAt = &r;
    }
    if (largest != modes)
        nf.fail(*largestAt, "found modes up to " + std::to_string(largest) + ", expected " + modesSource);
    std::size_t groups = 0;  // (period, heading) blocks of rows: one vector of `modes` each
    for (std::size_t k = 0; k < nf.rows.size(); ++k)
        groups += k == 0 || nf.rows[k].v[0] != nf.rows[k - 1].v[0] || nf.rows[k].v[1] != nf.rows[k - 1].v[1];
    checkDenseStorage(nf, *largestAt, modes, static_cast<double>(modes) * static_cast<double>(groups),
                      std::to_string(modes) + " x " + std::to_string(groups) + " period-heading blocks");

    std::map<double, std::size_t> seen;
    std::vector<std::size_t> modeLinesFirst;  // the mode set of the first heading of the first period
    std::vector<std::string> headingTexts;
    for (std::size_t k = 0; k < nf.rows.size();) {
        const NumericRow& first = nf.rows[k];
        const double value = first.v[0];
        const std::string text = quoteInput(f.fields(first.line)[0]);  // for messages
        rejectNegativeColumn(nf, first, column, text);
        if (value <= 0) {  // no excitation at the limits; skip such rows
            for (; k < nf.rows.size() && nf.rows[k].v[0] == value; ++k) ++out.skippedLimitRows;
            continue;
        }
        if (const auto it = seen.find(value); it != seen.end())
            nf.fail(first, "found " + columnValueText(column, text) + " again (its rows began at line " +
                               std::to_string(it->second + 1) + "), expected the rows of each " + column.name() +
                               " together, once");
        seen.emplace(value, first.line);
        ExcitationBlock b;
        b.column = value;
        b.columnText = text;
        b.firstLine = first.line;
        const bool firstBlock = out.blocks.empty();
        std::size_t h = 0;
        while (k < nf.rows.size() && nf.rows[k].v[0] == value) {
            const NumericRow& hr = nf.rows[k];
            const double beta = hr.v[1];
            const std::string betaText = quoteInput(f.fields(hr.line)[1]);
            if (firstBlock) {
                for (std::size_t q = 0; q < out.headings.size(); ++q)
                    if (out.headings[q] == beta)
                        nf.fail(hr, "found heading " + betaText + " twice for " + columnValueText(column, text) +
                                        ", expected the rows of each heading together, once");
                out.headings.push_back(beta);
                headingTexts.push_back(betaText);
            } else if (h >= out.headings.size() || out.headings[h] != beta) {
                nf.fail(hr, "found heading " + betaText + " for " + columnValueText(column, text) + ", expected " +
                                (h < out.headings.size() ? "heading " + headingTexts[h]
                                                         : "the next period (the first period has " +
                                                               std::to_string(out.headings.size()) + " headings)") +
                                ", the headings of the first period in the same order");
            }
            VectorXc x = VectorXc::Zero(modes);
            std::vector<std::size_t> modeLines(static_cast<std::size_t>(modes), 0);
            for (; k < nf.rows.size() && nf.rows[k].v[0] == value && nf.rows[k].v[1] == beta; ++k) {
                const NumericRow& r = nf.rows[k];
                const int i = static_cast<int>(r.v[2]);
                if (modeLines[i - 1])
                    nf.fail(r, "found mode " + std::to_string(i) + " twice for " + columnValueText(column, text) +
                                   " heading " + betaText + ", expected each mode once");
                modeLines[i - 1] = r.line + 1;
                x(i - 1) = Complex(r.v[5], r.v[6]);
                b.lastLine = r.line;
            }
            if (modeLinesFirst.empty()) modeLinesFirst = modeLines;
            for (int i = 1; i <= modes; ++i)
                if ((modeLinesFirst[i - 1] > 0) != (modeLines[i - 1] > 0))
                    f.fail(modeLines[i - 1] ? modeLines[i - 1] - 1 : b.lastLine,
                           std::string(modeLines[i - 1] ? "found" : "found no") + " mode " + std::to_string(i) +
                               " for " + columnValueText(column, text) + " heading " + betaText + ", expected the " +
                               "modes of the first period and heading (line " +
                               std::to_string(nf.rows.front().line + 1) + ") (a truncated or damaged file?)");
            b.xbar.push_back(std::move(x));
            b.lines.push_back(std::move(modeLines));
            ++h;
        }
        if (h != out.headings.size())
            f.fail(b.lastLine, "found " + std::to_string(h) + " headings for " + columnValueText(column, text) +
                                   ", expected the " + std::to_string(out.headings.size()) +
                                   " of the first period (a truncated or damaged file?)");
        out.blocks.push_back(std::move(b));
    }
    if (out.blocks.empty())
        throw InputError({f.name(), 0, 0, ""}, std::string("found no rows with ") + column.name() + " > 0, expected " +
                                                   "the excitation at the periods of the radiation file");
    return out;
}

}  // namespace ofreq::import::wamit
