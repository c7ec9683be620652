#include "importers/wamit/NumberText.hpp"

#include <charconv>

namespace ofreq::import::wamit {

std::string exactNumber(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
    std::string s(buf, r.ptr);
    return s == "-0" ? "0" : s;
}

}  // namespace ofreq::import::wamit
