#include "importers/TextFile.hpp"

#include <charconv>
#include <cmath>
#include <new>

#include "core/RegularFile.hpp"
#include "core/Text.hpp"

namespace ofreq::import {

bool parseNumber(std::string_view f, double& value) {
    if (f.empty()) return false;
    char buf[64];
    if (f.size() >= sizeof buf) return false;
    const std::size_t start = f[0] == '+' ? 1 : 0;
    if (start == 1 && f.size() > 1 && (f[1] == '+' || f[1] == '-')) return false;  // "+-5": one sign at most
    std::size_t n = 0;
    for (std::size_t i = start; i < f.size(); ++i) buf[n++] = (f[i] == 'D' || f[i] == 'd') ? 'e' : f[i];
    const auto r = std::from_chars(buf, buf + n, value);
    return r.ec == std::errc() && r.ptr == buf + n && n > 0;
}

TextFile::TextFile(const std::filesystem::path& path, std::string displayName) : name_(std::move(displayName)) {
    try {
        text_ = readRegularFile(path, name_, {name_, 0, 0, ""});
        lines_ = splitLines(text_);
    } catch (const std::bad_alloc&) {
        text_.clear();
        text_.shrink_to_fit();  // room for the message
        throw InputError({name_, 0, 0, ""}, "out of memory while reading " + quoteInput(name_));
    }
}

std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    std::size_t start = i;
    const std::size_t n = text.size();
    for (; i < n; ++i) {
        if (text[i] != '\n' && text[i] != '\r') continue;
        lines.push_back(text.substr(start, i - start));
        if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
        start = i + 1;
    }
    if (start < n) lines.push_back(text.substr(start));
    return lines;
}

std::vector<std::string_view> splitFields(std::string_view l) {
    std::vector<std::string_view> out;
    std::size_t k = 0;
    while (k < l.size()) {
        while (k < l.size() && (l[k] == ' ' || l[k] == '\t' || l[k] == ',')) ++k;
        const std::size_t start = k;
        while (k < l.size() && l[k] != ' ' && l[k] != '\t' && l[k] != ',') ++k;
        if (k > start) out.push_back(l.substr(start, k - start));
    }
    return out;
}

std::vector<std::string_view> TextFile::fields(std::size_t i) const {
    return splitFields(lines_[i]);
}

double TextFile::finiteField(std::size_t i, std::string_view field, std::size_t k, const std::string& what) const {
    double v = 0;
    if (!parseNumber(field, v) || !std::isfinite(v))
        fail(i, "found '" + quoteInput(field) + "' in field " + std::to_string(k + 1) + ", expected a finite number (" +
                    what + ")");
    return v;
}

bool TextFile::numbers(std::size_t i, std::vector<double>& out) const {
    out.clear();
    for (std::string_view f : fields(i)) {
        double v;
        if (!parseNumber(f, v)) return false;
        out.push_back(v);
    }
    return true;
}

std::vector<double> TextFile::requireNumbers(std::size_t i, std::size_t expected, const std::string& what) const {
    const auto fs = fields(i);
    if (expected > 0 && fs.size() != expected)
        fail(i, "found " + std::to_string(fs.size()) + " fields, expected " + std::to_string(expected) + " (" + what +
                    ")");
    std::vector<double> out;
    out.reserve(fs.size());
    for (std::size_t k = 0; k < fs.size(); ++k) out.push_back(finiteField(i, fs[k], k, what));
    return out;
}

void TextFile::fail(std::size_t i, const std::string& message) const {
    const int line = static_cast<int>(i) + 1;
    throw InputError({name_, line, line, ""}, message);
}

}  // namespace ofreq::import
