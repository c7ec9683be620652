#include "assembly/GlobalSystem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "assembly/ForceModels.hpp"
#include "assembly/MomentumMatrix.hpp"
#include "assembly/UserForces.hpp"
#include "core/Errors.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {

GlobalLayout globalLayout(const CaseModel& model) {
    GlobalLayout l;
    for (const Body& b : model.bodies) {
        l.offset.push_back(l.size);
        l.size += static_cast<Eigen::Index>(b.dofs.size());
        for (Dof d : b.dofs) l.labels.push_back(b.name + ":" + std::string(dofName(d)));
    }
    return l;
}

GlobalAssembler::GlobalAssembler(const CaseModel& model)
    : model_(model), layout_(globalLayout(model)), models_(forceModels(model, layout_)) {
    const auto n = layout_.size;
    constant_.assign(static_cast<std::size_t>(model.maxOrder + 1), MatrixX::Zero(n, n));
    constantMagnitude_ = constant_;
    for (const auto& m : models_) m->addConstant(constant_, constantMagnitude_);
    for (const MatrixX& m : constantMagnitude_)
        if (!m.allFinite()) reportNonFiniteConstant();
}

FrequencySystem GlobalAssembler::workspace() const {
    FrequencySystem ws;
    ws.reactive = constant_;
    ws.magnitude = constantMagnitude_;
    ws.termMagnitude.resize(layout_.size, layout_.size);
    ws.active.resize(layout_.size, static_cast<Eigen::Index>(model_.control.directions.size()));
    ws.total.resize(layout_.size, layout_.size);
    return ws;
}

void GlobalAssembler::assemble(double omega, FrequencySystem& ws) const {
    assembleOrders(omega, ws, true);
    sumDerivativeOrders(ws.reactive, omega, ws.total);
    // E = sum_v omega^v |K_v|: |(i omega)^v| = omega^v.
    ws.termMagnitude = ws.magnitude[0];
    double power = 1.0;
    for (std::size_t v = 1; v < ws.magnitude.size(); ++v) ws.termMagnitude += (power *= omega) * ws.magnitude[v];
    // |sum| <= sum of magnitudes: a finite E means finite reactive terms.
    if (!ws.termMagnitude.allFinite() || !ws.active.allFinite()) reportNonFinite(omega, ws);
}

void GlobalAssembler::assembleReactive(double omega, FrequencySystem& ws) const {
    assembleOrders(omega, ws, false);
}

void GlobalAssembler::assembleOrders(double omega, FrequencySystem& ws, bool active) const {
    for (std::size_t v = 0; v < constant_.size(); ++v) ws.reactive[v] = constant_[v];
    if (active)
        for (std::size_t v = 0; v < constant_.size(); ++v) ws.magnitude[v] = constantMagnitude_[v];
    if (active) ws.active.setZero();
    for (const auto& m : models_) m->addAtFrequency(omega, ws, active);
}

namespace {

std::string vectorText(const Vector3& v) {
    return "(" + formatG(v.x(), 10) + " " + formatG(v.y(), 10) + " " + formatG(v.z(), 10) + ")";
}

}  // namespace

std::string GlobalAssembler::rowLabel(Eigen::Index row) const {
    return layout_.labels[static_cast<std::size_t>(row)];
}

void GlobalAssembler::reportNonFiniteConstant() const {
    // Every input is finite as read, so a coefficient that is not is a product or sum that overflows: find the
    // input behind it, for a message with its file and line.
    for (const Body& body : model_.bodies) {
        if (momentumMatrix(body).allFinite()) continue;
        const bool atCentre = body.centreOfMass.cwiseAbs().maxCoeff() >= body.referencePoint.cwiseAbs().maxCoeff();
        throw InputError(atCentre ? body.centreOfMassAt : body.referencePointAt,
                         "found centreOfMass " + vectorText(body.centreOfMass) + " and referencePoint " +
                             vectorText(body.referencePoint) + " with mass " + formatG(body.mass, 10) +
                             " kg, for which the mass matrix about the referencePoint (m |r|^2, eq. 4.1) is not finite;"
                             " expected coordinates in m whose squares times the mass are finite");
    }
    for (const Body& body : model_.bodies) {
        // The force with the largest coefficient is the one to look at.
        SourceLocation largest = body.where;
        double size = -1;
        const auto consider = [&](const std::vector<OrderMatrix>& orders, const SourceLocation& where) {
            for (const OrderMatrix& o : orders)
                if (o.k.cwiseAbs().maxCoeff() > size) size = o.k.cwiseAbs().maxCoeff(), largest = where;
        };
        for (const ReactiveUserForce& f : body.reactiveForces) consider(f.orders, f.where);
        for (const CrossBodyUserForce& f : body.crossBodyForces) consider(f.orders, f.where);
        const UserForceSums sums = sumUserForces(body, model_);
        bool finite = true;
        for (const MatrixX& m : sums.reactive) finite = finite && m.allFinite();
        for (const UserForceSums::Cross& c : sums.cross)
            for (const MatrixX& m : c.orders) finite = finite && m.allFinite();
        if (!finite)
            throw InputError(largest, "found coefficients of size " + formatG(size, 10) + " on body " + body.name +
                                          " whose sum with the body's other forces of the same order is not finite;"
                                          " expected coefficients whose sums are finite");
    }
    throw InputError(model_.bodies.front().where,
                     "found coefficients whose sum with the mass matrices is not finite; expected finite sums");
}

