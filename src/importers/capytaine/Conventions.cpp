#include "importers/capytaine/Conventions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/NumberFormat.hpp"

namespace ofreq::import::capytaine {

double radiansToDegrees(double radians) {
    constexpr double pi = 3.141592653589793238462643383279502884;
    // No rounding to "nice" degrees: np.pi / 4 and np.pi / 2 come back as 45 and 90 exactly, np.pi / 6 as
    // 29.999999999999996 (the radians were rounded when they were written), which oFreq's grid tolerance
    // (docs/hydro-data.md) counts as 30.
    return radians * 180.0 / pi;
}

std::vector<std::size_t> increasingOrder(const std::vector<double>& values, const SourceLocation& where,
                                         const std::string& what) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    for (std::size_t k = 1; k < order.size(); ++k) {
        const double a = values[order[k - 1]], b = values[order[k]];
        if (b - a <= 1e-12 * std::max(std::abs(a), std::abs(b)))
            throw InputError(where, "found " + what + " " + formatNumber(b, 17) + " twice (entries " +
                                        std::to_string(std::min(order[k - 1], order[k]) + 1) + " and " +
                                        std::to_string(std::max(order[k - 1], order[k]) + 1) + "), expected each once");
    }
    return order;
}

}  // namespace ofreq::import::capytaine
