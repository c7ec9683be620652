#include "model/CaseModel.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/Names.hpp"
#include "core/NumberFormat.hpp"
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

void checkRange(const std::vector<double>& grid, const std::vector<double>& values, const SourceLocation& where,
                const std::string& bodyName, const char* what, const char* unit) {
    for (double v : values)
        if (!bracket(grid, v))
            throw InputError(where, std::string("found the run's ") + what + " " + formatG(v, 10) + " " + unit +
                                        " outside the hydrodynamic database of body " + bodyName + ", expected a " +
                                        what + " in its range [" + formatG(grid.front(), 10) + ", " +
                                        formatG(grid.back(), 10) + "] " + unit);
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
                         "found the database reference point (" + formatG(db.referencePoint.x(), 10) + " " +
                             formatG(db.referencePoint.y(), 10) + " " + formatG(db.referencePoint.z(), 10) +
                             "), which differs from the referencePoint (" + formatG(body.referencePoint.x(), 10) + " " +
                             formatG(body.referencePoint.y(), 10) + " " + formatG(body.referencePoint.z(), 10) +
                             ") of body " + body.name + ", expected the same point (oFreq does not move databases)");
    checkRange(db.frequencies, control.frequencies, db.frequenciesAt, body.name, "frequency", "rad/s");
    // Directions: the database's own or, with `symmetry xz`, their mirrors in y = 0 (hydro/Symmetry.hpp).
    for (double beta : control.directions)
        if (!headingSource(db.directions, db.symmetry, beta))
            throw InputError(db.directionsAt, "found the run's direction " + formatG(beta, 10) +
                                                  " degrees outside the hydrodynamic database of body " + body.name +
                                                  ", expected a direction in " +
                                                  headingCoverage(db.directions, db.symmetry));
    std::string mirrored;  // never silent: the log lists the headings that the symmetry serves
    for (double beta : control.directions)
        if (headingSource(db.directions, db.symmetry, beta)->mirrored)
            mirrored += (mirrored.empty() ? "" : ", ") + formatG(beta, 10) + " from " +
                        formatG(*mirroredHeading(db.directions, beta), 10);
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
        throw InputError(at, "found " + keyword +
                                 ", but no body of the case has a hydroBody database; expected a list "
                                 "of " +
                                 what + " or a body with hydroBody");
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
                                         " is " + formatG(g[i], 10) + " " + unit + " in " + first.file + " and " +
                                         formatG(h[i], 10) + " " + unit + " in " + hydro[k].file +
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

namespace {

// readCase's stages, in the order of the data flow: controlDict, bodies, their hydroData, the user forces
// (seed section 2) and the hydrodynamic cross-body blocks (seed eq. 3.5). Each stage reads what the ones before
// it filled in m.
class CaseReader {
public:
    explicit CaseReader(const fs::path& caseDir) : caseDir_(caseDir) { m_.caseDir = caseDir; }

    CaseModel read() {
        readControlDict();
        const dict::Dictionary bodies = dict::parseFile(caseDir_, "constant/bodies", "bodies");
        readBodies(bodies);
        // The databases before anything that depends on the run's grid: `frequencies database;` takes theirs.
        readDatabases(bodies);
        resolveDatabaseGrid(m_);
        m_.notes.push_back("read system/controlDict: " + std::to_string(m_.control.frequencies.size()) +
                           " frequencies, " + std::to_string(m_.control.directions.size()) + " directions");
        for (std::size_t i = 0; i < m_.bodies.size(); ++i)
            if (hydroAt_[i])
                attachHydro(m_.bodies[i], m_.hydro[static_cast<std::size_t>(m_.bodies[i].hydro)], *hydroAt_[i],
                            m_.control, m_.notes);
        readForceDefinitionsOf(bodies);
        forEachBody(bodies, [&](Body& body, const dict::Dictionary& bd) {
            if (const dict::Entry* fe = bd.find("forces")) attachForces(body, *fe);
            if (const dict::Entry* ce = bd.find("crossBodyForces")) attachCrossBodyForces(body, *ce);
        });
        for (std::size_t k = 0; k < defs_.size(); ++k)
            if (!used_[k]) m_.warnings.push_back("constant/forces: the force " + defs_[k].name + " is used by no body");
        linkHydroCrossBodies();
        highestDerivativeOrder();
        m_.notes.push_back("read constant/bodies: " + std::to_string(m_.bodies.size()) + " bodies, " +
                           std::to_string(defs_.size()) + " user forces");
        return std::move(m_);
    }

private:
    void readControlDict() {
        const dict::Dictionary control = dict::parseFile(caseDir_, "system/controlDict", "controlDict");
        Log log;
        m_.control = readControl(control, log);
        m_.notes = log.notes();
        m_.warnings = log.warnings();
    }