void GlobalAssembler::reportNonFinite(double omega, const FrequencySystem& ws) const {
    // The constant terms are finite (checked once); what is not comes from the frequency (omega^v times a
    // coefficient overflows) or from a database term added to them.
    double power = 1.0;
    for (std::size_t v = 0; v < ws.magnitude.size(); ++v, power *= omega) {
        for (Eigen::Index j = 0; j < ws.magnitude[v].cols(); ++j)
            for (Eigen::Index i = 0; i < ws.magnitude[v].rows(); ++i) {
                const double k = ws.magnitude[v](i, j);
                if (!std::isfinite(k)) {
                    std::size_t b = 0;
                    while (b + 1 < layout_.offset.size() && layout_.offset[b + 1] <= i) ++b;
                    const Body& body = model_.bodies[b];
                    const std::string file =
                        body.hydro >= 0 ? model_.hydro[static_cast<std::size_t>(body.hydro)].file : body.where.file;
                    throw InputError({file, 0, 0, ""}, "found order-" + std::to_string(v) + " coefficients of " +
                                                           rowLabel(i) + " and " + rowLabel(j) +
                                                           " whose sum over the forces and the database is not finite;"
                                                           " expected finite sums");
                }
                if (k != 0 && !std::isfinite(power * k))
                    throw InputError(model_.control.frequenciesAt,
                                     "found the frequency " + formatG(omega, 10) + " rad/s, at which omega^" +
                                         std::to_string(v) + " times the order-" + std::to_string(v) + " coefficient " +
                                         formatG(k, 10) + " (" + rowLabel(i) + ", " + rowLabel(j) +
                                         ") is not finite; expected frequencies at which the equation of motion's "
                                         "coefficients are finite");
            }
    }
    for (Eigen::Index i = 0; i < ws.termMagnitude.rows(); ++i)
        if (!ws.termMagnitude.row(i).allFinite())
            throw InputError(model_.control.frequenciesAt,
                             "found the frequency " + formatG(omega, 10) +
                                 " rad/s, at which the terms of the equation of " + rowLabel(i) +
                                 " sum to a value that is not finite; expected frequencies at which "
                                 "the equation of motion's coefficients are finite");
    for (Eigen::Index i = 0; i < ws.active.rows(); ++i) {
        if (ws.active.row(i).allFinite()) continue;
        std::size_t b = 0;
        while (b + 1 < layout_.offset.size() && layout_.offset[b + 1] <= i) ++b;
        const Body& body = model_.bodies[b];
        const SourceLocation where = !body.activeForces.empty() ? body.activeForces.front().where : body.where;
        throw InputError(where, "found active forces on " + rowLabel(i) + " (user forces and wave excitation) at " +
                                    formatG(omega, 10) + " rad/s whose sum is not finite; expected finite sums");
    }
    throw SolveError("the equation of motion at " + formatG(omega, 10) + " rad/s has non-finite coefficients");
}

std::pair<double, double> GlobalAssembler::frequencyRange() const {
    double lo = 0, hi = std::numeric_limits<double>::infinity();
    for (const Body& b : model_.bodies) {
        if (b.hydro < 0) continue;
        const HydroDatabase& db = model_.hydro[static_cast<std::size_t>(b.hydro)];
        lo = std::max(lo, db.frequencies.front());
        hi = std::min(hi, db.frequencies.back());
    }
    return {lo, hi};
}

std::vector<double> GlobalAssembler::radiationGrid() const {
    const auto [lo, hi] = frequencyRange();
    std::vector<double> grid;
    bool fromZero = true;  // every database has A(0) (or the frequency 0)
    for (const Body& b : model_.bodies) {
        if (b.hydro < 0) continue;
        const HydroDatabase& db = model_.hydro[static_cast<std::size_t>(b.hydro)];
        fromZero = fromZero && (db.addedMassZero.size() > 0 || db.frequencies.front() == 0);
        for (double w : db.frequencies)
            if ((w >= lo || fromZero) && w <= hi) grid.push_back(w);
    }
    if (grid.empty()) return grid;
    if (fromZero)
        grid.push_back(0.0);
    else
        grid.erase(std::remove_if(grid.begin(), grid.end(), [lo = lo](double w) { return w < lo; }), grid.end());
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

void sumDerivativeOrders(const std::vector<MatrixX>& reactive, double omega, MatrixXc& total) {
    // (i omega)^v is real for even v (+-omega^v) and imaginary for odd v, so the real and imaginary parts are
    // sums of real matrices: no complex multiplications.
    const Eigen::Index n = reactive.front().rows(), m = reactive.front().cols();
    total.resize(n, m);
    total.real() = reactive[0];
    total.imag().setZero();
    double power = 1.0;  // omega^v
    for (std::size_t v = 1; v < reactive.size(); ++v) {
        power *= omega;
        const double sign = (v % 4 == 0 || v % 4 == 1) ? 1.0 : -1.0;  // i^v = 1, i, -1, -i
        if (v % 2 == 0)
            total.real() += (sign * power) * reactive[v];
        else
            total.imag() += (sign * power) * reactive[v];
    }
}

}  // namespace ofreq
