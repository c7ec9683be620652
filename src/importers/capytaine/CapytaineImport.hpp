#pragma once
// A Capytaine dataset turned into oFreq's native case files: one hydroData per body (with the cross-body blocks
// of a multi-body dataset), and the bodies' mass properties from inertia_matrix. Every conversion is here and in
// Conventions.hpp: exp(-i omega t) -> exp(+i omega t) (conjugated excitation), radians -> degrees, Capytaine DOF
// names -> oFreq's, the dataset's N x N matrices -> per-body blocks.
#include <string>
#include <utility>
#include <vector>

#include "core/Log.hpp"
#include "core/Types.hpp"
#include "importers/ImportRequest.hpp"
#include "importers/ImportedCase.hpp"
#include "importers/capytaine/CapytaineDataset.hpp"

namespace ofreq::import::capytaine {

struct ImportOptions {
    std::string body;                 // -body NAME: the name of a single-body dataset's body
    std::vector<std::string> bodies;  // -bodies (a b ...): names for a multi-body dataset's bodies, in order
    // -referencePoint [NAME] (x y z): the point the dataset's rotations are about, for datasets that do not
    // store rotation_center; NAME is the body's name in the dataset or in the case, empty for a list with one
    // point per body (in the dataset's order).
    std::vector<std::pair<std::string, Vector3>> referencePoints;
    bool hydroOnly = false;   // -hydroOnly: no constant/bodies
    std::string defaultName;  // a single body's name without -body: the file's stem
};

// capytaineToOFreq's own options (the shared ones are the ImportRequest's: FILE.nc is its input).
struct CapytaineOptions {
    bool hydroOnly = false;  // -hydroOnly
};

// Reads the dataset (request.input) and converts it; notes what was read and which variables were not used.
ImportedCase importCapytaine(const ImportRequest& request, const CapytaineOptions& options, Log& log);

// The convert stage. InputError naming the file and variable (or the option) for anything that cannot be
// imported.
ImportedCase convertCapytaineDataset(const CapytaineDataset& ds, const ImportOptions& options, Log& log);

}  // namespace ofreq::import::capytaine
