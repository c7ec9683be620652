#pragma once
// WAMIT's configuration files (config.wam, then PREFIX.cfg, which overrides it): KEY=value lines. Only the
// few settings that change how the numeric outputs read are used (IPEROUT, IPERIO, IALTFRC); the rest is
// ignored.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ofreq::import::wamit {

struct RunConfig {
    struct Value {
        std::string text;  // the first word after '='
        std::string file;  // display name of the file it came from
        int line = 0;
    };
    std::vector<std::string> files;       // the files read, in order (empty: none found)
    std::map<std::string, Value> values;  // upper-case KEY -> value; a later file overrides

    // The value of KEY as an integer, if given; InputError naming file and line when it is not an integer.
    std::optional<int> integer(const std::string& key) const;
    // "IPEROUT=2 (rm3.cfg:7)"
    std::string describe(const std::string& key) const;
};

// Reads DIR/config.wam and PREFIX.cfg where they exist. prefixDisplay is PREFIX as the user gave it.
RunConfig readRunConfig(const std::filesystem::path& prefix, const std::string& prefixDisplay);

// The KEY=value pairs of one file's text (exposed for tests).
void parseRunConfig(const std::string& text, const std::string& displayName, RunConfig& into);

}  // namespace ofreq::import::wamit
