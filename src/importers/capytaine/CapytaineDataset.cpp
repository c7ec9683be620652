#include "importers/capytaine/CapytaineDataset.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/NumberFormat.hpp"
#include "core/RegularFile.hpp"
#include "core/Text.hpp"
#include "importers/capytaine/Conventions.hpp"
#include "importers/capytaine/IsolatedRead.hpp"
#include "importers/capytaine/LabelledArray.hpp"
#include "importers/capytaine/NetcdfHeader.hpp"

namespace ofreq::import::capytaine {

namespace {

constexpr double twoPi = 6.283185307179586476925286766559005768;
const char* const complexDim = "complex";

std::string listText(const std::vector<std::string>& names) {
    std::string s = "(";
    for (std::size_t k = 0; k < names.size(); ++k) s += (k ? ", " : "") + quoteInput(names[k]);
    return s + ")";
}

// Reads a dataset and remembers which variables it used.
class Reader {
public:
    explicit Reader(const NetcdfFile& f) : f_(f) {}

    const NetcdfFile& file() const { return f_; }
    const NcVariable* find(const std::string& name) {
        const NcVariable* v = f_.find(name);
        if (v) used_.insert(name);
        return v;
    }
    const NcVariable& require(const std::string& name, const std::string& why) {
        used_.insert(name);
        return f_.require(name, why);
    }
    bool used(const std::string& name) const { return used_.count(name) != 0; }

    // Labels of each dimension's entries, for messages that point at one entry ("omega = 0.5 rad/s").
    std::map<std::string, std::vector<std::string>> labels;
    // Entries along this dimension at these indices are not imported, so they may hold anything (Capytaine
    // writes NaN excitation at omega = inf, where it solves no diffraction problem).
    std::string skipDimension;
    std::set<std::size_t> skipIndex;
    bool allowInfinite = false;

    std::vector<std::string> strings(const std::string& name, const std::string& why) {
        return f_.strings(require(name, why));
    }

    // A numeric variable whose dimensions are exactly `order` (by name, in any order in the file), with its
    // values in that order; every value finite.
    RealArray real(const NcVariable& v, const std::vector<std::string>& order, const std::string& expected) {
        if (v.kind != NcVariable::Kind::number)
            f_.fail(v.name, "found a variable of type " + v.typeName + ", expected numbers");
        std::vector<std::string> have;
        for (const NcDimension& d : v.dims) have.push_back(d.name);
        std::vector<std::string> a = have, b = order;
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        if (a != b) f_.fail(v.name, "found dimensions " + v.dimsText() + ", expected " + expected);
        RealArray r;
        r.dims = have;
        for (const NcDimension& d : v.dims) r.shape.push_back(d.length);
        r.data = f_.doubles(v);
        requireFinite(v, r);
        return transposed(r, order);
    }

    // A complex variable split along a `complex` dimension (re, im) placed anywhere, as Capytaine writes them.
    ComplexArray complex(const NcVariable& v, const std::vector<std::string>& order, const std::string& expected,
                         int reIndex) {
        bool hasComplex = false;
        for (const NcDimension& d : v.dims) hasComplex = hasComplex || d.name == complexDim;
        if (!hasComplex)
            f_.fail(v.name, "found dimensions " + v.dimsText() + " without a complex dimension, expected " + expected +
                                " (complex values split into re and im as Capytaine writes them)");
        std::vector<std::string> withComplex = order;
        withComplex.push_back(complexDim);
        const RealArray r = real(v, withComplex, expected);
        if (r.shape.back() != 2)
            f_.fail(v.name,
                    "found a complex dimension of length " + std::to_string(r.shape.back()) + ", expected 2 (re, im)");
        return foldComplex(r, complexDim, reIndex);
    }

private:
    void requireFinite(const NcVariable& v, const RealArray& r) const {
        const std::size_t skipAxis = r.axis(skipDimension);
        for (std::size_t n = 0; n < r.data.size(); ++n) {
            if (std::isfinite(r.data[n]) || (allowInfinite && std::isinf(r.data[n]))) continue;
            // Name the entry: dimension = label for each axis.
            std::string at;
            std::size_t rest = n;
            std::vector<std::size_t> index(r.shape.size());
            for (std::size_t k = r.shape.size(); k-- > 0;) {
                index[k] = rest % r.shape[k];
                rest /= r.shape[k];
            }
            if (skipAxis < index.size() && skipIndex.count(index[skipAxis])) continue;
            for (std::size_t k = 0; k < r.shape.size(); ++k) {
                auto it = labels.find(r.dims[k]);
                at += (k ? ", " : " at ") + (it != labels.end() && index[k] < it->second.size()
                                                 ? it->second[index[k]]
                                                 : r.dims[k] + " index " + std::to_string(index[k] + 1));
            }
            f_.fail(v.name, "found " + formatNumber(r.data[n], 17) + at + ", expected finite numbers");
        }
    }

