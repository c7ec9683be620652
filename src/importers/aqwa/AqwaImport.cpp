#include "importers/aqwa/AqwaImport.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/Errors.hpp"
#include "core/Names.hpp"
#include "core/NumberFormat.hpp"
#include "importers/ImportText.hpp"
#include "importers/WaveNumber.hpp"
#include "importers/aqwa/AqwaConventions.hpp"

namespace ofreq::import::aqwa {
namespace fs = std::filesystem;
namespace {

std::string num(double x) {
    return formatNumber(x, 10);
}

// The order that sorts the frequencies increasing; they must be strictly increasing or strictly decreasing.
std::vector<std::size_t> frequencyOrder(const AqwaListing& l, const TextFile& f) {
    const std::size_t n = l.frequencies.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    if (n < 2) return order;
    const bool increasing = l.frequencies[1] > l.frequencies[0];
    for (std::size_t k = 1; k < n; ++k) {
        const bool up = l.frequencies[k] > l.frequencies[k - 1], down = l.frequencies[k] < l.frequencies[k - 1];
        if (!(increasing ? up : down))
            f.fail(static_cast<std::size_t>(l.frequencyLines[k] - 1),
                   "found frequency " + num(l.frequencies[k]) + " after " + num(l.frequencies[k - 1]) +
                       ", expected a strictly " + (increasing ? "increasing" : "decreasing") +
                       " (monotonic) frequency grid");
    }
    if (!increasing) std::reverse(order.begin(), order.end());
    return order;
}

std::vector<std::size_t> directionOrder(const AqwaListing& l, const TextFile& f) {
    std::vector<std::size_t> order(l.directions.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return l.directions[a] < l.directions[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (l.directions[order[k]] == l.directions[order[k - 1]])
            f.fail(static_cast<std::size_t>(l.directionsLine - 1),
                   "found the direction " + num(l.directions[order[k]]) + " twice, expected distinct directions");
    return order;
}

// The listing's constants and mass properties as oFreq needs them: positive, and a symmetric inertia tensor.
void checkListing(const AqwaListing& l, const SourceLocation& file) {
    if (!(l.rho > 0)) throw InputError(file, "found DENSITY OF WATER " + num(l.rho) + ", expected a positive density");
    if (!(l.g > 0))
        throw InputError(file, "found ACCELERATION DUE TO GRAVITY " + num(l.g) + ", expected a positive value");
    if (!(l.waterDepth > 0))
        throw InputError(file, "found WATER DEPTH " + num(l.waterDepth) + ", expected a positive depth");
    if (!(l.mass > 0)) throw InputError(file, "found the total mass " + num(l.mass) + ", expected a positive mass");
    if ((l.inertia - l.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-6 * l.inertia.cwiseAbs().maxCoeff())
        throw InputError(file,
                         "found an unsymmetric INERTIA MATRIX, expected the symmetric inertia tensor about the CoG");
    for (double w : l.frequencies)
        if (!(w > 0)) throw InputError(file, "found the frequency " + num(w) + " rad/s, expected frequencies > 0");
}

// The excitation at direction d, 6 x frequencies in the order fo, converted to oFreq's convention.
MatrixXc excitationAt(const AqwaListing& l, std::size_t d, const std::vector<std::size_t>& fo) {
    MatrixXc e(6, static_cast<Eigen::Index>(fo.size()));
    for (std::size_t j = 0; j < fo.size(); ++j) {
        const std::size_t k = fo[j];
        const double wavenumber = waveNumber(l.frequencies[k], l.waterDepth, l.g);
        for (int i = 0; i < 6; ++i)
            e(i, static_cast<Eigen::Index>(j)) = aqwaToOFreq(l.excitationAmplitude[d][k][i], l.excitationPhase[d][k][i],
                                                             wavenumber, l.centreOfGravity, l.directions[d]);
    }
    return e;
}

std::vector<std::string> metadata(const AqwaListing& l, const std::string& fileLabel) {
    return {
        "program " + dictionaryString("ANSYS AQWA-LINE"),
        "file " + dictionaryString(fileLabel),
        "structure 1",
        "rho " + num(l.rho),
        "g " + num(l.g),
        "waterDepth " + num(l.waterDepth),
        "referencePoint " + pointText(l.centreOfGravity),
        "referencePointIs " +
            dictionaryString("the structure's centre of gravity (the listing's matrices are with respect to it)"),
        "timeConvention " +
            dictionaryString("exp(-i omega t) in the listing (phases are lags, X = A exp(+i p)); converted to "
                             "exp(+i omega t): X = A exp(-i p)"),
        "phaseReference " +
            dictionaryString("listing: wave crest at the CoG; here: incident wave at the global origin, "
                             "F = A exp(-i p) exp(-i k (xG cos(beta) + yG sin(beta))), k from omega^2 = g k tanh(k h)"),
        "headings " + dictionaryString("unchanged: the direction the waves travel, from +x towards +y, degrees"),
    };
}

// The hydroData of structure 1, about its CoG, frequencies increasing and directions sorted.
HydroDatabase database(const AqwaListing& l, const TextFile& f, const std::string& bodyName,
                       const std::string& fileLabel) {
    const std::vector<std::size_t> fo = frequencyOrder(l, f), dorder = directionOrder(l, f);
    HydroDatabase db;
    db.name = bodyName;
    db.dofs = {Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw};
    db.referencePoint = l.centreOfGravity;
    db.hydrostaticStiffness = l.stiffness;
    for (std::size_t k : fo) {
        db.frequencies.push_back(l.frequencies[k]);
        db.addedMass.emplace_back(l.addedMass[k]);
        db.damping.emplace_back(l.damping[k]);
    }
    for (std::size_t d : dorder) {
        db.directions.push_back(l.directions[d]);
        db.excitation.push_back(excitationAt(l, d, fo));
    }
    db.metadata = metadata(l, fileLabel);
    return db;
}

void logConversion(const AqwaListing& l, const HydroDatabase& db, Log& log) {
    const std::size_t nf = db.frequencies.size(), nd = db.directions.size();
    log.note("environment: rho " + num(l.rho) + " kg/m^3, g " + num(l.g) + " m/s^2, water depth " + num(l.waterDepth) +
             " m");
    log.note("structure 1: mass " + num(l.mass) + " kg, CoG " + pointText(l.centreOfGravity) + " m, Ixx Iyy Izz " +
             num(l.inertia(0, 0)) + " " + num(l.inertia(1, 1)) + " " + num(l.inertia(2, 2)) + " kg m^2");
    log.note(std::to_string(nf) + " frequencies from " + num(db.frequencies.front()) + " to " +
             num(db.frequencies.back()) + " rad/s" +
             (nf > 1 && l.frequencies[0] > l.frequencies[1] ? " (listed decreasing, sorted)" : ""));
    std::string dirs;
    for (double d : db.directions) dirs += " " + num(d);
    log.note(std::to_string(nd) + " directions (degrees):" + dirs);
    log.note("read the stiffness matrix, " + std::to_string(nf) + " added mass and damping matrices and the " +
             "total (Froude-Krylov + diffraction) excitation, all with respect to the CoG");
    log.note(
        "converted the excitation from exp(-i omega t) (phase lags) to exp(+i omega t), and its phase "
        "reference from the CoG to the global origin (finite depth " +
        num(l.waterDepth) + " m)");
}

}  // namespace

ImportedCase convertAqwaListing(const AqwaListing& l, const TextFile& f, const std::string& bodyName,
                                const std::string& fileLabel, Log& log) {
    checkListing(l, {f.name(), 0, 0, ""});
    ImportedCase out;
    out.databases.push_back(database(l, f, bodyName, fileLabel));

    ImportedBody b;
    b.name = bodyName;
    b.mass = l.mass;
    b.inertia = 0.5 * (l.inertia + l.inertia.transpose());
    b.centreOfMass = l.centreOfGravity;
    b.referencePoint = l.centreOfGravity;
    b.hydroBody = bodyName;
    b.comment = "AQWA-LINE " + fileLabel + ", structure 1: mass properties; motions solved at the CoG";
    out.bodies.push_back(std::move(b));
    logConversion(l, out.databases[0], log);
    return out;
}

ImportedCase importAqwa(const ImportRequest& r, const AqwaOptions&, Log& log) {
    const bool named = !r.bodies.empty();
    const std::string body = named ? r.bodies.front() : fs::path(r.input).stem().string();
    if (r.bodies.size() > 1)
        throw InputError({"", 0, 0, r.bodiesOption}, "found " + std::to_string(r.bodies.size()) +
                                                         " names, expected one: a listing holds one structure");
    try {
        // The one rule for names that become paths (core/Names); the body's is also a keyword of constant/bodies.
        checkKeywordPathName(body, {"", 0, 0, named ? r.bodiesOption : ""}, "body");
    } catch (const InputError& e) {
        throw InputError(e.where(), e.message() + (named ? "" : " (the listing's file name: give -body NAME)"));
    }
    log.note("reading " + r.input);
    const TextFile f(r.input, r.input);
    ImportedCase c = convertAqwaListing(readAqwaListing(f), f, body, fs::path(r.input).filename().string(), log);
    c.header = "Imported by aqwaToOFreq from " + r.input;
    return c;
}

}  // namespace ofreq::import::aqwa
