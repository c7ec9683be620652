#include "waves/Spectrum.hpp"

#include <cmath>
#include <stdexcept>

#include "core/NumberFormat.hpp"

namespace ofreq::waves {

double Spectrum::peakPeriod() const {
    return peakFrequency() > 0 ? 2 * detail::pi / peakFrequency() : 0;
}

namespace detail {

std::string num(double v) {
    return formatG(v, 6);
}

void require(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("waves::Spectrum: ") + what);
}

bool positive(double v) {
    return std::isfinite(v) && v > 0;
}

}  // namespace detail

}  // namespace ofreq::waves
