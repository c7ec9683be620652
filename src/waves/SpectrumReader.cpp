#include "waves/SpectrumReader.hpp"

#include <cfloat>
#include <cmath>

#include "core/NumberFormat.hpp"
#include "dictionary/ValueReader.hpp"

namespace ofreq::waves::reading {

std::string num(double v) {
    return formatG(v, 10);
}

const dict::Entry& required(const dict::Dictionary& d, const char* keyword, const std::string& hint) {
    if (const dict::Entry* e = d.find(keyword)) return *e;
    SourceLocation where = d.location();
    where.path.clear();
    throw InputError(where,
                     "keyword " + std::string(keyword) + " is undefined in dictionary " + d.path() + " (" + hint + ")");
}

void requireFiniteM0(double hs, const dict::Entry& e, const std::string& found, const std::string& derived,
                     const char* expected) {
    const double m0 = hs * hs / 16;
    if (!(m0 >= DBL_MIN) || !std::isfinite(m0))
        throw InputError(e.location(), "found " + found + ", " + derived + "m0 = Hs^2/16 = " + num(m0) +
                                           " m^2, expected " + expected + " whose m0 is a positive finite number");
}

double readHs(const dict::Dictionary& d, const std::string& hint) {
    const dict::Entry& e = required(d, "Hs", hint);
    const double hs = dict::readPositive(e, "significant wave height Hs (m)");
    requireFiniteM0(hs, e, "Hs " + std::string(e.tokens()[0].text), "whose ", "an Hs (about 1e-150 < Hs < 1e150 m)");
    return hs;
}

}  // namespace ofreq::waves::reading
