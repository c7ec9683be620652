#include "importers/wamit/NumericFile.hpp"

#include <cctype>
#include <cmath>
#include <string_view>

#include "core/Errors.hpp"
#include "core/Text.hpp"

namespace ofreq::import::wamit {

namespace {

std::string countsText(const std::vector<std::size_t>& counts) {
    std::string s;
    for (std::size_t k = 0; k < counts.size(); ++k) {
        if (k) s += k + 1 == counts.size() ? " or " : ", ";
        s += std::to_string(counts[k]);
    }
    return s;
}

// Whether a field that is not a number was meant as one (a damaged number: Fortran's 1.#INF, C's 0x1p3, 1e400
// beyond a double, NaN, Infinity): it starts like a number, or is a spelling of a non-finite value.
bool looksLikeNumber(std::string_view f) {
    std::size_t k = (!f.empty() && (f[0] == '+' || f[0] == '-')) ? 1 : 0;
    auto digit = [&](std::size_t j) { return j < f.size() && std::isdigit(static_cast<unsigned char>(f[j])); };
    if (digit(k) || (k < f.size() && f[k] == '.' && digit(k + 1))) return true;
    std::string word;
    for (std::size_t j = k; j < f.size() && word.size() < 9; ++j)
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(f[j])));
    return word == "nan" || word == "inf" || word == "infinity" || word.rfind("nan(", 0) == 0;
}

// WAMIT's NUMHDR=1 header line is text (" PER  I  J  Abar(I,J) ..."): a first line is taken for it only when its
// first field does not look like a number and the line holds a letter; a first row that is a damaged number row
// (a byte that breaks the first number) is an error, never a row silently dropped as a header.
bool isHeaderLine(std::string_view line, std::string_view firstField) {
    if (looksLikeNumber(firstField)) return false;
    for (char c : line)
        if (std::isalpha(static_cast<unsigned char>(c))) return true;
    return false;
}

}  // namespace

int NumericFile::index(const NumericRow& r, std::size_t field, const char* what, int max) const {
    const double x = r.v[field];
    if (!(x >= 1 && x <= max && x == std::floor(x)))
        fail(r, "found " + quoteInput(text->fields(r.line)[field]) + " as " + what + " (field " +
                    std::to_string(field + 1) + "), expected an integer from 1 to " + std::to_string(max));
    return static_cast<int>(x);
}

NumericFile readNumericFile(const import::TextFile& f, const std::vector<std::size_t>& fieldCounts,
                            const std::string& layout) {
    NumericFile out;
    out.text = &f;
    for (std::size_t i = 0; i < f.lines(); ++i) {
        const auto fields = f.fields(i);
        if (fields.empty()) continue;
        double first = 0;
        if (out.rows.empty() && out.headerLines == 0 && !import::parseNumber(fields[0], first)) {
            if (!isHeaderLine(f.line(i), fields[0]))
                f.fail(i, "found '" + quoteInput(fields[0]) + "' in field 1 of the first line, expected a number (" +
                              layout + ") or a header line of text (NUMHDR=1)");
            out.headerLines = 1;  // NUMHDR=1: WAMIT writes one header line
            continue;
        }
        bool countOk = false;
        for (std::size_t c : fieldCounts) countOk = countOk || fields.size() == c;
        if (!countOk)
            f.fail(i, "found " + std::to_string(fields.size()) + " fields, expected " + countsText(fieldCounts) + " (" +
                          layout + ")");
        out.rows.push_back({i, f.requireNumbers(i, 0, layout)});
    }
    if (out.rows.empty()) throw InputError({f.name(), 0, 0, ""}, "found no data lines, expected rows of " + layout);
    return out;
}

}  // namespace ofreq::import::wamit
