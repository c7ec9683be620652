#include "importers/nemoh/NemohImport.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <optional>
#include <set>

#include "core/Names.hpp"
#include "core/NumberFormat.hpp"
#include "core/Text.hpp"
#include "importers/ImportText.hpp"
#include "importers/WaveNumber.hpp"
#include "importers/nemoh/NemohCal.hpp"
#include "importers/nemoh/NemohConventions.hpp"
#include "importers/nemoh/NemohMatrix.hpp"
#include "importers/nemoh/NemohTec.hpp"

namespace ofreq::import::nemoh {
namespace fs = std::filesystem;
namespace {

std::string num(double x) {
    return formatNumber(x, 10);
}

// "mesh\float.dat" -> "float"
std::string meshStem(const std::string& meshFile) {
    std::string s = meshFile;
    const auto slash = s.find_last_of("/\\");
    if (slash != std::string::npos) s = s.substr(slash + 1);
    const auto dot = s.rfind('.');
    if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
    return s;
}

std::string dofList(const std::vector<Dof>& dofs) {
    std::string s;
    for (Dof d : dofs) s += (s.empty() ? "" : " ") + std::string(dofName(d));
    return "(" + s + ")";
}

// The files of the run, named for messages relative to what the user typed.
struct RunFiles {
    fs::path dir;
    std::string label;
    std::string resultsName;  // "results" (v3) or "Results" (v2)