    const NetcdfFile& f_;
    std::set<std::string> used_;
};

// A scalar coordinate (rho, g, water_depth, forward_speed): a 0-D variable or one of length 1.
std::optional<double> scalar(Reader& r, const std::string& name, bool allowInfinite) {
    const NcVariable* v = r.find(name);
    if (!v) return std::nullopt;
    if (v->kind != NcVariable::Kind::number || v->size() != 1)
        r.file().fail(name, "found " + std::string(v->kind == NcVariable::Kind::number ? "" : v->typeName + " ") +
                                "dimensions " + v->dimsText() + " with " + std::to_string(v->size()) +
                                " values, expected one number (oFreq imports one " + name + " at a time)");
    const double x = r.file().doubles(*v)[0];
    if (std::isnan(x) || (!allowInfinite && std::isinf(x)))
        r.file().fail(name, "found " + formatNumber(x, 17) + ", expected a finite number");
    return x;
}

// A point per body, (body, space_coordinate) or (space_coordinate) for one body, as Capytaine 3.x writes
// rotation_center and center_of_mass. Bodies whose point is NaN (Capytaine: none defined) are left out.
std::vector<std::pair<std::string, Vector3>> points(Reader& r, const std::string& name) {
    std::vector<std::pair<std::string, Vector3>> out;
    const NcVariable* v = r.find(name);
    if (!v) return out;
    const NetcdfFile& file = r.file();
    const bool perBody = v->dims.size() == 2;
    if (const NcVariable* sc = r.find("space_coordinate")) {
        const std::vector<std::string> xyz = file.strings(*sc);
        if (xyz != std::vector<std::string>{"x", "y", "z"})
            file.fail("space_coordinate", "found " + listText(xyz) + ", expected (x, y, z)");
    }
    if (!(v->kind == NcVariable::Kind::number &&
          ((v->dims.size() == 1 && v->dims[0].name == "space_coordinate") ||
           (perBody && v->dims[1].name == "space_coordinate" && v->dims[0].name == "body")) &&
          v->dims.back().length == 3))
        file.fail(name, "found dimensions " + v->dimsText() +
                            ", expected (body, space_coordinate) or (space_coordinate) of length 3");
    const std::vector<double> p = file.doubles(*v);
    std::vector<std::string> bodies{""};
    if (perBody) {
        bodies = r.strings("body", "the body names of " + name);
        if (bodies.size() != v->dims[0].length)
            file.fail("body", "found " + std::to_string(bodies.size()) + " names, expected " +
                                  std::to_string(v->dims[0].length) + " (the length of " + name + "'s body dimension)");
    }
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        const Vector3 c(p[3 * b], p[3 * b + 1], p[3 * b + 2]);
        if (c.array().isNaN().any()) continue;
        if (!c.allFinite()) file.fail(name, "found an infinite coordinate, expected finite numbers");
        out.emplace_back(bodies[b], c);
    }
    return out;
}

// --- read and check, one group of variables each

// DOFs: rows are influenced_dof, columns radiating_dof; the same DOFs in both, possibly in other orders. Returns
// each radiating entry's position among ds.dofNames.
std::vector<std::size_t> readDofs(Reader& r, const NetcdfFile& file, CapytaineDataset& ds) {
    ds.dofNames = r.strings("influenced_dof", "the DOF names of the dataset's force rows (Capytaine's influenced_dof)");
    const std::vector<std::string> radiating =
        r.strings("radiating_dof", "the DOF names of the dataset's motion columns (Capytaine's radiating_dof)");
    const std::size_t n = ds.dofNames.size();
    if (n == 0) file.fail("influenced_dof", "found no DOFs, expected at least one");
    std::vector<std::size_t> column(radiating.size());  // radiating entry -> position among dofNames
    {
        std::vector<std::string> a = ds.dofNames, b = radiating;
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        if (std::adjacent_find(a.begin(), a.end()) != a.end())
            file.fail("influenced_dof",
                      "found a DOF name twice in " + listText(ds.dofNames) + ", expected distinct names");
        if (a != b)
            file.fail("radiating_dof", "found the DOFs " + listText(radiating) +
                                           ", expected the same DOFs as influenced_dof " + listText(ds.dofNames) +
                                           " (oFreq needs square added mass and damping)");
        for (std::size_t j = 0; j < radiating.size(); ++j)
            column[j] = static_cast<std::size_t>(std::find(ds.dofNames.begin(), ds.dofNames.end(), radiating[j]) -
                                                 ds.dofNames.begin());
    }
    for (const std::string& d : ds.dofNames) r.labels["influenced_dof"].push_back("influenced_dof = " + quoteInput(d));
    for (const std::string& d : radiating) r.labels["radiating_dof"].push_back("radiating_dof = " + quoteInput(d));

    return column;
}

// The frequency dimension: whatever added_mass has besides the two DOF dimensions.
std::string frequencyDimension(const NetcdfFile& file, const NcVariable& am) {
    std::vector<std::string> other;
    for (const NcDimension& d : am.dims)
        if (d.name != "influenced_dof" && d.name != "radiating_dof") other.push_back(d.name);
    static const std::set<std::string> frequencyKinds{"omega", "period", "freq", "wavenumber", "wavelength"};
    if (other.size() != 1 || !frequencyKinds.count(other[0]))
        file.fail("added_mass", "found dimensions " + am.dimsText() +
                                    ", expected (omega, influenced_dof, radiating_dof) in any order, with omega or "
                                    "period, freq, wavenumber or wavelength as the frequency dimension");
    return other[0];
}

// omega: the variable omega along the frequency dimension, or 2 pi / period, or 2 pi freq.
std::vector<double> readOmega(Reader& r, const NetcdfFile& file, CapytaineDataset& ds, const std::string& fdim) {
    std::vector<double> omega;
    r.allowInfinite = true;
    if (const NcVariable* w = r.find("omega"); w && w->dims.size() == 1 && w->dims[0].name == fdim) {
        omega = r.real(*w, {fdim}, "(" + fdim + ")").data;
    } else if (fdim == "period" || fdim == "freq") {
        const NcVariable& p = r.require(fdim, "the frequencies");
        omega = r.real(p, {fdim}, "(" + fdim + ")").data;
        for (double& x : omega) x = fdim == "period" ? (x == 0 ? INFINITY : twoPi / x) : twoPi * x;
        ds.notes.push_back("frequencies: omega = " + std::string(fdim == "period" ? "2 pi / period" : "2 pi freq"));
    } else {
        file.fail("omega", "found no variable omega along the frequency dimension " + fdim +
                               ", expected omega (rad/s) to go with " + fdim);
    }
    return omega;
}

// The file's frequency rows that the dataset keeps.
struct FrequencyRows {
    std::vector<std::size_t> keep;      // file index of each sorted frequency
    std::vector<std::size_t> infinite;  // omega = inf, at most one
    std::size_t inFile = 0;
};

// Keep the finite frequencies (Capytaine's omega = inf gives the infinite-frequency limit, which oFreq does
// not use), sorted increasing.
FrequencyRows readFrequencies(Reader& r, const NetcdfFile& file, CapytaineDataset& ds) {
    const std::string& fdim = ds.frequencyDimension;
    r.allowInfinite = true;
    const std::vector<double> omega = readOmega(r, file, ds, fdim);
    FrequencyRows rows;
    std::vector<std::size_t>& fKeep = rows.keep;
    std::vector<std::size_t>& infiniteIndex = rows.infinite;
    std::vector<double> finite;
    std::vector<std::size_t> finiteIndex;
    for (std::size_t k = 0; k < omega.size(); ++k) {
        if (std::isnan(omega[k]) || omega[k] < 0)
            file.fail(fdim == "omega" ? "omega" : fdim,
                      "found the frequency omega = " + formatNumber(omega[k], 17) + " rad/s, expected omega >= 0");
        if (std::isinf(omega[k])) {
            ds.notes.push_back(
                "frequencies: omega = inf is the infinite-frequency limit: its added mass is the "
                "database's addedMassInfinite, the rest of its values are skipped");
            r.skipIndex.insert(k);
            infiniteIndex.push_back(k);
            continue;
        }
        finite.push_back(omega[k]);
        finiteIndex.push_back(k);
    }
    r.allowInfinite = false;
    r.skipDimension = fdim;
    if (finite.empty()) file.fail("omega", "found no finite frequency, expected at least one");
    const std::vector<std::size_t> fOrder = increasingOrder(finite, {file.name(), 0, 0, "omega"}, "the frequency");
    for (std::size_t k : fOrder) {
        fKeep.push_back(finiteIndex[k]);
        ds.omega.push_back(finite[k]);
    }
    if (!std::is_sorted(fOrder.begin(), fOrder.end()))
        ds.notes.push_back("frequencies: the file's are not in increasing order; sorted (every array with them)");
    {
        std::vector<std::string> l;
        for (double x : omega) l.push_back("omega = " + formatNumber(x, 10) + " rad/s");
        r.labels[fdim] = l;
    }
    rows.inFile = omega.size();

    return rows;
}

// Added mass and damping: (frequency, influenced, radiating) -> one N x N matrix per frequency.
void readRadiation(Reader& r, const NetcdfFile& file, CapytaineDataset& ds, const NcVariable& am,
                   const std::vector<std::size_t>& column, const FrequencyRows& rows) {
    const std::string& fdim = ds.frequencyDimension;
    const std::size_t n = ds.dofNames.size();
    const std::vector<std::size_t>& fKeep = rows.keep;
    const std::vector<std::size_t>& infiniteIndex = rows.infinite;
    if (infiniteIndex.size() > 1)
        file.fail(fdim,
                  "found " + std::to_string(infiniteIndex.size()) + " infinite frequencies, expected at most one");
    const auto matrixAt = [&](const RealArray& a, std::size_t f) {
        MatrixX m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(column[j])) = a.data[(f * n + i) * n + j];
        return m;
    };
    // infinite: where to put the matrix at omega = inf (the added mass's), or null.
    auto matrices = [&](const NcVariable& v, MatrixX* infinite) {
        const RealArray a = r.real(v, {fdim, "influenced_dof", "radiating_dof"},
                                   "(" + fdim + ", influenced_dof, radiating_dof) in any order");
        std::vector<MatrixX> out;
        for (std::size_t f : fKeep) out.push_back(matrixAt(a, f));
        if (infinite && !infiniteIndex.empty()) *infinite = matrixAt(a, infiniteIndex.front());
        return out;
    };
    ds.addedMass = matrices(am, &ds.addedMassInfinite);
    if (ds.addedMassInfinite.size() > 0) {
        // Its values were exempt from the finiteness check with the rest of omega = inf: check them here.
        if (!ds.addedMassInfinite.allFinite()) {
            ds.addedMassInfinite.resize(0, 0);
            ds.notes.push_back("frequencies: the added mass at omega = inf is not finite: no addedMassInfinite");
        }
    }
    ds.damping = matrices(r.require("radiation_damping", "Capytaine's radiation damping"), nullptr);
}

