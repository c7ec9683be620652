#pragma once
// What the importer unit tests read of an import: the case, and the log as the lines the application prints.
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "importers/ImportedCase.hpp"

namespace importtest {

struct Imported {
    ofreq::import::ImportedCase imported;
    std::vector<std::string> log;  // "warning: " before a warning, as Log::print writes it
};

inline std::vector<std::string> lines(const ofreq::Log& log) {
    std::vector<std::string> out;
    for (const ofreq::Log::Entry& e : log.entries()) out.push_back((e.warning ? "warning: " : "") + e.text);
    return out;
}

}  // namespace importtest
