#include "postprocessing/ForceBalance.hpp"

#include "assembly/HydroMatrices.hpp"
#include "assembly/MomentumMatrix.hpp"
#include "assembly/UserForces.hpp"
#include "model/Quantity.hpp"

namespace ofreq {

MatrixXc reactiveForce(const std::vector<OrderMatrix>& orders, double omega, const MatrixXc& x) {
    MatrixXc f = MatrixXc::Zero(orders.empty() ? x.rows() : orders.front().k.rows(), x.cols());
    for (const OrderMatrix& o : orders) f -= derivativeFactor(o.order, omega) * (o.k.cast<Complex>() * x);
    return f;
}

BodyForces bodyForces(const CaseModel& model, const GlobalLayout& layout, std::size_t b, double omega,
                      const MatrixXc& x) {
    const Eigen::Index nd = x.cols();
    auto motion = [&](std::size_t k) {
        return MatrixXc(x.middleRows(layout.offset[k], static_cast<Eigen::Index>(model.bodies[k].dofs.size())));
    };
    const Complex iw(0, omega);
    const Body& body = model.bodies[b];
    const auto n = static_cast<Eigen::Index>(body.dofs.size());
    const MatrixXc xb = motion(b);
    BodyForces f;
    VectorXc active(n);
    sumUserActive(body, omega, active);
    f.userActive = active.replicate(1, nd);
    for (const ReactiveUserForce& r : body.reactiveForces)
        f.userReactive.push_back({r.name, "", reactiveForce(r.orders, omega, xb)});
    for (const CrossBodyUserForce& c : body.crossBodyForces)
        f.crossBody.push_back(
            {c.name, model.bodies[c.linkedBody].name, reactiveForce(c.orders, omega, motion(c.linkedBody))});
    f.excitation = MatrixXc::Zero(n, nd);
    f.radiation = MatrixXc::Zero(n, nd);
    f.hydrostatic = MatrixXc::Zero(n, nd);
    if (body.hydro >= 0) {
        const HydroDatabase& db = model.hydro[static_cast<std::size_t>(body.hydro)];
        HydroMatrices h;
        hydroMatrices(db, body.hydroIndex, omega, directionBrackets(db, model.control.directions), h);
        f.excitation = h.excitation;
        f.radiation = -((iw * h.damping.cast<Complex>() - omega * omega * h.addedMass.cast<Complex>()) * xb);
        f.hydrostatic = -(h.stiffness.cast<Complex>() * xb);
        MatrixX cross[3];
        for (const HydroCrossLink& link : model.hydroLinks) {
            if (link.owner != b) continue;
            hydroCross(db, db.crossBody[link.block], body.hydroIndex, model.bodies[link.linked].hydroIndex, omega,
                       cross);
            const MatrixXc xl = motion(link.linked);
            f.hydrostatic -= cross[0].cast<Complex>() * xl;
            f.radiation -= (iw * cross[1].cast<Complex>() - omega * omega * cross[2].cast<Complex>()) * xl;
        }
    }
    f.inertial = omega * omega * (momentumMatrix(body).cast<Complex>() * xb);
    f.sum = f.userActive + f.excitation + f.radiation + f.hydrostatic + f.inertial;
    for (const NamedForce& r : f.userReactive) f.sum += r.value;
    for (const NamedForce& c : f.crossBody) f.sum += c.value;
    return f;
}

}  // namespace ofreq
