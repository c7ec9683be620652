#include "core/NumberFormat.hpp"

#include <charconv>

namespace ofreq {

namespace {

// to_chars with a precision is specified as printf's %.<precision>g (general) or %.<precision>e (scientific).
std::string printfForm(double x, std::chars_format form, int precision) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, form, precision);
    return std::string(buf, r.ptr);
}

}  // namespace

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

std::string formatG(double x, int precision) {
    return printfForm(x, std::chars_format::general, precision);
}

std::string formatE(double x, int precision) {
    return printfForm(x, std::chars_format::scientific, precision);
}

std::string formatShortest(double x) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    std::string s(buf, r.ptr);
    const std::size_t e = s.find('e');
    if (e == std::string::npos) return s;
    std::size_t digits = e + 1;
    if (s[digits] == '+')
        s.erase(digits, 1);
    else if (s[digits] == '-')
        ++digits;
    while (digits + 1 < s.size() && s[digits] == '0') s.erase(digits, 1);
    return s;
}

}  // namespace ofreq
