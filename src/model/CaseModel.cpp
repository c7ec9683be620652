#include "model/CaseModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/Names.hpp"
#include "core/Text.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"
#include "hydro/Interpolation.hpp"
#include "hydro/Symmetry.hpp"
#include "model/Bodies.hpp"
#include "model/Forces.hpp"

namespace ofreq {
namespace fs = std::filesystem;

std::size_t CaseModel::findBody(const std::string& name) const {
    if (bodyIndex.size() == bodies.size()) {
        const auto it = bodyIndex.find(name);
        return it == bodyIndex.end() ? std::string::npos : it->second;
    }
    for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].name == name) return i;
    return std::string::npos;
}

std::string CaseModel::bodyList() const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < bodies.size() && i < 20; ++i) names.push_back(bodies[i].name);
    return nameList(names, bodies.size());
}

namespace {

std::string fmt(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
}

void checkRange(const std::vector<double>& grid, const std::vector<double>& values, const SourceLocation& where,
                const std::string& bodyName, const char* what, const char* unit) {
    for (double v : values)
        if (!bracket(grid, v))
            throw InputError(where, std::string("found the run's ") + what + " " + fmt(v) + " " + unit +
                                        " outside the hydrodynamic database of body " + bodyName + ", expected a " +
                                        what + " in its range [" + fmt(grid.front()) + ", " + fmt(grid.back()) + "] " +
                                        unit);
}

// The hydroData of one body: its DOFs, reference point and range checked against the body and the run.
void attachHydro(Body& body, const HydroDatabase& db, const dict::Entry& hydroEntry, const Control& control,
                 std::vector<std::string>& notes) {
    for (Dof d : body.dofs) {
        const int k = findDof(db.dofs, d);
        if (k < 0)
            throw InputError(hydroEntry.location(), "found body " + body.name + " with the DOF " +
                                                        std::string(dofName(d)) + " that its database " + db.file +
                                                        " does not cover, expected the body's DOFs to be a subset "
                                                        "of the database's");
        body.hydroIndex.push_back(k);
    }
    const double tol = 1e-9 * std::max(1.0, body.referencePoint.norm());
    if ((db.referencePoint - body.referencePoint).norm() > tol)
        throw InputError(db.referencePointAt,
                         "found the database reference point (" + fmt(db.referencePoint.x()) + " " +
                             fmt(db.referencePoint.y()) + " " + fmt(db.referencePoint.z()) +
                             "), which differs from the referencePoint (" + fmt(body.referencePoint.x()) + " " +
                             fmt(body.referencePoint.y()) + " " + fmt(body.referencePoint.z()) + ") of body " +
                             body.name + ", expected the same point (oFreq does not move databases)");
    checkRange(db.frequencies, control.frequencies, db.frequenciesAt, body.name, "frequency", "rad/s");
    // Directions: the database's own or, with `symmetry xz`, their mirrors in y = 0 (hydro/Symmetry.hpp).
    for (double beta : control.directions)
        if (!headingSource(db.directions, db.symmetry, beta))
            throw InputError(db.directionsAt, "found the run's direction " + fmt(beta) +
                                                  " degrees outside the hydrodynamic database of body " + body.name +
                                                  ", expected a direction in " +
                                                  headingCoverage(db.directions, db.symmetry));
    std::string mirrored;  // never silent: the log lists the headings that the symmetry serves
    for (double beta : control.directions)
        if (headingSource(db.directions, db.symmetry, beta)->mirrored)
            mirrored +=
                (mirrored.empty() ? "" : ", ") + fmt(beta) + " from " + fmt(*mirroredHeading(db.directions, beta));
    if (!mirrored.empty())
        notes.push_back("body " + body.name + ": directions by the symmetry xz of " + db.file +
                        " (mirrored in y = 0: sway, roll and yaw excitation reversed): " + mirrored + " degrees");
}

bool missing(const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::not_found;
}

// The databases of constant/hydroData, for the message about a hydroBody that matches none.
std::string databaseList(const fs::path& caseDir) {
    std::error_code ec;
    fs::directory_iterator it(caseDir / "constant/hydroData", ec);
    if (ec) return "constant/hydroData does not exist";
    std::vector<std::string> names;
    std::size_t total = 0;
    for (const fs::directory_iterator end; it != end && total < 100000; it.increment(ec)) {
        if (ec) break;
        const std::string n = it->path().filename().string();
        if (n.empty() || n[0] == '.') continue;
        ++total;
        names.push_back(n);
    }
    if (total == 0) return "constant/hydroData holds no database";
    std::sort(names.begin(), names.end());
    if (names.size() > 20) names.resize(20);
    return "the databases in constant/hydroData are " + nameList(names, total);
}

// The grid of `frequencies database;` / `directions database;`: that of every database of the case, which must
// agree (to the 1e-9 relative tolerance that range checks use), since one run solves on one grid.
std::vector<double> databaseGrid(const std::vector<HydroDatabase>& hydro, const SourceLocation& at, const char* what,
                                 const char* unit, std::vector<double> HydroDatabase::*grid) {
    const std::string keyword = std::string(what) + " database";
    if (hydro.empty())
        throw InputError(at, "found " + keyword + ", but no body of the case has a hydroBody database; expected a list "
                             "of " + what + " or a body with hydroBody");
    const HydroDatabase& first = hydro.front();
    const std::vector<double>& g = first.*grid;
    for (std::size_t k = 1; k < hydro.size(); ++k) {
        const std::vector<double>& h = hydro[k].*grid;
        if (h.size() != g.size())
            throw InputError(at, "found " + keyword + ", but " + first.file + " has " + std::to_string(g.size()) + " " +
                                     what + " and " + hydro[k].file + " has " + std::to_string(h.size()) +
                                     "; expected all bodies' databases on one grid, or a list of " + what);
        for (std::size_t i = 0; i < g.size(); ++i)
            if (std::abs(h[i] - g[i]) > 1e-9 * std::max(1.0, std::abs(g[i])))
                throw InputError(at, "found " + keyword + ", but value " + std::to_string(i + 1) + " of the " + what +
                                         " is " + fmt(g[i]) + " " + unit + " in " + first.file + " and " + fmt(h[i]) +
                                         " " + unit + " in " + hydro[k].file +
                                         "; expected all bodies' databases on one grid, or a list of " + what);
    }
    return g;
}

void resolveDatabaseGrid(CaseModel& m) {
    Control& c = m.control;
    if (c.frequenciesFromDatabase) {
        c.frequencies = databaseGrid(m.hydro, c.frequenciesAt, "frequencies", "rad/s", &HydroDatabase::frequencies);
        m.notes.push_back("controlDict: frequencies database: the " + std::to_string(c.frequencies.size()) +
                          " frequencies of " + m.hydro.front().file);
    }
    if (c.directionsFromDatabase) {
        c.directions = databaseGrid(m.hydro, c.directionsAt, "directions", "degrees", &HydroDatabase::directions);
        m.notes.push_back("controlDict: directions database: the " + std::to_string(c.directions.size()) +
                          " directions of " + m.hydro.front().file);
    }
}

}  // namespace