    fs::path path(const std::string& rel) const { return dir / rel; }
    std::string name(const std::string& rel) const {
        return label.empty() ? rel : (fs::path(label) / rel).generic_string();
    }
    TextFile open(const std::string& rel) const { return TextFile(path(rel), name(rel)); }
    bool exists(const std::string& rel) const {
        std::error_code ec;
        return fs::exists(path(rel), ec);  // what is there is checked by TextFile (regular files only)
    }
};

// Where (body, DOF) sits in a Mechanics matrix: 6 N_bodies rows (hydrosCal, surge..yaw per body) or one per DOF
// of Nemoh.cal (the RAO step's N_dof x N_dof).
class MatrixLayout {
public:
    MatrixLayout(const NemohCal& cal, const SquareMatrix& m, const TextFile& f, const std::string& what) : cal_(cal) {
        const std::size_t n = static_cast<std::size_t>(m.values.rows());
        sixPerBody_ = n == 6 * cal.bodies.size();
        if (!sixPerBody_ && n != cal.totalDofs())
            f.fail(m.rowLines.back(), "found a " + std::to_string(n) + " x " + std::to_string(n) +
                                          " matrix, expected " + std::to_string(6 * cal.bodies.size()) + " x " +
                                          std::to_string(6 * cal.bodies.size()) + " (6 per body) or " +
                                          std::to_string(cal.totalDofs()) + " x " + std::to_string(cal.totalDofs()) +
                                          " (the DOFs of Nemoh.cal) (" + what + ")");
    }
    bool sixPerBody() const { return sixPerBody_; }
    Eigen::Index index(std::size_t body, std::size_t k) const {
        if (sixPerBody_) return static_cast<Eigen::Index>(6 * body + dofIndex(cal_.bodies[body].dofs[k]));
        std::size_t offset = 0;
        for (std::size_t b = 0; b < body; ++b) offset += cal_.bodies[b].dofs.size();
        return static_cast<Eigen::Index>(offset + k);
    }

private:
    const NemohCal& cal_;
    bool sixPerBody_ = false;
};

// The block of rows of body a's DOFs and columns of body b's, in Nemoh.cal's DOF order.
MatrixX block(const MatrixX& m, const MatrixLayout& layout, const NemohCal& cal, std::size_t a, std::size_t b) {
    const std::size_t na = cal.bodies[a].dofs.size(), nb = cal.bodies[b].dofs.size();
    MatrixX out(static_cast<Eigen::Index>(na), static_cast<Eigen::Index>(nb));
    for (std::size_t i = 0; i < na; ++i)
        for (std::size_t j = 0; j < nb; ++j)
            out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m(layout.index(a, i), layout.index(b, j));
    return out;
}

// Checks the label lines of a .tec file against Nemoh.cal's generalised forces (body, index within the body).
void checkLabels(const TecFile& t, const TextFile& f, const NemohCal& cal) {
    std::size_t k = 0;
    const std::size_t n = cal.totalDofs();
    if (t.labels.size() != n)
        f.fail(t.labelLines.back(), "found " + std::to_string(t.labels.size()) +
                                        " generalised-force labels, expected " + std::to_string(n) +
                                        " (the DOFs of Nemoh.cal's bodies)");
    for (std::size_t b = 0; b < cal.bodies.size(); ++b)
        for (std::size_t j = 0; j < cal.bodies[b].dofs.size(); ++j, ++k)
            if (t.labels[k].first != static_cast<int>(b + 1) || t.labels[k].second != static_cast<int>(j + 1))
                f.fail(t.labelLines[k], "found the label of body " + std::to_string(t.labels[k].first) + " force " +
                                            std::to_string(t.labels[k].second) + ", expected body " +
                                            std::to_string(b + 1) + " force " + std::to_string(j + 1) +
                                            " (Nemoh.cal's order)");
}

// The frequency column of every zone must be the first zone's (NEMOH writes one grid).
void checkSameFrequencies(const TecFile& t, const TextFile& f, const std::vector<double>& reference,
                          const std::string& referenceName) {
    for (const TecZone& z : t.zones) {
        if (z.rows.size() != reference.size())
            f.fail(z.titleLine, "found I=" + std::to_string(z.rows.size()) + " rows in zone '" + quoteInput(z.title) +
                                    "', expected " + std::to_string(reference.size()) + " (the frequencies of " +
                                    referenceName + ")");
        for (std::size_t r = 0; r < z.rows.size(); ++r)
            if (std::abs(z.rows[r][0] - reference[r]) > 1e-6 * std::abs(reference[r]))
                f.fail(z.rowLines[r], "found the frequency value " + num(z.rows[r][0]) + ", expected " +
                                          num(reference[r]) + " (row " + std::to_string(r + 1) + " of " +
                                          referenceName + ")");
    }
}

// The value after "beta =" in an excitation zone title; none when Fortran printed ******* (F7.3 overflow).
std::optional<double> zoneDirection(const TecZone& z, const TextFile& f) {
    const auto at = z.title.find('=');
    if (at == std::string::npos)
        f.fail(z.titleLine,
               "found the zone title '" + quoteInput(z.title) + "', expected 'Excitation force - beta = B deg'");
    const std::string rest = z.title.substr(at + 1);
    std::size_t k = rest.find_first_not_of(' ');
    if (k != std::string::npos && rest[k] == '*') return std::nullopt;
    const auto end = rest.find(' ', k);
    double v = 0;
    if (k == std::string::npos ||
        !parseNumber(std::string_view(rest).substr(k, end == std::string::npos ? end : end - k), v) ||
        !std::isfinite(v))
        f.fail(z.titleLine,
               "found the zone title '" + quoteInput(z.title) + "', expected 'Excitation force - beta = B deg'");
    return v;
}

bool isZero(const MatrixX& m) {
    return m.size() == 0 || m.cwiseAbs().maxCoeff() == 0;
}

// A nonzero entry of m coupling two different bodies (a cross-body user force or mass, which the importer does
// not write): an error naming its row's line.
void requireNoCoupling(const SquareMatrix& m, const MatrixLayout& layout, const NemohCal& cal, const TextFile& f,
                       const std::vector<std::string>& names, const std::string& what) {
    for (std::size_t a = 0; a < cal.bodies.size(); ++a)
        for (std::size_t b = 0; b < cal.bodies.size(); ++b) {
            if (a == b) continue;
            for (std::size_t i = 0; i < cal.bodies[a].dofs.size(); ++i)
                for (std::size_t j = 0; j < cal.bodies[b].dofs.size(); ++j) {
                    const double v = m.values(layout.index(a, i), layout.index(b, j));
                    if (v != 0)
                        f.fail(m.rowLines[static_cast<std::size_t>(layout.index(a, i))],
                               "found " + num(v) + " coupling " + names[a] + " " +
                                   std::string(dofName(cal.bodies[a].dofs[i])) + " to " + names[b] + " " +
                                   std::string(dofName(cal.bodies[b].dofs[j])) + " (column " +
                                   std::to_string(layout.index(b, j) + 1) +
                                   "), expected no coupling between bodies in the " + what +
                                   " (nemohToOFreq writes each body's own block only)");
                }
        }
}

// --- read and check: Nemoh.cal's bodies and points

// -bodies, else the mesh files' names where they are usable names, else body1, body2, ...
std::vector<std::string> bodyNames(const ImportRequest& r, const NemohCal& cal, const TextFile& calFile) {
    const std::size_t nb = cal.bodies.size();
    std::vector<std::string> names = r.bodies;
    if (!names.empty() && names.size() != nb)  // the option named as the user typed it
        throw InputError({calFile.name(), 0, 0, ""},
                         (r.bodiesOption == "-body" ? std::string("found one name in -body")
                                                    : "found " + std::to_string(names.size()) + " names in -bodies") +
                             ", expected " + std::to_string(nb) + " (the bodies of Nemoh.cal)");
    if (names.empty()) {
        std::set<std::string> seen;
        for (const NemohBody& b : cal.bodies) names.push_back(meshStem(b.meshFile));
        bool usable = true;
        for (const std::string& n : names) usable = usable && isKeywordPathName(n) && seen.insert(n).second;
        if (!usable)
            for (std::size_t b = 0; b < nb; ++b) names[b] = "body" + std::to_string(b + 1);
        return names;
    }
    // -bodies: the one rule for names that become paths (core/Names), which are also keywords of constant/bodies.
    std::set<std::string> seen;
    for (const std::string& n : names) {
        checkKeywordPathName(n, {"", 0, 0, r.bodiesOption}, "body");
        if (!seen.insert(n).second)
            throw InputError({"", 0, 0, r.bodiesOption},
                             "found the body name '" + n + "' twice, expected distinct names");
    }
    return names;
}

struct ReferencePoints {
    std::vector<Vector3> at;
    std::vector<std::string> from;  // where each came from, for the log and the metadata
};

// Nemoh.cal's rotation centre for a body with rotations (a -referencePoint must equal it), else -referencePoint,
// else the origin.
ReferencePoints referencePoints(const ImportRequest& r, const NemohCal& cal, const TextFile& calFile,
                                const std::vector<std::string>& names) {
    const std::size_t nb = cal.bodies.size();
    const std::vector<Vector3> given = referencePointsByBody(r.referencePoints, names);
    if (!given.empty() && given.size() != nb)
        throw InputError({calFile.name(), 0, 0, ""}, "found " + std::to_string(given.size()) +
                                                         " points in -referencePoint, expected " + std::to_string(nb) +
                                                         " (one per body of Nemoh.cal)");
    ReferencePoints p{std::vector<Vector3>(nb, Vector3::Zero()), std::vector<std::string>(nb)};
    for (std::size_t b = 0; b < nb; ++b) {
        const NemohBody& body = cal.bodies[b];
        if (body.rotationCentre) {
            p.at[b] = *body.rotationCentre;
            p.from[b] = "Nemoh.cal (the point of its rotational modes)";
            if (!given.empty() && (given[b] - p.at[b]).norm() > 1e-9 * std::max(1.0, p.at[b].norm()))
                throw InputError({calFile.name(), body.line, body.line, ""},
                                 "found the -referencePoint point " + pointText(given[b]) + " for " + names[b] +
                                     ", expected Nemoh.cal's rotation centre " + pointText(p.at[b]) +
                                     ": NEMOH computed the coefficients about it");
        } else if (!given.empty()) {
            p.at[b] = given[b];
            p.from[b] = "-referencePoint (no rotational DOF in Nemoh.cal)";
        } else {
            p.from[b] = "the origin (no rotational DOF in Nemoh.cal, no -referencePoint)";
        }
    }
    return p;
}

// --- read and check: the radiation and excitation results

// One zone per radiation problem, titled 'Motion of body B in DoF J' in Nemoh.cal's order.
void checkRadiationZones(const TecFile& rad, const TextFile& radFile, const NemohCal& cal) {
    const std::size_t n = cal.totalDofs();
    if (rad.zones.size() != n)
        radFile.fail(rad.zones.back().titleLine, "found " + std::to_string(rad.zones.size()) + " zones, expected " +
                                                     std::to_string(n) +
                                                     " (one per DOF of Nemoh.cal: the radiation problems)");
    std::size_t k = 0;
    for (std::size_t b = 0; b < cal.bodies.size(); ++b)
        for (std::size_t j = 0; j < cal.bodies[b].dofs.size(); ++j, ++k) {
            const std::vector<int> ints = integersIn(rad.zones[k].title);
            if (ints.size() < 2 || ints[0] != static_cast<int>(b + 1) || ints[1] != static_cast<int>(j + 1))
                radFile.fail(rad.zones[k].titleLine, "found the zone '" + quoteInput(rad.zones[k].title) +
                                                         "', expected 'Motion of body " + std::to_string(b + 1) +
                                                         " in DoF " + std::to_string(j + 1) + "'");
        }
}

// The excitation's frequency variable as the radiation's, one zone per direction of Nemoh.cal.
void checkExcitationZones(const TecFile& exc, const TextFile& excFile, const TecFile& rad, const NemohCal& cal,
                          const std::string& radName) {
    if (exc.variable != rad.variable)
        excFile.fail(0, "found the frequency variable \"" + quoteInput(exc.variableText) + "\", expected \"" +
                            quoteInput(rad.variableText) + "\" like " + radName);
    if (exc.zones.size() != static_cast<std::size_t>(cal.nDirections))
        excFile.fail(exc.zones.back().titleLine, "found " + std::to_string(exc.zones.size()) + " zones, expected " +
                                                     std::to_string(cal.nDirections) +
                                                     " (one per wave direction of Nemoh.cal, line " +
                                                     std::to_string(cal.directionsLine) + ")");
}

struct Frequencies {
    std::vector<double> omega;    // rad/s, in the files' row order
    std::vector<std::size_t> fo;  // the rows in increasing omega
};

// Frequencies: the column's variable -> omega; strictly monotonic, sorted increasing.
Frequencies frequencies(const TecFile& rad, const TextFile& radFile, const std::vector<double>& column) {
    const std::size_t nf = column.size();
    Frequencies f{std::vector<double>(nf), std::vector<std::size_t>(nf)};
    std::vector<double>& omega = f.omega;
    for (std::size_t r = 0; r < nf; ++r) {
        omega[r] = toOmega(rad.variable, column[r]);
        if (!(omega[r] > 0) || !std::isfinite(omega[r]))
            radFile.fail(rad.zones[0].rowLines[r], "found the frequency value " + num(column[r]) + " (" +
                                                       rad.variableText + "), expected a positive frequency");
    }
    std::iota(f.fo.begin(), f.fo.end(), 0);
    if (nf < 2) return f;
    const bool up = omega[1] > omega[0];
    for (std::size_t r = 1; r < nf; ++r)
        if (!(up ? omega[r] > omega[r - 1] : omega[r] < omega[r - 1]))
            radFile.fail(rad.zones[0].rowLines[r], "found omega = " + num(omega[r]) + " rad/s after " +
                                                       num(omega[r - 1]) + ", expected a strictly " +
                                                       (up ? "increasing" : "decreasing") +
                                                       " (monotonic) frequency grid");
    if (!up) std::reverse(f.fo.begin(), f.fo.end());
    return f;
}

// Directions: Nemoh.cal's, checked against the zone titles (F7.3); returns their order, increasing.
std::vector<std::size_t> directionOrder(const NemohCal& cal, const TextFile& calFile, const TecFile& exc,
                                        const TextFile& excFile) {
    const std::vector<double> calDirs = cal.directions();
    for (std::size_t d = 0; d < calDirs.size(); ++d) {
        const std::optional<double> title = zoneDirection(exc.zones[d], excFile);
        if (title && std::abs(*title - calDirs[d]) > 2e-3)
            excFile.fail(exc.zones[d].titleLine, "found beta = " + num(*title) + " deg, expected " + num(calDirs[d]) +
                                                     " (direction " + std::to_string(d + 1) + " of Nemoh.cal, line " +
                                                     std::to_string(cal.directionsLine) + ")");
    }
    std::vector<std::size_t> dorder(calDirs.size());
    std::iota(dorder.begin(), dorder.end(), 0);
    std::stable_sort(dorder.begin(), dorder.end(),
                     [&](std::size_t a, std::size_t b) { return calDirs[a] < calDirs[b]; });
    for (std::size_t k = 1; k < dorder.size(); ++k)
        if (calDirs[dorder[k]] == calDirs[dorder[k - 1]])
            calFile.fail(static_cast<std::size_t>(cal.directionsLine - 1),
                         "found the direction " + num(calDirs[dorder[k]]) + " twice, expected distinct directions");
    return dorder;
}

// --- convert: one database per body

// Everything a body's database is made of.
struct NemohResults {
    const NemohCal& cal;
    const TecFile& rad;
    const TecFile& exc;
    const TextFile& excFile;
    const Frequencies& freq;
    const std::vector<std::size_t>& dorder;
    const SquareMatrix& kh;
    const MatrixLayout& khLayout;
    std::vector<std::size_t> offsets;  // each body's first DOF among Nemoh.cal's
};

// A and B of `owner`'s forces from `other`'s motions at row r: zone = motion (column), pair = force (row).
MatrixX radiationBlock(const NemohResults& n, std::size_t owner, std::size_t other, std::size_t r, int which) {
    const std::size_t rows = n.cal.bodies[owner].dofs.size(), cols = n.cal.bodies[other].dofs.size();
    MatrixX m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < cols; ++j)
            m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                n.rad.zones[n.offsets[other] + j].rows[r][1 + 2 * (n.offsets[owner] + i) + which];
    return m;
}

// Body b's excitation for direction d, converted to exp(+i omega t) about the origin (NemohConventions).
MatrixXc excitationBlock(const NemohResults& n, std::size_t b, std::size_t d, const std::string& name) {
    const NemohCal& cal = n.cal;
    const std::size_t nbDof = cal.bodies[b].dofs.size(), nf = n.freq.fo.size();
    const double beta = cal.directions()[d];
    MatrixXc e(static_cast<Eigen::Index>(nbDof), static_cast<Eigen::Index>(nf));
    for (std::size_t j = 0; j < nf; ++j) {
        const std::size_t r = n.freq.fo[j];
        const double k = waveNumber(n.freq.omega[r], cal.depth, cal.g);
        for (std::size_t i = 0; i < nbDof; ++i) {
            const double amp = n.exc.zones[d].rows[r][1 + 2 * (n.offsets[b] + i)];
            const double angle = n.exc.zones[d].rows[r][2 + 2 * (n.offsets[b] + i)];
            if (amp < 0)
                n.excFile.fail(n.exc.zones[d].rowLines[r], "found the amplitude " + num(amp) + ", expected |F| >= 0");
            const Complex x = excitationToOFreq(amp, angle, k, cal.xEff, cal.yEff, beta);
            if (!std::isfinite(x.real()) || !std::isfinite(x.imag()))
                n.excFile.fail(n.exc.zones[d].rowLines[r],
                               "found the amplitude " + num(amp) + " and phase " + num(angle) + " of " + name +
                                   "'s DOF " + std::to_string(i + 1) + ", which give a " +
                                   "non-finite excitation in oFreq's convention, expected a finite one");
            e(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = x;
        }
    }
    return e;
}

std::vector<std::string> databaseMetadata(const NemohResults& n, std::size_t b, const std::string& dirLabel,
                                          const std::string& fileList, const ReferencePoints& points) {
    const NemohCal& cal = n.cal;
    return {
        "program " + dictionaryString("NEMOH"),
        "directory " + dictionaryString(dirLabel),
        "files " + dictionaryString(fileList),
        "body " + dictionaryString(std::to_string(b + 1) + " of " + std::to_string(cal.bodies.size()) + ", mesh " +
                                   cal.bodies[b].meshFile),
        "rho " + num(cal.rho),
        "g " + num(cal.g),
        std::string("waterDepth ") + (cal.depth > 0 ? num(cal.depth) : std::string("infinite")),
        "referencePoint " + pointText(points.at[b]),
        "referencePointFrom " + dictionaryString(points.from[b]),
        "timeConvention " + dictionaryString("exp(-i omega t) in NEMOH ([-w^2 (M+A) - i w B + K] X = F); converted to "
                                             "exp(+i omega t): F = |F| exp(-i angle), angle in radians"),
        "waveReferencePoint (" + num(cal.xEff) + " " + num(cal.yEff) + ")",
        "phaseReference " +
            dictionaryString("NEMOH: incident wave at (XEFF, YEFF); here: at the global origin, F = |F| "
                             "exp(-i angle) exp(-i k (XEFF cos(beta) + YEFF sin(beta)))"),
        "frequencyColumn " + dictionaryString(n.rad.variableText),
        "headings " + dictionaryString("unchanged: the direction the waves travel, from +x towards +y, degrees"),
    };
}

HydroDatabase bodyDatabase(const NemohResults& n, std::size_t b, const std::vector<std::string>& names,
                           const ReferencePoints& points, const std::string& dirLabel, const std::string& fileList) {
    const NemohCal& cal = n.cal;
    const std::vector<double> calDirs = cal.directions();
    HydroDatabase db;
    db.name = names[b];
    db.dofs = cal.bodies[b].dofs;
    db.referencePoint = points.at[b];
    for (std::size_t r : n.freq.fo) db.frequencies.push_back(n.freq.omega[r]);
    for (std::size_t d : n.dorder) db.directions.push_back(calDirs[d]);
    db.hydrostaticStiffness = block(n.kh.values, n.khLayout, cal, b, b);
    for (std::size_t r : n.freq.fo) {
        db.addedMass.push_back(radiationBlock(n, b, b, r, 0));
        db.damping.push_back(radiationBlock(n, b, b, r, 1));
    }
    for (std::size_t d : n.dorder) db.excitation.push_back(excitationBlock(n, b, d, names[b]));
    for (std::size_t c = 0; c < cal.bodies.size(); ++c) {
        if (c == b) continue;
        HydroCrossBlock x;
        x.otherName = names[c];
        for (std::size_t r : n.freq.fo) {
            x.addedMass.push_back(radiationBlock(n, b, c, r, 0));
            x.damping.push_back(radiationBlock(n, b, c, r, 1));
        }
        const MatrixX k = block(n.kh.values, n.khLayout, cal, b, c);
        if (!isZero(k)) x.stiffness = k;
        db.crossBody.push_back(std::move(x));
    }
    db.metadata = databaseMetadata(n, b, dirLabel, fileList, points);
    return db;
}

// --- convert: Mechanics/Inertia.dat -> bodies, Km.dat and Badd.dat -> reactive user forces

// Body b's 6 x 6 rigid-body block of Inertia.dat (surge..yaw) and the row it starts on.
Matrix6 bodyMassBlock(const SquareMatrix& m, const MatrixLayout& layout, const NemohCal& cal, std::size_t b,
                      const TextFile& f, const std::string& name) {
    Matrix6 m6 = Matrix6::Zero();
    if (layout.sixPerBody())
        return m.values.block<6, 6>(static_cast<Eigen::Index>(6 * b), static_cast<Eigen::Index>(6 * b));
    if (cal.bodies[b].dofs.size() != 6)
        f.fail(m.rowLines.back(), "found only the rows of " + name + "'s DOFs " + dofList(cal.bodies[b].dofs) +
                                      ", expected the 6 N_bodies x 6 N_bodies form (hydrosCal's) to recover "
                                      "its mass, centre of mass and inertia");
    for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t j = 0; j < 6; ++j)
            m6(dofIndex(cal.bodies[b].dofs[i]), dofIndex(cal.bodies[b].dofs[j])) =
                m.values(layout.index(b, i), layout.index(b, j));
    return m6;
}

ImportedBody inertiaBody(const SquareMatrix& m, const MatrixLayout& layout, const NemohCal& cal, std::size_t b,
                         const TextFile& f, const std::string& name, const Vector3& at) {
    const Matrix6 m6 = bodyMassBlock(m, layout, cal, b, f, name);
    const Eigen::Index r0 = layout.sixPerBody() ? static_cast<Eigen::Index>(6 * b) : layout.index(b, 0);
    const Matrix3 rot = m6.bottomRightCorner<3, 3>();
    if ((rot - rot.transpose()).cwiseAbs().maxCoeff() > 1e-6 * m6.cwiseAbs().maxCoeff())
        f.fail(m.rowLines[static_cast<std::size_t>(r0 + 3)],
               "found an unsymmetric rotational block in " + name +
                   "'s mass matrix, expected the symmetric inertia about the reference point");
    ImportedBody body;
    try {
        body = rigidBodyFromMassMatrix(m6, at, name + "'s block of Mechanics/Inertia.dat");
    } catch (const std::runtime_error& e) {
        f.fail(m.rowLines[static_cast<std::size_t>(r0)],
               std::string("found ") + e.what() + ", expected a rigid-body mass matrix");
    }
    if (!std::isfinite(body.mass) || !body.centreOfMass.allFinite() || !body.inertia.allFinite())
        f.fail(m.rowLines[static_cast<std::size_t>(r0)],
               "found " + name + "'s block (largest entry " + num(m6.cwiseAbs().maxCoeff()) +
                   "), whose mass, centre of mass or inertia about it is not finite, expected finite mass, " +
                   "centreOfMass and inertia of constant/bodies");
    return body;
}

std::vector<ImportedBody> readInertia(const RunFiles& run, const NemohCal& cal, const std::vector<std::string>& names,
                                      const ReferencePoints& points, std::string& fileList, Log& log) {
    std::vector<ImportedBody> bodies;
    if (!run.exists("Mechanics/Inertia.dat")) {
        log.note("no Mechanics/Inertia.dat: constant/bodies not written");
        return bodies;
    }
    const TextFile f = run.open("Mechanics/Inertia.dat");
    const SquareMatrix m = readSquareMatrix(f, "mass matrix");
    const MatrixLayout layout(cal, m, f, "mass matrix");
    requireNoCoupling(m, layout, cal, f, names, "mass matrix");
    for (std::size_t b = 0; b < cal.bodies.size(); ++b) {
        ImportedBody body = inertiaBody(m, layout, cal, b, f, names[b], points.at[b]);
        body.name = names[b];
        body.referencePoint = points.at[b];
        if (cal.bodies[b].dofs.size() < 6) body.dofs = cal.bodies[b].dofs;
        body.hydroBody = names[b];
        body.comment = "NEMOH " + run.label + ", body " + std::to_string(b + 1) +
                       ": Mechanics/Inertia.dat about the reference point " + pointText(points.at[b]);
        log.note(names[b] + ": mass " + num(body.mass) + " kg, centre of mass " + pointText(body.centreOfMass) +
                 " (Mechanics/Inertia.dat about " + pointText(points.at[b]) + ")");
        bodies.push_back(std::move(body));
    }
    fileList += " Mechanics/Inertia.dat";
    return bodies;
}

std::vector<ImportedForce> readUserForces(const RunFiles& run, const NemohCal& cal,
                                          const std::vector<std::string>& names, std::string& fileList,
                                          std::vector<std::vector<std::string>>& forcesOf, Log& log) {
    std::vector<ImportedForce> forces;
    for (const auto& [file, order, suffix, what] :
         {std::tuple<const char*, int, const char*, const char*>{"Mechanics/Km.dat", 0, "Km", "additional stiffness"},
          std::tuple<const char*, int, const char*, const char*>{"Mechanics/Badd.dat", 1, "Badd",
                                                                 "additional damping"}}) {
        if (!run.exists(file)) continue;
        const TextFile f = run.open(file);
        const SquareMatrix m = readSquareMatrix(f, what);
        const MatrixLayout layout(cal, m, f, what);
        requireNoCoupling(m, layout, cal, f, names, what);
        fileList += std::string(" ") + file;
        for (std::size_t b = 0; b < cal.bodies.size(); ++b) {
            const MatrixX k = block(m.values, layout, cal, b, b);
            if (isZero(k)) continue;
            ImportedForce force;
            force.name = names[b] + suffix;
            force.orders[order] = k;
            force.comment = std::string("NEMOH ") + file + ", " + names[b] + "'s block (" + what + ", " +
                            (order == 0 ? "N/m, N, N m" : "N s/m, N s, N m s") + "), the body's DOF order";
            forcesOf[b].push_back(force.name);
            log.note(std::string(file) + ": " + names[b] + " " + what + " -> reactive force " + force.name +
                     " (order " + std::to_string(order) + ")");
            forces.push_back(std::move(force));
        }
    }
    return forces;
}

void logRun(const NemohCal& cal, const std::vector<std::string>& names, const ReferencePoints& points, Log& log) {
    log.note("Nemoh.cal: rho " + num(cal.rho) + " kg/m^3, g " + num(cal.g) + " m/s^2, depth " +
             (cal.depth > 0 ? num(cal.depth) + " m" : std::string("infinite")) + ", wave measurement point (" +
             num(cal.xEff) + " " + num(cal.yEff) + ")");
    for (std::size_t b = 0; b < cal.bodies.size(); ++b)
        log.note("body " + std::to_string(b + 1) + " '" + names[b] + "' (mesh " + cal.bodies[b].meshFile + "): dofs " +
                 dofList(cal.bodies[b].dofs) + ", reference point " + pointText(points.at[b]) + " from " +
                 points.from[b]);
}

void logGrid(const TecFile& rad, const Frequencies& f, const NemohCal& cal, const std::vector<std::size_t>& dorder,
             Log& log) {
    log.note(std::to_string(f.fo.size()) + " frequencies (column \"" + rad.variableText + "\") from " +
             num(f.omega[f.fo.front()]) + " to " + num(f.omega[f.fo.back()]) + " rad/s" +
             (f.fo.front() != 0 ? " (listed in decreasing omega, sorted)" : ""));
    std::string s;
    for (std::size_t d : dorder) s += " " + num(cal.directions()[d]);
    log.note(std::to_string(dorder.size()) + " directions (degrees):" + s);
}

}  // namespace

