#include "core/Log.hpp"

namespace ofreq {

void Log::print(std::ostream& out) const {
    for (const Entry& e : entries_) out << (e.warning ? "warning: " : "") << e.text << '\n';
}

std::vector<std::string> Log::texts(bool warnings) const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (e.warning == warnings) out.push_back(e.text);
    return out;
}

}  // namespace ofreq