dict::Dictionary parseOutputInput(const fs::path& caseDir, const Control& control, const std::string& relativePath,
                                  const std::string& name, std::string_view output) {
    if (missing(caseDir / relativePath))
        throw InputError(control.outputLocation(output), "found " + std::string(output) +
                                                             " in outputs, which needs the file " + relativePath +
                                                             ": there is no such file");
    return dict::parseFile(caseDir, relativePath, name);
}

CaseModel readCase(const fs::path& caseDir) {
    CaseModel m;
    m.caseDir = caseDir;
    {
        const dict::Dictionary control = dict::parseFile(caseDir, "system/controlDict", "controlDict");
        Log log;
        m.control = readControl(control, log);
        m.notes = log.notes();
        m.warnings = log.warnings();
    }

    const dict::Dictionary bodies = dict::parseFile(caseDir, "constant/bodies", "bodies");
    bodies.checkClass("dictionary");
    for (const dict::Entry& e : bodies.entries()) {
        if (e.keyword() == "FoamFile") continue;
        if (!e.isDict())
            throw InputError(e.location(), "found a value, expected the body " + e.keyword() + " as a sub-dictionary { mass ...; }");
        checkPathName(e.keyword(), e.location(), "body");
        m.bodies.push_back(readBodyProperties(e.dict(), e.keyword(), m.notes));
        m.bodyIndex.emplace(m.bodies.back().name, m.bodies.size() - 1);
    }
    if (m.bodies.empty()) throw InputError(bodies.location(), "found no bodies, expected at least one body sub-dictionary");

    // The databases before anything that depends on the run's grid: `frequencies database;` takes theirs.
    std::vector<const dict::Entry*> hydroAt(m.bodies.size(), nullptr);
    std::unordered_map<std::string, std::size_t> bodyOfDatabase;  // hydroBody -> body, each once (m.hydro grows)
    std::size_t bi = 0;
    for (const dict::Entry& e : bodies.entries()) {
        if (e.keyword() == "FoamFile") continue;
        Body& body = m.bodies[bi++];
        const dict::Dictionary& bd = e.dict();
        if (const dict::Entry* he = bd.find("hydroBody")) {
            const std::string hname = dict::readWord(*he);
            checkPathName(hname, he->location(), "hydroBody");
            if (const auto it = bodyOfDatabase.find(hname); it != bodyOfDatabase.end())
                throw InputError(he->location(), "found hydroBody " + hname + ", which body " +
                                                     m.bodies[it->second].name +
                                                     " uses already; expected one database per body");
            const std::string rel = "constant/hydroData/" + hname;
            if (missing(caseDir / rel))
                throw InputError(he->location(), "found hydroBody " + hname +
                                                     ", which matches no database (there is no file " + rel + "); " +
                                                     databaseList(caseDir));
            const dict::Dictionary hd = dict::parseFile(caseDir, rel, "hydroData/" + hname);
            m.hydro.push_back(readHydroDatabase(hd, hname));
            body.hydro = static_cast<int>(m.hydro.size() - 1);
            bodyOfDatabase.emplace(m.hydro.back().name, bi - 1);
            hydroAt[bi - 1] = he;
            m.notes.push_back("read " + rel + ": " + std::to_string(m.hydro.back().dofs.size()) + " DOFs, " +
                              std::to_string(m.hydro.back().frequencies.size()) + " frequencies, " +
                              std::to_string(m.hydro.back().directions.size()) + " directions, symmetry " +
                              std::string(symmetryName(m.hydro.back().symmetry)));
            for (const std::string& line : m.hydro.back().metadata) m.notes.push_back("  " + hname + " metadata: " + line);
        }
    }
    resolveDatabaseGrid(m);
    m.notes.push_back("read system/controlDict: " + std::to_string(m.control.frequencies.size()) + " frequencies, " +
                      std::to_string(m.control.directions.size()) + " directions");
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
        if (hydroAt[i])
            attachHydro(m.bodies[i], m.hydro[static_cast<std::size_t>(m.bodies[i].hydro)], *hydroAt[i], m.control,
                        m.notes);

    // User forces (seed section 2), resolved against each body that lists them.
    std::unique_ptr<dict::Dictionary> forcesDict;
    std::vector<ForceDefinition> defs;
    bool anyForce = false;
    for (const dict::Entry& e : bodies.entries())
        if (e.isDict() && (e.dict().has("forces") || e.dict().has("crossBodyForces"))) anyForce = true;
    std::error_code ec;
    if (anyForce || fs::exists(caseDir / "constant/forces", ec)) {
        forcesDict = std::make_unique<dict::Dictionary>(dict::parseFile(caseDir, "constant/forces", "forces"));
        defs = readForceDefinitions(*forcesDict);
    }
    std::vector<bool> used(defs.size(), false);
    std::unordered_map<std::string_view, std::size_t> forceIndex;  // O(1) by name: cases with 1e5 forces
    for (std::size_t i = 0; i < defs.size(); ++i) forceIndex.emplace(defs[i].name, i);
    auto findForce = [&](const dict::Entry& at, const std::string& name) -> std::size_t {
        const auto it = forceIndex.find(name);
        if (it != forceIndex.end()) return it->second;
        throw InputError(at.location(), "found the unknown force " + quoteInput(name) +
                                            ", expected a force defined in constant/forces");
    };

    bi = 0;
    for (const dict::Entry& e : bodies.entries()) {
        if (e.keyword() == "FoamFile") continue;
        Body& body = m.bodies[bi++];
        const dict::Dictionary& bd = e.dict();
        if (const dict::Entry* fe = bd.find("forces")) {
            const std::vector<std::string> names = dict::readWordList(*fe);
            std::unordered_set<std::string_view> listed;
            for (std::size_t i = 0; i < names.size(); ++i) {
                if (!listed.insert(names[i]).second)
                    throw InputError(fe->location(),
                                     "found the force " + quoteInput(names[i]) + " twice, expected each force once");
                const std::size_t k = findForce(*fe, names[i]);
                used[k] = true;
                const ForceDefinition& f = defs[k];
                if (f.type == ForceDefinition::Type::active) {
                    body.activeForces.push_back(resolveActive(f, body, m.control.frequencies));
                    body.activeForces.back().where = f.dict->location();
                } else if (f.type == ForceDefinition::Type::reactive)
                    body.reactiveForces.push_back({f.name, resolveReactive(f, body, body), f.dict->location()});
                else
                    throw InputError(fe->location(), "found the crossBody force " + f.name +
                                                         " in forces, expected it in crossBodyForces { " + f.name +
                                                         " linkedBody; }");
            }
        }
        if (const dict::Entry* ce = bd.find("crossBodyForces")) {
            std::set<std::pair<std::size_t, std::size_t>> linked;  // (force, body) pairs seen, each once
            for (const dict::Entry& link : ce->dict().entries()) {
                const std::size_t k = findForce(link, link.keyword());
                used[k] = true;
                const ForceDefinition& f = defs[k];
                if (f.type != ForceDefinition::Type::crossBody)
                    throw InputError(link.location(), "found the " + std::string(forceTypeName(f.type)) + " force " +
                                                          f.name + " in crossBodyForces, expected a crossBody force");
                // `force body;` or, to link one force definition to several bodies, `force (body1 body2);`
                const std::vector<std::string> others = !link.tokens().empty() && link.tokens()[0].isPunct('(')
                                                            ? dict::readWordList(link)
                                                            : std::vector<std::string>{dict::readWord(link)};
                for (const std::string& other : others) {
                    const std::size_t j = m.findBody(other);
                    if (j == std::string::npos)
                        throw InputError(link.location(), "found the unknown body " + quoteInput(other) +
                                                              ", expected one of the bodies in constant/bodies " +
                                                              m.bodyList());
                    if (&m.bodies[j] == &body)
                        throw InputError(link.location(), "found body " + other + " linked to itself, expected another "
                                                          "body (a force on the body's own motion is reactive)");
                    if (!linked.emplace(k, j).second)
                        throw InputError(link.location(), "found body " + other + " twice for the force " + f.name +
                                                              ", expected each linked body once");
                    body.crossBodyForces.push_back({f.name, j, resolveReactive(f, body, m.bodies[j]), f.dict->location()});
                }
            }
        }
    }
    for (std::size_t k = 0; k < defs.size(); ++k)
        if (!used[k]) m.warnings.push_back("constant/forces: the force " + defs[k].name + " is used by no body");

    // Hydrodynamic cross-body blocks (seed eq. 3.5) between bodies that both have databases.
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
        if (m.bodies[i].hydro < 0) continue;
        const HydroDatabase& db = m.hydro[static_cast<std::size_t>(m.bodies[i].hydro)];
        std::vector<const HydroDatabase*> others(db.crossBody.size(), nullptr);  // for the symmetry check
        for (std::size_t c = 0; c < db.crossBody.size(); ++c) {
            const HydroCrossBlock& block = db.crossBody[c];
            const auto other = bodyOfDatabase.find(block.otherName);
            const std::size_t j = other == bodyOfDatabase.end() ? std::string::npos : other->second;
            if (j == std::string::npos) {
                m.warnings.push_back(db.file + ": crossBody " + block.otherName +
                                     " couples to a database that no body of the case uses; left out");
                continue;
            }
            if (j == i)
                throw InputError(block.where, "found a crossBody block towards the database itself, expected another body's database");
            checkCrossBlockShapes(db, m.hydro[static_cast<std::size_t>(m.bodies[j].hydro)], block);
            m.hydroLinks.push_back({i, j, c});
            others[c] = &m.hydro[static_cast<std::size_t>(m.bodies[j].hydro)];
        }
        if (const std::optional<std::string> w = symmetryWarning(db, others)) m.warnings.push_back(*w);
    }

    for (const Body& b : m.bodies) {
        for (const ReactiveUserForce& f : b.reactiveForces)
            for (const OrderMatrix& o : f.orders) m.maxOrder = std::max(m.maxOrder, o.order);
        for (const CrossBodyUserForce& f : b.crossBodyForces)
            for (const OrderMatrix& o : f.orders) m.maxOrder = std::max(m.maxOrder, o.order);
    }
    m.notes.push_back("read constant/bodies: " + std::to_string(m.bodies.size()) + " bodies, " +
                      std::to_string(defs.size()) + " user forces");
    return m;
}

}  // namespace ofreq
