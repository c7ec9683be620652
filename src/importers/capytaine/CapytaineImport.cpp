#include "importers/capytaine/CapytaineImport.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "core/Names.hpp"
#include "core/NumberFormat.hpp"
#include "importers/ImportText.hpp"
#include "importers/capytaine/BodyLayout.hpp"
#include "importers/capytaine/Conventions.hpp"
#include "importers/capytaine/MassMatrixSplit.hpp"

namespace ofreq::import::capytaine {

namespace {

std::string num(double x) {
    return formatNumber(x, 10);
}

// A body's name becomes a file name in constant/hydroData and a keyword of constant/bodies: the one rule of
// core/Names, with where the name came from (the option, or the dataset and how to rename).
void checkBodyName(const std::string& name, const std::string& option, const std::string& origin) {
    try {
        checkKeywordPathName(name, {"", 0, 0, option}, "body");
    } catch (const InputError& e) {
        throw InputError(e.where(), e.message() + origin);
    }
}

std::string dofList(const std::vector<Dof>& dofs) {
    std::string s = "(";
    for (std::size_t k = 0; k < dofs.size(); ++k) s += (k ? " " : "") + std::string(dofName(dofs[k]));
    return s + ")";
}

// The bodies' names in the case: -body / -bodies, else the dataset's (a multi-body dataset) or the file's stem.
std::vector<std::string> caseNames(const BodyLayout& layout, const ImportOptions& o, const std::string& file) {
    std::vector<std::string> names;
    if (!layout.multiBody) {
        if (!o.bodies.empty())
            throw InputError({"", 0, 0, "-bodies"},
                             "found -bodies for a single-body dataset (" + file + "), expected -body NAME");
        names.push_back(!o.body.empty() ? o.body : o.defaultName);
        checkBodyName(names[0], o.body.empty() ? "" : "-body",
                      o.body.empty() ? " (the file's stem: give -body NAME)" : "");
        return names;
    }
    if (!o.body.empty())
        throw InputError({"", 0, 0, "-body"}, "found -body for a multi-body dataset with " +
                                                  std::to_string(layout.bodies.size()) +
                                                  " bodies, expected -bodies (a b ...) to name them in order");
    if (!o.bodies.empty() && o.bodies.size() != layout.bodies.size())
        throw InputError({"", 0, 0, "-bodies"}, "found " + std::to_string(o.bodies.size()) + " names, expected " +
                                                    std::to_string(layout.bodies.size()) +
                                                    " (one per body of the dataset, in order)");
    for (std::size_t b = 0; b < layout.bodies.size(); ++b) {
        names.push_back(o.bodies.empty() ? layout.bodies[b].name : o.bodies[b]);
        checkBodyName(names[b], o.bodies.empty() ? "" : "-bodies",
                      o.bodies.empty() ? " (in the DOF names: rename with -bodies (a b ...))" : "");
        for (std::size_t c = 0; c < b; ++c)
            if (names[c] == names[b])
                throw InputError({"", 0, 0, "-bodies"},
                                 "found the name " + names[b] + " twice, expected distinct names");
    }
    return names;
}

// What a body with a DOF subset leaves out of constant/bodies, and why it does not change its equations: the
// centre-of-mass components no coupling of its DOFs holds, and the inertia components no rotation it keeps uses.
void logUndetermined(std::vector<std::string>& log, const std::string& name, const std::vector<Dof>& dofs,
                     const MassSplit& split, const std::string& otherwiseFrom) {
    if (dofs.size() == 6) return;
    bool kept[3] = {false, false, false};
    for (Dof d : dofs)
        if (isRotation(d)) kept[dofIndex(d) - 3] = true;
    static constexpr const char* axis[3] = {"x", "y", "z"};
    for (int j = 0; j < 3; ++j) {
        if (split.centreFound[static_cast<std::size_t>(j)]) continue;
        // r_j enters the rotational block J_kk of every kept rotation k other than about axis j.
        const bool enters = (j != 0 && kept[0]) || (j != 1 && kept[1]) || (j != 2 && kept[2]);
        log.push_back("body " + name + ": centreOfMass " + axis[j] + " not in inertia_matrix (the DOFs " +
                      dofList(dofs) + " have no " + couplingsOf(j) + " coupling), so taken from " + otherwiseFrom +
                      (enters ? ": the inertia is about that point, so the equations of these DOFs are the dataset's"
                              : ": the equations of these DOFs do not depend on it"));
    }
    const std::string written = usedInertiaComponents(dofs);
    log.push_back("body " + name + ": inertia " +
                  (written.empty() ? std::string("not written (no rotational DOF)")
                                   : "{ " + written + " } only, the components the DOFs " + dofList(dofs) + " use"));
}

bool samePoint(const Vector3& a, const Vector3& b) {
    return (a - b).norm() <= 1e-9 * std::max(1.0, std::max(a.norm(), b.norm()));
}

}  // namespace

// Each body's reference point and where it came from (the log and the metadata say).
struct Points {
    std::vector<Vector3> at;
    std::vector<std::string> from;
};

// -referencePoint: 'NAME (x y z)' by the dataset's or the case's name, or an unnamed list in the dataset's order.
void givenPoints(Points& points, const ImportOptions& o, const BodyLayout& layout,
                 const std::vector<std::string>& names) {
    const std::size_t nb = layout.bodies.size();
    for (std::size_t k = 0; k < o.referencePoints.size(); ++k) {
        const auto& [who, p] = o.referencePoints[k];
        bool matched = false;
        for (std::size_t b = 0; b < nb; ++b) {
            // An unnamed list '((x y z) ...)' gives the bodies in the dataset's order, one point each.
            const bool match = who.empty() ? o.referencePoints.size() == nb && b == k
                                           : (who == layout.bodies[b].name || who == names[b]);
            if (!match) continue;
            if (!points.from[b].empty())
                throw InputError({"", 0, 0, "-referencePoint"},
                                 "found two points for body " + names[b] + ", expected one");
            points.at[b] = p;
            points.from[b] = "-referencePoint";
            matched = true;
        }
        if (!matched) {
            std::string known;
            for (std::size_t b = 0; b < nb; ++b) known += (b ? " " : "") + names[b];
            throw InputError({"", 0, 0, "-referencePoint"},
                             who.empty() ? "found " + std::to_string(o.referencePoints.size()) +
                                               " points without a body name for a dataset with " + std::to_string(nb) +
                                               " bodies, expected -referencePoint 'NAME (x y z)' for each of (" +
                                               known + "), or one list of " + std::to_string(nb) + " points"
                                         : "found the body " + who + ", expected one of (" + known + ")");
        }
    }
}

// The dataset's rotation_center, which a given point must equal; for a body that only translates, its centre of
// mass or the origin.
Points referencePoints(const CapytaineDataset& ds, const ImportOptions& o, const BodyLayout& layout,
                       const std::vector<std::string>& names, std::vector<std::string>& log) {
    const std::size_t nb = layout.bodies.size();
    Points points{std::vector<Vector3>(nb), std::vector<std::string>(nb)};
    givenPoints(points, o, layout, names);
    for (std::size_t b = 0; b < nb; ++b) {
        for (const auto& [who, p] : ds.rotationCentres) {
            if (!(who == layout.bodies[b].name || (nb == 1 && ds.rotationCentres.size() == 1))) continue;
            if (!points.from[b].empty() && !samePoint(points.at[b], p))
                throw InputError({"", 0, 0, "-referencePoint"}, "found " + pointText(points.at[b]) + " for body " +
                                                                    names[b] + ", expected the dataset's " +
                                                                    "rotation_center " + pointText(p) +
                                                                    " (the coefficients are about that point)");
            points.at[b] = p;
            points.from[b] = "rotation_center";
        }
        // A body that only translates has coefficients independent of the point (no moments, no rotations):
        // take its centre of mass where the dataset has one (Capytaine 3.x), else the origin, and say so.
        const std::vector<Dof>& dofs = layout.bodies[b].dofs;
        const bool translatesOnly = std::all_of(dofs.begin(), dofs.end(), [](Dof d) { return !isRotation(d); });
        if (points.from[b].empty() && translatesOnly) {
            points.at[b] = Vector3::Zero();
            points.from[b] = "the origin (translational DOFs only)";
            for (const auto& [who, c] : ds.centresOfMass)
                if (who == layout.bodies[b].name || (nb == 1 && ds.centresOfMass.size() == 1)) {
                    points.at[b] = c;
                    points.from[b] = "center_of_mass (translational DOFs only)";
                }
            log.push_back("body " + names[b] + ": only translational DOFs " + dofList(dofs) + ", so no rotation " +
                          "centre is needed: referencePoint " + pointText(points.at[b]) + ", " + points.from[b]);
        }
        if (points.from[b].empty())
            throw InputError({ds.file, 0, 0, "rotation_center"},
                             "found no rotation centre for body " + names[b] + ", expected -referencePoint '" +
                                 (nb > 1 ? names[b] + " " : std::string()) +
                                 "(x y z)': the point the dataset's rotations and moments are about (Capytaine 2.x " +
                                 "datasets do not store it)");
    }

    return points;
}

// The wave directions in degrees, each finite.
std::vector<double> directionsInDegrees(const CapytaineDataset& ds) {
    std::vector<double> degrees;
    for (double r : ds.waveDirection) {
        degrees.push_back(radiansToDegrees(r));
        if (!std::isfinite(degrees.back()))
            throw InputError({ds.file, 0, 0, "wave_direction"},
                             "found the direction " + formatNumber(r, 17) + " rad, which is " +
                                 formatNumber(degrees.back(), 17) + " in degrees, expected a direction giving " +
                                 "finite directions of constant/hydroData");
    }

    return degrees;
}

void logDataset(const CapytaineDataset& ds, std::size_t nb, const std::vector<double>& degrees,
                std::vector<std::string>& log) {
    log.push_back("Capytaine " + (ds.version.empty() ? std::string("(version not recorded)") : ds.version) +
                  " dataset, " + ds.format + ", " + std::to_string(ds.dofNames.size()) + " DOFs, " +
                  std::to_string(nb) + (nb == 1 ? " body" : " bodies"));
    for (const std::string& n : ds.notes) log.push_back(n);
    log.push_back("frequencies: " + std::to_string(ds.omega.size()) + " from " + num(ds.omega.front()) + " to " +
                  num(ds.omega.back()) + " rad/s (dimension " + ds.frequencyDimension + ")");
    {
        std::string d = "wave directions: " + std::to_string(degrees.size()) + ", (";
        for (std::size_t k = 0; k < degrees.size(); ++k) d += (k ? " " : "") + num(degrees[k]);
        log.push_back(d + ") degrees, converted from radians");
    }
    log.push_back("excitation: " + ds.excitationSource + ", conjugated from exp(-i omega t) to exp(+i omega t)");
    log.push_back("environment: rho " + (ds.rho ? num(*ds.rho) : std::string("not recorded")) + ", g " +
                  (ds.g ? num(*ds.g) : std::string("not recorded")) + ", water depth " +
                  (ds.waterDepth ? (std::isinf(*ds.waterDepth) ? std::string("infinite") : num(*ds.waterDepth) + " m")
                                 : std::string("not recorded")));
    if (!ds.hydrostaticStiffness)
        log.push_back(
            "warning: the dataset has no hydrostatic_stiffness: the hydroData's hydrostaticStiffness is zero "
            "(add the restoring as a user force)");
}

// The metadata every database of the dataset shares.
std::vector<std::string> commonMetadata(const CapytaineDataset& ds) {
    std::vector<std::string> common{
        "program Capytaine",
        "file " + dictionaryString(ds.file),
        "timeConvention " + dictionaryString("exp(-i omega t) in the file, conjugated"),
        "waveDirections " + dictionaryString("radians in the file, converted to degrees"),
        "excitation " + dictionaryString(ds.excitationSource),
    };
    if (!ds.version.empty()) common.insert(common.begin() + 1, "version " + dictionaryString(ds.version));
    if (ds.rho) common.push_back("rho " + formatNumber(*ds.rho, 15));
    if (ds.g) common.push_back("g " + formatNumber(*ds.g, 15));
    if (ds.waterDepth)
        common.push_back("waterDepth " +
                         (std::isinf(*ds.waterDepth) ? std::string("infinite") : formatNumber(*ds.waterDepth, 17)));
    if (!ds.hydrostaticStiffness)
        common.push_back("hydrostaticStiffness " + dictionaryString("zero: not in the dataset"));

    return common;
}

HydroDatabase bodyDatabase(const CapytaineDataset& ds, const BodyLayout& layout, const std::vector<std::string>& names,
                           const Points& points, std::size_t b, const std::vector<double>& degrees,
                           std::vector<std::string>& log) {
    const std::size_t nb = layout.bodies.size();
    const auto nf = static_cast<Eigen::Index>(ds.omega.size());
    const BodyDofs& me = layout.bodies[b];
    const auto nd = static_cast<Eigen::Index>(me.dofs.size());
    HydroDatabase db;
    db.name = names[b];
    db.dofs = me.dofs;
    db.referencePoint = points.at[b];
    db.frequencies = ds.omega;
    db.directions = degrees;
    db.metadata = commonMetadata(ds);
    if (layout.multiBody) db.metadata.push_back("datasetBody " + dictionaryString(me.name));
    db.metadata.push_back("referencePoint " + pointText(points.at[b]));
    db.metadata.push_back("referencePointFrom " + dictionaryString(points.from[b]));
    db.hydrostaticStiffness = ds.hydrostaticStiffness ? block(*ds.hydrostaticStiffness, me, me) : MatrixX::Zero(nd, nd);
    for (std::size_t f = 0; f < ds.omega.size(); ++f) {
        db.addedMass.push_back(block(ds.addedMass[f], me, me));
        db.damping.push_back(block(ds.damping[f], me, me));
    }
    if (ds.addedMassInfinite.size() > 0) db.addedMassInfinite = block(ds.addedMassInfinite, me, me);
    for (const MatrixXc& e : ds.excitation) {
        MatrixXc mine(nd, nf);
        for (Eigen::Index i = 0; i < nd; ++i)
            for (Eigen::Index k = 0; k < nf; ++k)
                mine(i, k) =
                    conjugateTimeConvention(e(static_cast<Eigen::Index>(me.index[static_cast<std::size_t>(i)]), k));
        db.excitation.push_back(std::move(mine));
    }
    for (std::size_t c = 0; c < nb; ++c) {
        if (c == b) continue;
        const BodyDofs& other = layout.bodies[c];
        HydroCrossBlock x;
        x.otherName = names[c];
        for (std::size_t f = 0; f < ds.omega.size(); ++f) {
            x.addedMass.push_back(block(ds.addedMass[f], me, other));
            x.damping.push_back(block(ds.damping[f], me, other));
        }
        if (ds.addedMassInfinite.size() > 0) x.addedMassInfinite = block(ds.addedMassInfinite, me, other);
        if (ds.hydrostaticStiffness) {
            const MatrixX k = block(*ds.hydrostaticStiffness, me, other);
            if ((k.array() != 0).any()) x.stiffness = k;
        }
        db.crossBody.push_back(std::move(x));
    }
    log.push_back("body " + names[b] + (layout.multiBody ? " (" + me.name + "__*)" : std::string()) + ": dofs " +
                  dofList(me.dofs) + ", referencePoint " + pointText(points.at[b]) + " from " + points.from[b] +
                  (nb > 1 ? ", cross-body blocks with " + std::to_string(nb - 1) + " other bod" + (nb > 2 ? "ies" : "y")
                          : std::string()));
    return db;
}

// Body `me`'s mass properties from its block of inertia_matrix, about its reference point `at`.
ImportedBody massBody(const CapytaineDataset& ds, const MatrixX& m, const BodyDofs& me, const std::string& name,
                      const Vector3& at, std::size_t nb, std::vector<std::string>& log) {
    // A centre-of-mass component that the DOFs' couplings do not hold: the dataset's center_of_mass
    // (Capytaine 3.x) where it has one, else the reference point's.
    Vector3 otherwise = at;
    std::string otherwiseFrom = "the reference point";
    for (const auto& [who, c] : ds.centresOfMass)
        if (who == me.name || (nb == 1 && ds.centresOfMass.size() == 1)) {
            otherwise = c;
            otherwiseFrom = "the dataset's center_of_mass";
        }
    MassSplit split;
    try {
        split = splitMassMatrix(block(m, me, me), me.dofs, at, otherwise, name);
    } catch (const std::runtime_error& e) {
        throw InputError({ds.file, 0, 0, "inertia_matrix"},
                         e.what() + std::string(" ([[m I, -m S(r)], [m S(r), J]] about the reference point; "
                                                "use -hydroOnly to skip it)"));
    }
    if (!std::isfinite(split.mass) || !split.centreOfMass.allFinite() || !split.inertia.allFinite())
        throw InputError({ds.file, 0, 0, "inertia_matrix"},
                         "found the block of body " + name + " (largest entry " +
                             formatNumber(block(m, me, me).cwiseAbs().maxCoeff(), 10) +
                             "), whose mass, centre of mass or inertia about it is not finite, expected " +
                             "finite mass, centreOfMass and inertia of constant/bodies (use -hydroOnly to " +
                             "skip it)");
    ImportedBody body;
    body.name = name;
    body.hydroBody = name;
    body.mass = split.mass;
    body.centreOfMass = split.centreOfMass;
    body.inertia = split.inertia;
    body.referencePoint = at;
    if (me.dofs.size() < 6) body.dofs = me.dofs;
    body.comment = "from inertia_matrix of " + ds.file + " (Capytaine), about the reference point";
    log.push_back("body " + name + ": mass " + num(body.mass) + " kg, centreOfMass " + pointText(body.centreOfMass) +
                  " (from inertia_matrix about the reference point)");
    logUndetermined(log, name, me.dofs, split, otherwiseFrom);
    // Capytaine 3.x also stores center_of_mass: the matrix and it must tell the same story.
    for (const auto& [who, c] : ds.centresOfMass) {
        if (!(who == me.name || (nb == 1 && ds.centresOfMass.size() == 1))) continue;
        if ((c - body.centreOfMass).norm() > 1e-6 * std::max(1.0, c.norm()))
            log.push_back("warning: body " + name + ": the centre of mass in inertia_matrix " +
                          pointText(body.centreOfMass) + " differs from the dataset's center_of_mass " + pointText(c) +
                          "; constant/bodies uses inertia_matrix's");
    }
    return body;
}

// Mass properties: each body's block of inertia_matrix on its DOFs, about its reference point (none with
// -hydroOnly, without inertia_matrix, or when a body only rotates).
std::vector<ImportedBody> massProperties(const CapytaineDataset& ds, const ImportOptions& o, const BodyLayout& layout,
                                         const std::vector<std::string>& names, const Points& points,
                                         std::vector<std::string>& log) {
    const std::size_t nb = layout.bodies.size();
    std::vector<ImportedBody> bodies;
    if (o.hydroOnly) {
        log.push_back("constant/bodies: not written (-hydroOnly)");
        return bodies;
    }
    if (!ds.inertiaMatrix) {
        log.push_back("constant/bodies: not written (the dataset has no inertia_matrix)");
        return bodies;
    }
    if (const auto rotor =
            std::find_if(layout.bodies.begin(), layout.bodies.end(),
                         [](const BodyDofs& me) { return std::all_of(me.dofs.begin(), me.dofs.end(), isRotation); });
        rotor != layout.bodies.end()) {
        // No translation, no mass: inertia_matrix holds only J = I_G + m (|r|^2 I - r r^T) about the reference
        // point, from which neither m nor G can be had. A body of constant/bodies needs both, and a made-up
        // mass would be wrong the moment a translation is added, so nothing is written (every body or none).
        const std::string& name = names[static_cast<std::size_t>(rotor - layout.bodies.begin())];
        log.push_back("warning: constant/bodies: not written: body " + name + " has only rotational DOFs " +
                      dofList(rotor->dofs) + ", so inertia_matrix holds its moments of inertia about the reference " +
                      "point but no mass; write constant/bodies by hand (mass, centreOfMass, inertia about it)");
        return bodies;
    }
    const MatrixX& m = *ds.inertiaMatrix;
    const double size = m.cwiseAbs().maxCoeff();
    for (std::size_t b = 0; b < nb; ++b)
        for (std::size_t c = 0; c < nb; ++c)
            if (c != b && block(m, layout.bodies[b], layout.bodies[c]).cwiseAbs().maxCoeff() > 1e-9 * size)
                throw InputError({ds.file, 0, 0, "inertia_matrix"},
                                 "found a non-zero block between bodies " + names[b] + " and " + names[c] +
                                     ", expected a block-diagonal matrix (rigid bodies; use -hydroOnly to skip it)");
    for (std::size_t b = 0; b < nb; ++b)
        bodies.push_back(massBody(ds, m, layout.bodies[b], names[b], points.at[b], nb, log));
    return bodies;
}

ImportedCase convertCapytaineDataset(const CapytaineDataset& ds, const ImportOptions& o, Log& notes) {
    ImportedCase result;
    std::vector<std::string> log;
    const BodyLayout layout = splitDofNames(ds.dofNames, {ds.file, 0, 0, "influenced_dof"});
    const std::vector<std::string> names = caseNames(layout, o, ds.file);
    const std::size_t nb = layout.bodies.size();
    const Points points = referencePoints(ds, o, layout, names, log);
    const std::vector<double> degrees = directionsInDegrees(ds);
    logDataset(ds, nb, degrees, log);
    for (std::size_t b = 0; b < nb; ++b)
        result.databases.push_back(bodyDatabase(ds, layout, names, points, b, degrees, log));
    result.bodies = massProperties(ds, o, layout, names, points, log);
    noteLines(notes, log);
    return result;
}

ImportedCase importCapytaine(const ImportRequest& r, const CapytaineOptions& options, Log& log) {
    ImportOptions o;
    if (r.bodiesOption == "-body")
        o.body = r.bodies.front();
    else
        o.bodies = r.bodies;
    for (const ReferencePoint& p : r.referencePoints) o.referencePoints.emplace_back(p.body, p.point);
    o.hydroOnly = options.hydroOnly;
    o.defaultName = std::filesystem::path(r.input).stem().string();
    const CapytaineDataset ds = readCapytaineDataset(r.input, r.input);
    ImportedCase c = convertCapytaineDataset(ds, o, log);
    std::string read, ignored;
    for (const std::string& v : ds.read) read += (read.empty() ? "" : " ") + v;
    for (const std::string& v : ds.ignored) ignored += (ignored.empty() ? "" : " ") + v;
    log.note("variables read: " + read);
    log.note("variables not used: " + (ignored.empty() ? std::string("none") : ignored));
    c.header = "Written by capytaineToOFreq from " + r.input;
    return c;
}

}  // namespace ofreq::import::capytaine