ImportedCase importNemoh(const ImportRequest& r, const NemohOptions&, Log& log) {
    std::error_code ec;
    if (!fs::is_directory(r.input, ec))
        throw InputError(
            {}, "found no directory " + quoteInput(r.input) + ", expected a NEMOH run directory holding Nemoh.cal");
    log.note("reading " + r.input);
    RunFiles run{r.input, r.input, "results"};
    if (!run.exists("results/RadiationCoefficients.tec") && run.exists("Results/RadiationCoefficients.tec"))
        run.resultsName = "Results";

    // Read and check: Nemoh.cal (bodies, DOFs, rotation centres, environment, directions), then the results.
    const TextFile calFile = run.open("Nemoh.cal");
    const NemohCal cal = readNemohCal(calFile);
    const std::vector<std::string> names = bodyNames(r, cal, calFile);
    const ReferencePoints points = referencePoints(r, cal, calFile, names);
    logRun(cal, names, points, log);
    const std::string radName = run.resultsName + "/RadiationCoefficients.tec";
    const std::string excName = run.resultsName + "/ExcitationForce.tec";
    const TextFile radFile = run.open(radName);
    const TecFile rad = readNemohTec(radFile);
    checkLabels(rad, radFile, cal);
    checkRadiationZones(rad, radFile, cal);
    std::vector<double> column;
    for (const auto& row : rad.zones[0].rows) column.push_back(row[0]);
    checkSameFrequencies(rad, radFile, column, radName);
    const TextFile excFile = run.open(excName);
    const TecFile exc = readNemohTec(excFile);
    checkLabels(exc, excFile, cal);
    checkExcitationZones(exc, excFile, rad, cal, radName);
    checkSameFrequencies(exc, excFile, column, radName);
    const Frequencies freq = frequencies(rad, radFile, column);
    const std::vector<std::size_t> dorder = directionOrder(cal, calFile, exc, excFile);
    logGrid(rad, freq, cal, dorder, log);
    const TextFile khFile = run.open("Mechanics/Kh.dat");
    const SquareMatrix kh = readSquareMatrix(khFile, "hydrostatic stiffness");
    const MatrixLayout khLayout(cal, kh, khFile, "hydrostatic stiffness");

    // Convert: one database per body, then the bodies and the user forces of Mechanics/.
    NemohResults n{cal, rad, exc, excFile, freq, dorder, kh, khLayout, std::vector<std::size_t>(cal.bodies.size(), 0)};
    for (std::size_t b = 1; b < cal.bodies.size(); ++b) n.offsets[b] = n.offsets[b - 1] + cal.bodies[b - 1].dofs.size();
    ImportedCase out;
    std::string fileList = "Nemoh.cal " + radName + " " + excName + " Mechanics/Kh.dat";
    for (std::size_t b = 0; b < cal.bodies.size(); ++b)
        out.databases.push_back(bodyDatabase(n, b, names, points, r.input, fileList));
    log.note("read the added mass and damping (" + radName + "), the excitation (" + excName +
             ") and the hydrostatic stiffness (Mechanics/Kh.dat, " +
             (khLayout.sixPerBody() ? "6 per body" : "one per DOF") + ")" +
             (cal.bodies.size() > 1 ? ", with the cross-body blocks" : ""));
    log.note(
        "converted the excitation from exp(-i omega t) to exp(+i omega t) (F = |F| exp(-i angle))" +
        std::string(cal.xEff != 0 || cal.yEff != 0 ? ", and its phase reference from (XEFF, YEFF) to the origin" : ""));
    out.bodies = readInertia(run, cal, names, points, fileList, log);
    std::vector<std::vector<std::string>> forcesOf(cal.bodies.size());
    out.forces = readUserForces(run, cal, names, fileList, forcesOf, log);
    for (std::size_t b = 0; b < out.bodies.size(); ++b) out.bodies[b].forces = forcesOf[b];
    if (out.bodies.empty() && !out.forces.empty())
        log.note("constant/forces written without constant/bodies (no Inertia.dat): list the forces in your bodies");
    for (HydroDatabase& db : out.databases)
        for (std::string& line : db.metadata)
            if (line.rfind("files ", 0) == 0) line = "files " + dictionaryString(fileList);
    out.header = "Imported by nemohToOFreq from " + r.input;
    return out;
}

}  // namespace ofreq::import::nemoh
