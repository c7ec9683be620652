#pragma once
// lookupOrDefault, as OpenFOAM's dictionary::lookupOrDefault: an optional keyword and its default in one call,
// which notes the default it took from the value actually used, so that the log cannot disagree with the code.
#include <string>
#include <string_view>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"

namespace ofreq::dict {

// How a default is written in its note: numbers as %.10g (0.07, 9.81, 3.3), a list of numbers as (a b c). A type
// of a higher module gives its own defaultText in its namespace, where lookupOrDefault finds it (argument-dependent
// lookup), as model/Quantity.hpp does.
std::string defaultText(double v);
std::string defaultText(int v);
std::string defaultText(const std::vector<double>& v);

// One note "<dictionary path>: <key> not given, using the default <value>", then " <unit>" when unit is not empty.
void noteDefault(Log& log, const Dictionary& d, std::string_view key, const std::string& value, std::string_view unit);

// The value of `key` in `d`, read by `read(const Entry&)` with that reader's own errors; when `d` has no `key`,
// `fallback`, with one note of it in `log` (noteDefault; `unit` follows the value, e.g. "degrees").
template <class T, class Read>
T lookupOrDefault(const Dictionary& d, std::string_view key, const T& fallback, Log& log, Read read,
                  std::string_view unit = {}) {
    if (const Entry* e = d.find(key)) return read(*e);
    noteDefault(log, d, key, defaultText(fallback), unit);
    return fallback;
}

}  // namespace ofreq::dict
