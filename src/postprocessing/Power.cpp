#include "postprocessing/Power.hpp"

#include <algorithm>
#include <unordered_set>

#include "core/Names.hpp"
#include "dictionary/Lookup.hpp"
#include "dictionary/Parser.hpp"
#include "dictionary/ValueReader.hpp"
#include "model/Quantity.hpp"
#include "postprocessing/ForceBalance.hpp"

namespace ofreq {

PowerSettings readPower(const std::filesystem::path& caseDir, const CaseModel& model, Log& log) {
    const dict::Dictionary d = parseOutputInput(caseDir, model.control, "constant/power", "power", "power");
    d.checkClass("dictionary");
    PowerSettings s;
    s.rho = dict::lookupOrDefault(
        d, "rho", s.rho, log, [](const dict::Entry& e) { return dict::readPositive(e, "water density in kg/m^3"); },
        "kg/m^3");
    s.g = dict::lookupOrDefault(
        d, "g", s.g, log, [](const dict::Entry& e) { return dict::readPositive(e, "gravity in m/s^2"); }, "m/s^2");
    // The names of the forces that the bodies use, by kind, once (not per absorber force: O(N), not O(N^2)).
    std::unordered_set<std::string_view> absorbing, active;
    for (const Body& b : model.bodies) {
        for (const ReactiveUserForce& r : b.reactiveForces) absorbing.insert(r.name);
        for (const CrossBodyUserForce& c : b.crossBodyForces) absorbing.insert(c.name);
        for (const ActiveUserForce& c : b.activeForces) active.insert(c.name);
    }
    for (const dict::Entry& e : d.entries()) {
        if (e.keyword() == "FoamFile" || e.keyword() == "rho" || e.keyword() == "g") continue;
        checkPathName(e.keyword(), e.location(), "absorber");
        const dict::Dictionary& a = e.dict();
        a.allowOnly({"forces"});
        Absorber absorber{e.keyword(), dict::readWordList(a.lookup("forces"))};
        if (absorber.forces.empty())
            throw InputError(a.lookup("forces").location(), "found an empty list, expected the absorber's forces");
        std::unordered_set<std::string_view> named;
        for (const std::string& f : absorber.forces) {
            if (!named.insert(f).second)
                throw InputError(a.lookup("forces").location(),
                                 "found the force " + f + " twice in the absorber, expected each force once");
            if (active.count(f))
                throw InputError(
                    a.lookup("forces").location(),
                    "found the active force " + f +
                        ", expected reactive or crossBody forces (an active force absorbs no power of its own)");
            if (!absorbing.count(f))
                throw InputError(a.lookup("forces").location(),
                                 "found the force " + f +
                                     ", which no body uses; expected a reactive or crossBody force of constant/forces "
                                     "used by a body");
        }
        s.absorbers.push_back(std::move(absorber));
    }
    if (s.absorbers.empty()) throw InputError(d.location(), "found no absorbers, expected `name { forces (...); }`");
    return s;
}

VectorX absorbedPower(const CaseModel& model, const GlobalLayout& layout, const Absorber& a, double omega,
                      const MatrixXc& x) {
    VectorX p = VectorX::Zero(x.cols());
    auto inAbsorber = [&](const std::string& name) {
        return std::find(a.forces.begin(), a.forces.end(), name) != a.forces.end();
    };
    auto motion = [&](std::size_t b) {
        return MatrixXc(x.middleRows(layout.offset[b], static_cast<Eigen::Index>(model.bodies[b].dofs.size())));
    };
    // Only the absorber's own forces: -1/2 Re conj(V) . F, V = i omega X of the body the force acts on.
    auto add = [&](const MatrixXc& v, const MatrixXc& f) {
        for (Eigen::Index j = 0; j < x.cols(); ++j)
            p(j) -= 0.5 * (v.col(j).conjugate().cwiseProduct(f.col(j))).sum().real();
    };
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const Body& body = model.bodies[b];
        const MatrixXc xb = motion(b);
        const MatrixXc v = Quantity::velocity.factor(omega) * xb;
        for (const ReactiveUserForce& r : body.reactiveForces)
            if (inAbsorber(r.name)) add(v, reactiveForce(r.orders, omega, xb));
        for (const CrossBodyUserForce& c : body.crossBodyForces)
            if (inAbsorber(c.name)) add(v, reactiveForce(c.orders, omega, motion(c.linkedBody)));
    }
    return p;
}

double energyFlux(const PowerSettings& s, double omega) {
    return s.rho * s.g * s.g / (4 * omega);
}

}  // namespace ofreq
