#include "dictionary/Lookup.hpp"

#include "core/NumberFormat.hpp"

namespace ofreq::dict {

std::string defaultText(double v) {
    return formatG(v, 10);
}

std::string defaultText(int v) {
    return std::to_string(v);
}

std::string defaultText(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + defaultText(v[i]);
    return s + ")";
}

void noteDefault(Log& log, const Dictionary& d, std::string_view key, const std::string& value, std::string_view unit) {
    std::string text = d.path() + ": " + std::string(key) + " not given, using the default " + value;
    if (!unit.empty()) text += " " + std::string(unit);
    log.note(std::move(text));
}

}  // namespace ofreq::dict
