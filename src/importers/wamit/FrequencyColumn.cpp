#include "importers/wamit/FrequencyColumn.hpp"

#include <cmath>
#include <utility>

#include "core/Errors.hpp"
#include "core/Text.hpp"

namespace ofreq::import::wamit {

namespace {
constexpr double pi = 3.141592653589793238462643383279502884;
}  // namespace

FrequencyColumn::FrequencyColumn(int iperout, std::string source) : iperout_(iperout), source_(std::move(source)) {}

namespace {

// WAMIT's IPEROUT: what the first column of the numeric files holds (1 periods, 2 frequencies, 3 infinite-depth
// wavenumbers K L), named and with its unit as the messages show it.
struct ColumnKind {
    const char* name;
    const char* unit;
};
ColumnKind columnKind(int iperout) {
    if (iperout == 2) return {"frequency", "rad/s"};
    if (iperout == 3) return {"wavenumber K L", ""};
    return {"period", "s"};
}

}  // namespace

const char* FrequencyColumn::name() const {
    return columnKind(iperout_).name;
}

const char* FrequencyColumn::unit() const {
    return columnKind(iperout_).unit;
}

double FrequencyColumn::omega(double value, const Scales& s) const {
    switch (iperout_) {
        case 2:
            return value;
        case 3:
            return std::sqrt(s.g * value / s.ulen);
        default:
            return 2 * pi / value;
    }
}

FrequencyColumn frequencyColumn(const RunConfig& config) {
    for (const char* key : {"IPEROUT", "IPERIO"}) {
        const std::optional<int> v = config.integer(key);
        if (!v) continue;
        const RunConfig::Value& at = config.values.at(key);
        if (*v < 1 || *v > 4)
            throw InputError({at.file, at.line, at.line, ""},
                             "found " + std::string(key) + "=" + quoteInput(at.text) +
                                 ", expected 1 (periods), 2 (frequencies), "
                                 "3 (infinite-depth wavenumbers) or 4 (finite-depth wavenumbers)");
        if (*v == 4)
            throw InputError(
                {at.file, at.line, at.line, ""},
                "found " + std::string(key) +
                    "=4 (finite-depth wavenumbers), expected 1, 2 or 3: "
                    "converting nu L to omega needs the water depth, which the numeric files do not carry");
        return FrequencyColumn(*v, config.describe(key));
    }
    return FrequencyColumn(1, config.files.empty() ? "no config.wam or PREFIX.cfg: WAMIT's default, IPEROUT=1"
                                                   : "IPEROUT and IPERIO not set: WAMIT's default, IPEROUT=1");
}

}  // namespace ofreq::import::wamit
