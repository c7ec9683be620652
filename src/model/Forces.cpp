#include "model/Forces.hpp"

#include <cmath>

#include "core/NumberFormat.hpp"
#include "dictionary/ValueReader.hpp"
#include "hydro/Interpolation.hpp"

namespace ofreq {

const char* forceTypeName(ForceDefinition::Type t) {
    switch (t) {
        case ForceDefinition::Type::active:
            return "active";
        case ForceDefinition::Type::reactive:
            return "reactive";
        case ForceDefinition::Type::crossBody:
            return "crossBody";
    }
    return "?";
}

namespace {

// order<N>, or the aliases stiffness (0), damping (1), mass (2); -1 for any other keyword.
int orderOf(const std::string& keyword) {
    if (keyword == "stiffness") return 0;
    if (keyword == "damping") return 1;
    if (keyword == "mass") return 2;
    if (keyword.size() > 5 && keyword.compare(0, 5, "order") == 0 && keyword.size() <= 7) {
        int n = 0;
        for (std::size_t i = 5; i < keyword.size(); ++i) {
            if (keyword[i] < '0' || keyword[i] > '9') return -1;
            n = n * 10 + (keyword[i] - '0');
        }
        if (keyword.size() > 6 && keyword[5] == '0') return -1;  // no leading zeros: order01
        return n;
    }
    return -1;
}

std::string dofList(const std::vector<Dof>& dofs) {
    std::string s;
    for (Dof d : dofs) s += (s.empty() ? "" : " ") + std::string(dofName(d));
    return "(" + s + ")";
}

// The index of DOF `name` in `body`, or an error at `e` naming the body and its DOFs.
Eigen::Index bodyDof(const dict::Entry& e, const std::string& name, const Body& body) {
    const auto dof = parseDof(name);
    if (!dof)
        throw InputError(e.location(),
                         "found the unknown DOF '" + name + "', expected surge, sway, heave, roll, pitch or yaw");
    const int k = findDof(body.dofs, *dof);
    if (k < 0)
        throw InputError(e.location(), "found the DOF " + name + ", but body " + body.name + " has only the DOFs " +
                                           dofList(body.dofs));
    return k;
}

}  // namespace

std::vector<ForceDefinition> readForceDefinitions(const dict::Dictionary& forces) {
    forces.checkClass("dictionary");
    std::vector<ForceDefinition> defs;
    for (const dict::Entry& e : forces.entries()) {
        if (e.keyword() == "FoamFile") continue;
        if (!e.isDict())
            throw InputError(e.location(),
                             "found a value, expected the force " + e.keyword() + " as a sub-dictionary { type ...; }");
        const dict::Dictionary& d = e.dict();
        ForceDefinition f;
        f.name = e.keyword();
        f.dict = &d;
        const dict::Entry& typeEntry = d.lookup("type");
        const std::string type = dict::readWord(typeEntry);
        if (type == "active") {
            f.type = ForceDefinition::Type::active;
            d.allowOnly({"type", "values", "frequencies"});
            d.lookup("values").dict();
        } else if (type == "reactive" || type == "crossBody") {
            f.type = type == "reactive" ? ForceDefinition::Type::reactive : ForceDefinition::Type::crossBody;
            std::vector<const dict::Entry*> byOrder;
            for (const dict::Entry& o : d.entries()) {
                if (o.keyword() == "type") continue;
                const int order = orderOf(o.keyword());
                if (order < 0)
                    throw InputError(o.location(), "found the unknown keyword " + o.keyword() +
                                                       ", expected type, order<N> (N = 0 to 99), stiffness, "
                                                       "damping or mass");
                if (order >= static_cast<int>(byOrder.size()))
                    byOrder.resize(static_cast<std::size_t>(order) + 1, nullptr);
                if (const dict::Entry* prev = byOrder[static_cast<std::size_t>(order)])
                    throw InputError(o.location(), "found order " + std::to_string(order) + " given twice (as " +
                                                       prev->keyword() + " at line " +
                                                       std::to_string(prev->firstLine()) + " and as " + o.keyword() +
                                                       "), expected each order once");
                byOrder[static_cast<std::size_t>(order)] = &o;
            }
            if (byOrder.empty())
                throw InputError(d.location(),
                                 "found no coefficients, expected at least one of order<N>, stiffness, "
                                 "damping, mass");
        } else {
            throw InputError(typeEntry.location(), "found type " + type + ", expected active, reactive or crossBody");
        }
        defs.push_back(f);
    }
    return defs;
}

ActiveUserForce resolveActive(const ForceDefinition& f, const Body& body, const std::vector<double>& runFrequencies) {
    const dict::Dictionary& d = *f.dict;
    ActiveUserForce a;
    a.name = f.name;
    const auto n = static_cast<Eigen::Index>(body.dofs.size());
    if (const dict::Entry* fe = d.find("frequencies")) {
        dict::ValueReader r(*fe);
        r.open("the force's frequency table (rad/s)");
        while (!r.closeIfNext()) {
            const dict::Token& t = r.peek();
            const double w = r.number("a frequency in rad/s");
            if (w < 0) r.fail(t, "found " + std::string(t.text) + ", expected a frequency >= 0 rad/s");
            if (!a.frequencies.empty() && !(w > a.frequencies.back()))
                r.fail(t, "found " + std::string(t.text) + ", expected strictly increasing frequencies");
            a.frequencies.push_back(w);
        }
        r.finish();
        if (a.frequencies.empty())
            throw InputError(fe->location(), "found an empty table, expected at least one frequency");
        for (double w : runFrequencies)
            if (!bracket(a.frequencies, w)) {
                throw InputError(fe->location(),
                                 "found the run's frequency " + formatG(w, 10) + " rad/s is outside this table [" +
                                     formatG(a.frequencies.front(), 10) + ", " + formatG(a.frequencies.back(), 10) +
                                     "] (force " + f.name + " on body " + body.name +
                                     "), expected a table that covers every frequency "
                                     "(tabulated forces are not extrapolated)");
            }
    }
    const Eigen::Index cols = a.frequencies.empty() ? 1 : static_cast<Eigen::Index>(a.frequencies.size());
    a.values = MatrixXc::Zero(n, cols);
    std::vector<bool> seen(static_cast<std::size_t>(n), false);
    for (const dict::Entry& v : d.subDict("values").entries()) {
        const Eigen::Index k = bodyDof(v, v.keyword(), body);
        if (a.frequencies.empty()) {
            a.values(k, 0) = dict::readComplex(v);
        } else {
            const std::vector<Complex> list = dict::readComplexList(v);
            if (list.size() != a.frequencies.size())
                throw InputError(v.location(), "found " + std::to_string(list.size()) +
                                                   " complex values, expected one per table frequency (" +
                                                   std::to_string(a.frequencies.size()) + ")");
            for (Eigen::Index j = 0; j < cols; ++j) a.values(k, j) = list[static_cast<std::size_t>(j)];
        }
    }
    return a;
}

std::vector<OrderMatrix> resolveReactive(const ForceDefinition& f, const Body& owner, const Body& columnsOf) {
    const auto rows = static_cast<Eigen::Index>(owner.dofs.size());
    const auto cols = static_cast<Eigen::Index>(columnsOf.dofs.size());
    std::vector<OrderMatrix> out;
    for (const dict::Entry& o : f.dict->entries()) {
        if (o.keyword() == "type") continue;
        OrderMatrix m{orderOf(o.keyword()), MatrixX::Zero(rows, cols)};
        if (!o.isDict()) {
            // Full matrix, in the owner's (rows) and the column body's (columns) DOF order.
            dict::ValueReader r(o);
            const std::string what = "a " + std::to_string(rows) + "x" + std::to_string(cols) +
                                     " matrix (rows: DOFs of " + owner.name + " " + dofList(owner.dofs) +
                                     ", columns: DOFs of " + columnsOf.name + " " + dofList(columnsOf.dofs) + ")";
            dict::readMatrixInto(r, m.k, what);
            r.finish();
        } else {
            // Sparse: equation { variable coefficient; }
            for (const dict::Entry& eq : o.dict().entries()) {
                const Eigen::Index i = bodyDof(eq, eq.keyword(), owner);
                for (const dict::Entry& var : eq.dict().entries()) {
                    const Eigen::Index j = bodyDof(var, var.keyword(), columnsOf);
                    m.k(i, j) = dict::readNumber(var);
                }
            }
        }
        out.push_back(std::move(m));
    }
    return out;
}

}  // namespace ofreq