    void readBodies(const dict::Dictionary& bodies) {
        bodies.checkClass("dictionary");
        for (const dict::Entry& e : bodies.entries()) {
            if (e.keyword() == "FoamFile") continue;
            if (!e.isDict())
                throw InputError(e.location(), "found a value, expected the body " + e.keyword() +
                                                   " as a sub-dictionary { mass ...; }");
            checkPathName(e.keyword(), e.location(), "body");
            m_.bodies.push_back(readBodyProperties(e.dict(), e.keyword(), m_.notes));
            m_.bodyIndex.emplace(m_.bodies.back().name, m_.bodies.size() - 1);
        }
        if (m_.bodies.empty())
            throw InputError(bodies.location(), "found no bodies, expected at least one body sub-dictionary");
        hydroAt_.assign(m_.bodies.size(), nullptr);
    }

    // Each body of constant/bodies (in the order readBodies read them) with its sub-dictionary.
    template <class F>
    void forEachBody(const dict::Dictionary& bodies, F&& f) {
        std::size_t bi = 0;
        for (const dict::Entry& e : bodies.entries()) {
            if (e.keyword() == "FoamFile") continue;
            f(m_.bodies[bi++], e.dict());
        }
    }

    void readDatabases(const dict::Dictionary& bodies) {
        forEachBody(bodies, [&](Body& body, const dict::Dictionary& bd) {
            if (const dict::Entry* he = bd.find("hydroBody")) readDatabase(body, *he);
        });
    }

    void readDatabase(Body& body, const dict::Entry& he) {
        const std::size_t bi = static_cast<std::size_t>(&body - m_.bodies.data());
        const std::string hname = dict::readWord(he);
        checkPathName(hname, he.location(), "hydroBody");
        if (const auto it = bodyOfDatabase_.find(hname); it != bodyOfDatabase_.end())
            throw InputError(he.location(), "found hydroBody " + hname + ", which body " + m_.bodies[it->second].name +
                                                " uses already; expected one database per body");
        const std::string rel = "constant/hydroData/" + hname;
        if (missing(caseDir_ / rel))
            throw InputError(he.location(), "found hydroBody " + hname +
                                                ", which matches no database (there is no file " + rel + "); " +
                                                databaseList(caseDir_));
        const dict::Dictionary hd = dict::parseFile(caseDir_, rel, "hydroData/" + hname);
        m_.hydro.push_back(readHydroDatabase(hd, hname));
        body.hydro = static_cast<int>(m_.hydro.size() - 1);
        const HydroDatabase& db = m_.hydro.back();
        bodyOfDatabase_.emplace(db.name, bi);
        hydroAt_[bi] = &he;
        m_.notes.push_back("read " + rel + ": " + std::to_string(db.dofs.size()) + " DOFs, " +
                           std::to_string(db.frequencies.size()) + " frequencies, " +
                           std::to_string(db.directions.size()) + " directions, symmetry " +
                           std::string(symmetryName(db.symmetry)));
        for (const std::string& line : db.metadata) m_.notes.push_back("  " + hname + " metadata: " + line);
    }

    // constant/forces, read when a body lists a force or the file exists (then its unused forces are warned of).
    void readForceDefinitionsOf(const dict::Dictionary& bodies) {
        bool anyForce = false;
        for (const dict::Entry& e : bodies.entries())
            if (e.isDict() && (e.dict().has("forces") || e.dict().has("crossBodyForces"))) anyForce = true;
        std::error_code ec;
        if (anyForce || fs::exists(caseDir_ / "constant/forces", ec)) {
            forcesDict_ = std::make_unique<dict::Dictionary>(dict::parseFile(caseDir_, "constant/forces", "forces"));
            defs_ = readForceDefinitions(*forcesDict_);
        }
        used_.assign(defs_.size(), false);
        for (std::size_t i = 0; i < defs_.size(); ++i) forceIndex_.emplace(defs_[i].name, i);
    }

    // The definition a body's list names, marked used.
    const ForceDefinition& useForce(const dict::Entry& at, const std::string& name) {
        const auto it = forceIndex_.find(name);
        if (it == forceIndex_.end())
            throw InputError(at.location(), "found the unknown force " + quoteInput(name) +
                                                ", expected a force defined in constant/forces");
        used_[it->second] = true;
        return defs_[it->second];
    }

    // `forces (a b);`: the body's active and reactive user forces (seed eqs. 2.1, 2.2).
    void attachForces(Body& body, const dict::Entry& fe) {
        const std::vector<std::string> names = dict::readWordList(fe);
        std::unordered_set<std::string_view> listed;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (!listed.insert(names[i]).second)
                throw InputError(fe.location(),
                                 "found the force " + quoteInput(names[i]) + " twice, expected each force once");
            const ForceDefinition& f = useForce(fe, names[i]);
            if (f.type == ForceDefinition::Type::active) {
                body.activeForces.push_back(resolveActive(f, body, m_.control.frequencies));
                body.activeForces.back().where = f.dict->location();
            } else if (f.type == ForceDefinition::Type::reactive)
                body.reactiveForces.push_back({f.name, resolveReactive(f, body, body), f.dict->location()});
            else
                throw InputError(fe.location(), "found the crossBody force " + f.name +
                                                    " in forces, expected it in crossBodyForces { " + f.name +
                                                    " linkedBody; }");
        }
    }

