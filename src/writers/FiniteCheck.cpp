#include "writers/FiniteCheck.hpp"

#include "core/NumberFormat.hpp"

namespace ofreq {

void notFinite(const std::string& what, double value, const std::string& at) {
    std::string shown = std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
    throw SolveError("found a value that is not finite (" + shown + ") in " + what + at +
                     ", expected finite results: the result overflows the range of double precision (a high "
                     "derivative order at a high frequency, a point far from its body, a response at an undamped "
                     "resonance?); nothing was written");
}

std::string atFrequency(double omega, double direction) {
    return " at " + formatNumber(omega, 10) + " rad/s, direction " + formatNumber(direction, 10) + " deg";
}

}  // namespace ofreq
