#include "writers/TimeName.hpp"

#include <algorithm>
#include <charconv>
#include <map>

#include "core/Errors.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {

std::string timeName(double omega, int precision) {
    if (omega == 0) return "0";
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, omega, std::chars_format::general, precision);
    return std::string(buf, r.ptr);
}

std::vector<std::string> frequencyFolderNames(const std::vector<double>& frequencies) {
    constexpr int first = 6, last = 12;
    std::vector<std::string> names(frequencies.size());
    // Rounding to p significant digits is monotonic, so increasing frequencies (the case's are) can only share a
    // name with their neighbour: one linear pass per precision. A map of a million names cost seconds.
    const bool increasing = std::is_sorted(frequencies.begin(), frequencies.end());
    const auto collision = [&](std::size_t i, double other) {
        throw InputError({"system/controlDict", 0, 0, "controlDict/frequencies"},
                         "found the frequencies " + formatG(other, 17) + " and " + formatG(frequencies[i], 17) +
                             ", which would both be written to the folder " + names[i] +
                             "; expected frequencies that differ in their first 12 significant digits");
    };
    for (int p = first; p <= last; ++p) {
        std::map<std::string, double> seen;
        bool unique = true;
        for (std::size_t i = 0; i < frequencies.size(); ++i) {
            names[i] = timeName(frequencies[i], p);
            if (increasing) {
                if (i == 0 || names[i] != names[i - 1]) continue;
                unique = false;
                if (p == last) collision(i, frequencies[i - 1]);
                break;
            }
            const auto [it, fresh] = seen.emplace(names[i], frequencies[i]);
            if (fresh) continue;
            unique = false;
            if (p == last) collision(i, it->second);
            break;
        }
        if (unique) return names;
    }
    return names;
}

}  // namespace ofreq