// Complex parts: the labels of the complex dimension say which is re (absent: re first, as Capytaine writes).
int complexReIndex(Reader& r, const NetcdfFile& file, CapytaineDataset& ds) {
    int reIndex = 0;
    if (const NcVariable* c = r.find(complexDim)) {
        const std::vector<std::string> parts = file.strings(*c);
        if (parts.size() != 2 || !((parts[0] == "re" && parts[1] == "im") || (parts[0] == "im" && parts[1] == "re")))
            file.fail(complexDim, "found the labels " + listText(parts) + ", expected (re, im)");
        reIndex = parts[0] == "re" ? 0 : 1;
        for (const std::string& p : parts) r.labels[complexDim].push_back("complex = " + quoteInput(p));
    } else {
        ds.notes.push_back("complex: no labels in the file; taken as (re, im)");
    }

    return reIndex;
}

struct Directions {
    std::vector<std::size_t> order;  // the file's directions in increasing order
    bool axis = true;                // a dimension (else a scalar: one direction squeezed out)
};

// Wave directions: a dimension, or a scalar for a dataset with one direction squeezed out.
Directions readDirections(Reader& r, const NetcdfFile& file, CapytaineDataset& ds) {
    Directions out;
    bool& directionAxis = out.axis;
    const NcVariable& wd = r.require("wave_direction", "the wave directions (rad) of the excitation");
    std::vector<double> directions;
    if (wd.dims.size() == 1 && wd.dims[0].name == "wave_direction") {
        directions = r.real(wd, {"wave_direction"}, "(wave_direction)").data;
    } else if (wd.dims.empty()) {
        directions = r.real(wd, {}, "()").data;
        directionAxis = false;
    } else {
        file.fail("wave_direction", "found dimensions " + wd.dimsText() + ", expected (wave_direction)");
    }
    const std::vector<std::size_t> dOrder = out.order =
        increasingOrder(directions, {file.name(), 0, 0, "wave_direction"}, "the wave direction");
    for (std::size_t k : dOrder) ds.waveDirection.push_back(directions[k]);
    if (!std::is_sorted(dOrder.begin(), dOrder.end()))
        ds.notes.push_back("wave directions: the file's are not in increasing order; sorted");
    {
        std::vector<std::string> l;
        for (double x : directions) l.push_back("wave_direction = " + formatNumber(x, 10) + " rad");
        r.labels["wave_direction"] = l;
    }

    return out;
}

