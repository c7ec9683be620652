#pragma once
// An AQWA-LINE listing -> oFreq's native case files: one hydroData database and one body, both about the
// structure's CoG (every listing matrix is "with respect to structure CoG").
#include <string>

#include "core/Log.hpp"
#include "importers/ImportRequest.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/aqwa/AqwaListing.hpp"

namespace ofreq::import::aqwa {

// aqwaToOFreq has no options of its own (the listing is the request's input, -body its one body name).
struct AqwaOptions {};

// Reads the listing (request.input), names the body -body NAME or the file's stem, and converts it.
ImportedCase importAqwa(const ImportRequest& request, const AqwaOptions& options, Log& log);

// The convert stage: sorts the grid (frequencies must be strictly monotonic, directions distinct), converts the
// excitation to exp(+i omega t) about the global origin and names the database and the body `bodyName`.
// `fileLabel` is the listing's name as recorded in the metadata; `f` names the lines of grid errors.
ImportedCase convertAqwaListing(const AqwaListing& listing, const TextFile& f, const std::string& bodyName,
                                const std::string& fileLabel, Log& log);

}  // namespace ofreq::import::aqwa
