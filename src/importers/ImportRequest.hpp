#pragma once
// What every importer is asked, whatever the BEM code: one request in, one ImportedCase out
// (ImportedCase importX(const ImportRequest&, const XOptions&, Log&)). importerMain fills it from the command
// line options every importer shares (docs/importers/README.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "hydro/Symmetry.hpp"

namespace ofreq::import {

// One -referencePoint point: for the body named `body`, or (body empty) the next body in the importer's order.
struct ReferencePoint {
    std::string body;
    Vector3 point = Vector3::Zero();
};

struct ImportRequest {
    std::filesystem::path caseDir = ".";  // -case DIR
    std::string input;                    // the importer's one argument: PREFIX, FILE.nc, NEMOH_DIR, FILE.LIS
    std::vector<std::string> bodies;      // -bodies '(a b ...)' or -body NAME; empty: the importer's own names
    std::string bodiesOption;             // which of the two spellings gave `bodies`, for messages
    // -referencePoint, either '((x y z) ...)' (in body order) or 'NAME (x y z)' (repeated): never both forms.
    std::vector<ReferencePoint> referencePoints;
    std::optional<double> rho, g;                  // -rho, -g: unset, the importer's defaults
    HydroSymmetry symmetry = HydroSymmetry::none;  // -symmetry xz
};

// The -referencePoint points in the order of the bodies `names`: the list as given when the points are unnamed
// (the importer checks its length against its bodies), else one per name, every body exactly once. Throws
// InputError at -referencePoint for a name that is not a body, a body named twice, or a body left without one.
std::vector<Vector3> referencePointsByBody(const std::vector<ReferencePoint>& points,
                                           const std::vector<std::string>& names);

}  // namespace ofreq::import