// Excitation: excitation_force, or the sum of its two parts (what Capytaine's excitation_force is).
void readExcitation(Reader& r, const NetcdfFile& file, CapytaineDataset& ds, const Directions& directions,
                    const FrequencyRows& rows, int reIndex) {
    const std::string& fdim = ds.frequencyDimension;
    const std::size_t n = ds.dofNames.size(), nfFile = rows.inFile;
    const bool directionAxis = directions.axis;
    const std::vector<std::size_t>& dOrder = directions.order;
    const std::vector<std::size_t>& fKeep = rows.keep;
    std::vector<std::string> excitationOrder{fdim, "influenced_dof"};
    if (directionAxis) excitationOrder.insert(excitationOrder.begin(), "wave_direction");
    const std::string excitationExpected =
        std::string(directionAxis ? "(wave_direction, " : "(") + fdim + ", influenced_dof) and complex, in any order";
    ComplexArray ex;
    if (const NcVariable* e = r.find("excitation_force")) {
        ex = r.complex(*e, excitationOrder, excitationExpected, reIndex);
        ds.excitationSource = "excitation_force";
    } else {
        const NcVariable* d = file.find("diffraction_force");
        const NcVariable* fk = file.find("Froude_Krylov_force");
        if (!d || !fk)
            file.fail("excitation_force",
                      "found no variable excitation_force" +
                          std::string(d    ? " and no Froude_Krylov_force"
                                      : fk ? " and no diffraction_force"
                                           : "") +
                          ", expected excitation_force or both diffraction_force and Froude_Krylov_force");
        r.require("diffraction_force", "");
        r.require("Froude_Krylov_force", "");
        ex = r.complex(*d, excitationOrder, excitationExpected, reIndex);
        const ComplexArray exFk = r.complex(*fk, excitationOrder, excitationExpected, reIndex);
        for (std::size_t k = 0; k < ex.data.size(); ++k) ex.data[k] += exFk.data[k];
        ds.excitationSource = "diffraction_force + Froude_Krylov_force";
    }
    for (std::size_t dk : dOrder) {
        MatrixXc e(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(fKeep.size()));
        for (std::size_t k = 0; k < fKeep.size(); ++k)
            for (std::size_t i = 0; i < n; ++i)
                e(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
                    ex.data[(dk * nfFile + fKeep[k]) * n + i];
        ds.excitation.push_back(std::move(e));
    }
}

// Hydrostatics, inertia, the points and the environment, where present.
void readStatics(Reader& r, const NetcdfFile& file, CapytaineDataset& ds, const std::vector<std::size_t>& column) {
    const std::size_t n = ds.dofNames.size();
    // Hydrostatics and inertia, if present: (influenced, radiating).
    auto square = [&](const char* name) -> std::optional<MatrixX> {
        const NcVariable* v = r.find(name);
        if (!v) return std::nullopt;
        const RealArray a = r.real(*v, {"influenced_dof", "radiating_dof"}, "(influenced_dof, radiating_dof)");
        MatrixX m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(column[j])) = a.data[i * n + j];
        return m;
    };
    ds.hydrostaticStiffness = square("hydrostatic_stiffness");
    ds.inertiaMatrix = square("inertia_matrix");

    // Rotation centres (Capytaine 3.x writes them; 2.x does not) and centres of mass (3.x, for a cross-check).
    ds.rotationCentres = points(r, "rotation_center");
    ds.centresOfMass = points(r, "center_of_mass");

    ds.rho = scalar(r, "rho", false);
    ds.g = scalar(r, "g", false);
    for (const auto& [name, value, what] : {std::tuple{"rho", ds.rho, "water density (kg/m^3)"},
                                            std::tuple{"g", ds.g, "gravitational acceleration (m/s^2)"}})
        if (value && !(*value > 0))
            file.fail(name, "found " + formatNumber(*value, 17) + ", expected a positive " + what);
    ds.waterDepth = scalar(r, "water_depth", true);
    if (ds.waterDepth && !(*ds.waterDepth > 0))
        file.fail("water_depth",
                  "found " + formatNumber(*ds.waterDepth, 17) + ", expected a depth > 0 (inf: deep water)");
    if (const std::optional<double> u = scalar(r, "forward_speed", false); u && *u != 0)
        file.fail("forward_speed", "found " + formatNumber(*u, 17) +
                                       " m/s, expected 0 (oFreq has no forward-speed or encounter-frequency terms)");
    if (file.find("encounter_omega"))
        file.fail("encounter_omega", "found encounter frequencies, expected a dataset without forward speed");
}

}  // namespace

