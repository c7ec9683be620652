#include "core/NumberFormat.hpp"

#include <charconv>

namespace ofreq {

void appendNumber(std::string& out, double x, int precision) {
    if (x == 0) x = 0.0;  // drops the sign of -0
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, precision);
    out.append(buf, r.ptr);
}

std::string formatNumber(double x, int precision) {
    std::string s;
    appendNumber(s, x, precision);
    return s;
}

}  // namespace ofreq
