#pragma once
#include <string>

namespace ofreq {

// Appends x with `precision` significant digits in the shortest of fixed and scientific notation (like %g,
// through std::to_chars: no locale, no allocation beyond the string's own). -0 is written as 0.
void appendNumber(std::string& out, double x, int precision);
std::string formatNumber(double x, int precision);

}  // namespace ofreq