CapytaineDataset readCapytaineDataset(const NetcdfFile& file) {
    CapytaineDataset ds;
    ds.file = file.name();
    ds.format = file.formatName();
    ds.version = file.globalText("capytaine_version").value_or("");
    Reader r(file);
    const std::vector<std::size_t> column = readDofs(r, file, ds);
    const NcVariable& am = r.require("added_mass", "Capytaine's added mass (a radiation dataset)");
    ds.frequencyDimension = frequencyDimension(file, am);
    const FrequencyRows rows = readFrequencies(r, file, ds);
    readRadiation(r, file, ds, am, column, rows);
    const int reIndex = complexReIndex(r, file, ds);
    const Directions directions = readDirections(r, file, ds);
    readExcitation(r, file, ds, directions, rows, reIndex);
    readStatics(r, file, ds, column);
    for (const NcVariable& v : file.variables()) (r.used(v.name) ? ds.read : ds.ignored).push_back(v.name);
    return ds;
}

CapytaineDataset readCapytaineDataset(const std::filesystem::path& path, const std::string& displayName) {
    const std::string bytes = readRegularFile(path, displayName, {displayName, 0, 0, ""});
    checkNetcdfBytes(bytes, displayName);
    CapytaineDataset ds;
    const IsolationLimits limits{(std::uint64_t{64} << 20) + 8 * std::uint64_t{bytes.size()}, 20};
    runIsolated([&] { ds = readCapytaineDataset(NetcdfFile(bytes, displayName)); }, displayName, limits);
    return ds;
}

}  // namespace ofreq::import::capytaine
