#include "importers/wamit/RunConfig.hpp"

#include <cctype>
#include <sstream>

#include "core/Errors.hpp"
#include "core/RegularFile.hpp"
#include "core/Text.hpp"
#include "importers/TextFile.hpp"

namespace ofreq::import::wamit {
namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

// NAME or NAME(k): WAMIT's keyword forms.
bool isKey(const std::string& k) {
    if (k.empty() || !(std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_')) return false;
    std::size_t i = 0;
    while (i < k.size() && (std::isalnum(static_cast<unsigned char>(k[i])) || k[i] == '_')) ++i;
    if (i == k.size()) return true;
    if (k[i] != '(' || k.back() != ')') return false;
    for (std::size_t j = i + 1; j + 1 < k.size(); ++j)
        if (!std::isdigit(static_cast<unsigned char>(k[j]))) return false;
    return k.size() > i + 2;
}

}  // namespace

void parseRunConfig(const std::string& text, const std::string& displayName, RunConfig& into) {
    int n = 0;
    // The lines as every importer's text reader splits them (byte-order mark skipped; LF, CRLF or CR).
    for (const std::string_view view : import::splitLines(text)) {
        ++n;
        const std::string line(view);
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) continue;
        std::string key = trim(line.substr(0, eq));
        for (char& c : key) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (!isKey(key)) continue;
        std::istringstream rest(line.substr(eq + 1));
        std::string value;
        rest >> value;
        into.values[key] = RunConfig::Value{value, displayName, n};
    }
    into.files.push_back(displayName);
}

std::optional<int> RunConfig::integer(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end()) return std::nullopt;
    const std::string& t = it->second.text;
    std::size_t used = 0;
    int v = 0;
    bool ok = !t.empty();
    try {
        v = std::stoi(t, &used);
    } catch (const std::exception&) {
        ok = false;
    }
    if (!ok || used != t.size())
        throw InputError({it->second.file, it->second.line, it->second.line, ""},
                         "found " + key + "=" + quoteInput(t) + ", expected an integer value");
    return v;
}

std::string RunConfig::describe(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end()) return key + " not set";
    return key + "=" + quoteInput(it->second.text) + " at " + it->second.file + ":" + std::to_string(it->second.line);
}

RunConfig readRunConfig(const fs::path& prefix, const std::string& prefixDisplay) {
    RunConfig c;
    const fs::path dir = prefix.parent_path();
    const std::string dirDisplay = fs::path(prefixDisplay).parent_path().string();
    const std::pair<fs::path, std::string> candidates[] = {
        {dir / "config.wam", dirDisplay.empty() ? "config.wam" : dirDisplay + "/config.wam"},
        {fs::path(prefix.string() + ".cfg"), prefixDisplay + ".cfg"},
    };
    for (const auto& [path, display] : candidates) {
        std::error_code ec;
        if (!fs::exists(path, ec)) continue;  // a FIFO or a directory in its place is refused by readRegularFile
        parseRunConfig(readRegularFile(path, display, {display, 0, 0, ""}), display, c);
    }
    return c;
}

}  // namespace ofreq::import::wamit
