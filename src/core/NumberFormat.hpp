#pragma once
#include <string>

namespace ofreq {

// The one number formatter of oFreq (through std::to_chars: no locale, no allocation beyond the string's own).

// Appends x with `precision` significant digits in the shortest of fixed and scientific notation (like %g).
// -0 is written as 0: the form of every number in an output file.
void appendNumber(std::string& out, double x, int precision);
std::string formatNumber(double x, int precision);

// x exactly as printf's %.<precision>g and %.<precision>e write it in the C locale (-0 keeps its sign): the form
// of numbers in messages and the log.
std::string formatG(double x, int precision);
std::string formatE(double x, int precision);

// x in the fewest digits that read back as x, its exponent without '+' and leading zeros (1e-8, 1e8, 0.25): a
// setting shown as a case file would give it.
std::string formatShortest(double x);

}  // namespace ofreq