    // `crossBodyForces { force body; }`: forces on this body from another body's motion (seed section 2).
    void attachCrossBodyForces(Body& body, const dict::Entry& ce) {
        std::set<std::pair<const ForceDefinition*, std::size_t>> linked;  // (force, body) pairs seen, each once
        for (const dict::Entry& link : ce.dict().entries()) {
            const ForceDefinition& f = useForce(link, link.keyword());
            if (f.type != ForceDefinition::Type::crossBody)
                throw InputError(link.location(), "found the " + std::string(forceTypeName(f.type)) + " force " +
                                                      f.name + " in crossBodyForces, expected a crossBody force");
            // `force body;` or, to link one force definition to several bodies, `force (body1 body2);`
            const std::vector<std::string> others = !link.tokens().empty() && link.tokens()[0].isPunct('(')
                                                        ? dict::readWordList(link)
                                                        : std::vector<std::string>{dict::readWord(link)};
            for (const std::string& other : others) {
                const std::size_t j = m_.findBody(other);
                if (j == std::string::npos)
                    throw InputError(link.location(), "found the unknown body " + quoteInput(other) +
                                                          ", expected one of the bodies in constant/bodies " +
                                                          m_.bodyList());
                if (&m_.bodies[j] == &body)
                    throw InputError(link.location(), "found body " + other +
                                                          " linked to itself, expected another "
                                                          "body (a force on the body's own motion is reactive)");
                if (!linked.emplace(&f, j).second)
                    throw InputError(link.location(), "found body " + other + " twice for the force " + f.name +
                                                          ", expected each linked body once");
                body.crossBodyForces.push_back({f.name, j, resolveReactive(f, body, m_.bodies[j]), f.dict->location()});
            }
        }
    }

    // Hydrodynamic cross-body blocks (seed eq. 3.5) between bodies that both have databases.
    void linkHydroCrossBodies() {
        for (std::size_t i = 0; i < m_.bodies.size(); ++i) {
            if (m_.bodies[i].hydro < 0) continue;
            const HydroDatabase& db = m_.hydro[static_cast<std::size_t>(m_.bodies[i].hydro)];
            std::vector<const HydroDatabase*> others(db.crossBody.size(), nullptr);  // for the symmetry check
            for (std::size_t c = 0; c < db.crossBody.size(); ++c) {
                const HydroCrossBlock& block = db.crossBody[c];
                const auto other = bodyOfDatabase_.find(block.otherName);
                if (other == bodyOfDatabase_.end()) {
                    m_.warnings.push_back(db.file + ": crossBody " + block.otherName +
                                          " couples to a database that no body of the case uses; left out");
                    continue;
                }
                const std::size_t j = other->second;
                if (j == i)
                    throw InputError(
                        block.where,
                        "found a crossBody block towards the database itself, expected another body's database");
                checkCrossBlockShapes(db, m_.hydro[static_cast<std::size_t>(m_.bodies[j].hydro)], block);
                m_.hydroLinks.push_back({i, j, c});
                others[c] = &m_.hydro[static_cast<std::size_t>(m_.bodies[j].hydro)];
            }
            if (const std::optional<std::string> w = symmetryWarning(db, others)) m_.warnings.push_back(*w);
        }
    }

    // The highest derivative order v of any user force's K_v (seed section 2), for the assembly's powers.
    void highestDerivativeOrder() {
        const auto highest = [&](const auto& forces) {
            for (const auto& f : forces)
                for (const OrderMatrix& o : f.orders) m_.maxOrder = std::max(m_.maxOrder, o.order);
        };
        for (const Body& b : m_.bodies) {
            highest(b.reactiveForces);
            highest(b.crossBodyForces);
        }
    }

    const fs::path& caseDir_;
    CaseModel m_;
    std::vector<const dict::Entry*> hydroAt_;                      // each body's hydroBody entry, or null
    std::unordered_map<std::string, std::size_t> bodyOfDatabase_;  // hydroBody -> body, each once
    std::unique_ptr<dict::Dictionary> forcesDict_;                 // kept: the definitions point into it
    std::vector<ForceDefinition> defs_;
    std::vector<bool> used_;
    std::unordered_map<std::string_view, std::size_t> forceIndex_;  // O(1) by name: cases with 1e5 forces
};

}  // namespace

CaseModel readCase(const fs::path& caseDir) {
    return CaseReader(caseDir).read();
}

}  // namespace ofreq
