#pragma once
// The whole import: read and check every file, then build the databases (and bodies and forces with -frc).
// Nothing is written here; importerMain writes the result (all or nothing).
#include <optional>
#include <string>

#include "core/Log.hpp"
#include "importers/ImportRequest.hpp"
#include "importers/ImportedCase.hpp"

namespace ofreq::import::wamit {

// wamitToOFreq's own options (the shared ones are the ImportRequest's: PREFIX is its input).
struct WamitOptions {
    std::optional<double> ulen;  // -ulen: unset, the .out's, else 1
    std::string frc;             // -frc: empty, no Force Control File
    std::string out;             // -out: empty, PREFIX.out when it is there
};

// Reads PREFIX.1, PREFIX.3 (else .2), PREFIX.hst, the configuration, the run log PREFIX.out (or -out) where it
// is there, and the -frc file, noting what it read in `log`. Throws InputError (file and line, or the option) on
// bad input or options that do not fit the run.
ImportedCase importWamit(const ImportRequest& request, const WamitOptions& options, Log& log);

}  // namespace ofreq::import::wamit
