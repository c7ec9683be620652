#include "assembly/ForceModels.hpp"

#include "assembly/GlobalSystem.hpp"
#include "assembly/MomentumMatrix.hpp"
#include "assembly/UserForces.hpp"

namespace ofreq {

std::vector<std::unique_ptr<ForceModel>> forceModels(const CaseModel& model, const GlobalLayout& layout) {
    std::vector<std::unique_ptr<ForceModel>> out;
    out.push_back(std::make_unique<UserForceModel>(model, layout));
    out.push_back(std::make_unique<MomentumModel>(model, layout));
    out.push_back(std::make_unique<HydroDatabaseModel>(model, layout));
    return out;
}

void UserForceModel::addConstant(std::vector<MatrixX>& constant, std::vector<MatrixX>& magnitude) const {
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
        const Body& body = model_.bodies[i];
        const Eigen::Index oi = layout_.offset[i];
        const auto ni = static_cast<Eigen::Index>(body.dofs.size());
        const UserForceSums sums = sumUserForces(body, model_);
        for (std::size_t v = 0; v < constant.size(); ++v) {
            constant[v].block(oi, oi, ni, ni) += sums.reactive[v];
            for (const UserForceSums::Cross& c : sums.cross) {
                const Eigen::Index oj = layout_.offset[c.linkedBody];
                constant[v].block(oi, oj, ni, c.orders[v].cols()) += c.orders[v];
            }
        }
        // The magnitudes force by force, so that forces that cancel show.
        for (const ReactiveUserForce& f : body.reactiveForces)
            for (const OrderMatrix& o : f.orders)
                magnitude[static_cast<std::size_t>(o.order)].block(oi, oi, ni, ni) += o.k.cwiseAbs();
        for (const CrossBodyUserForce& f : body.crossBodyForces)
            for (const OrderMatrix& o : f.orders)
                magnitude[static_cast<std::size_t>(o.order)].block(oi, layout_.offset[f.linkedBody], ni, o.k.cols()) +=
                    o.k.cwiseAbs();
    }
}

void UserForceModel::addAtFrequency(double omega, FrequencySystem& ws, bool active) const {
    if (!active) return;
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
        const Body& body = model_.bodies[i];
        const auto ni = static_cast<Eigen::Index>(body.dofs.size());
        VectorXc user(ni);
        sumUserActive(body, omega, user);
        ws.active.middleRows(layout_.offset[i], ni).colwise() += user;
    }
}

void MomentumModel::addConstant(std::vector<MatrixX>& constant, std::vector<MatrixX>& magnitude) const {
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
        const Eigen::Index oi = layout_.offset[i];
        const auto ni = static_cast<Eigen::Index>(model_.bodies[i].dofs.size());
        const MatrixX m = momentumMatrix(model_.bodies[i]);
        constant[2].block(oi, oi, ni, ni) += m;
        magnitude[2].block(oi, oi, ni, ni) += m.cwiseAbs();
    }
}

HydroDatabaseModel::HydroDatabaseModel(const CaseModel& model, const GlobalLayout& layout)
    : model_(model), layout_(layout) {
    for (const HydroDatabase& db : model.hydro)
        directionBrackets_.push_back(directionBrackets(db, model.control.directions));
}

void HydroDatabaseModel::addAtFrequency(double omega, FrequencySystem& ws, bool active) const {
    static const std::vector<HeadingSource> noDirections;
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
        const Body& body = model_.bodies[i];
        if (body.hydro < 0) continue;
        const Eigen::Index oi = layout_.offset[i];
        const auto ni = static_cast<Eigen::Index>(body.dofs.size());
        const auto h = static_cast<std::size_t>(body.hydro);
        hydroMatrices(model_.hydro[h], body.hydroIndex, omega, active ? directionBrackets_[h] : noDirections, ws.hydro);
        ws.reactive[0].block(oi, oi, ni, ni) += ws.hydro.stiffness;
        ws.reactive[1].block(oi, oi, ni, ni) += ws.hydro.damping;
        ws.reactive[2].block(oi, oi, ni, ni) += ws.hydro.addedMass;
        if (active) {
            ws.active.middleRows(oi, ni) += ws.hydro.excitation;
            ws.magnitude[0].block(oi, oi, ni, ni) += ws.hydro.stiffness.cwiseAbs();
            ws.magnitude[1].block(oi, oi, ni, ni) += ws.hydro.damping.cwiseAbs();
            ws.magnitude[2].block(oi, oi, ni, ni) += ws.hydro.addedMass.cwiseAbs();
        }
    }
    for (const HydroCrossLink& link : model_.hydroLinks) {
        const Body& owner = model_.bodies[link.owner];
        const Body& linked = model_.bodies[link.linked];
        const HydroDatabase& db = model_.hydro[static_cast<std::size_t>(owner.hydro)];
        hydroCross(db, db.crossBody[link.block], owner.hydroIndex, linked.hydroIndex, omega, ws.cross);
        const Eigen::Index oi = layout_.offset[link.owner], oj = layout_.offset[link.linked];
        for (std::size_t v = 0; v < 3; ++v) {
            ws.reactive[v].block(oi, oj, ws.cross[v].rows(), ws.cross[v].cols()) += ws.cross[v];
            if (active) ws.magnitude[v].block(oi, oj, ws.cross[v].rows(), ws.cross[v].cols()) += ws.cross[v].cwiseAbs();
        }
    }
}

}  // namespace ofreq
