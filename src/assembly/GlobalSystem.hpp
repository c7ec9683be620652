#pragma once
// Seed sections 5 and 6: the global matrices of all bodies, per derivative order, and their sum.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "assembly/ForceModel.hpp"
#include "assembly/HydroMatrices.hpp"
#include "model/CaseModel.hpp"

namespace ofreq {

// Where each body's equations sit in the global system.
struct GlobalLayout {
    std::vector<Eigen::Index> offset;  // first global row of each body
    Eigen::Index size = 0;
    std::vector<std::string> labels;  // "body:dof" per global row, for messages
};
GlobalLayout globalLayout(const CaseModel& model);

// The per-frequency workspace (pinocchio's Data): sized once, reused for every frequency.
struct FrequencySystem {
    std::vector<MatrixX> reactive;  // [v]: global [F_React]_v, eq. 5.1 with 5.3
    MatrixXc active;                // global [F_Active], eq. 5.4, one column per wave direction
    MatrixXc total;                 // eq. 6.1
    // [v]: the sum over the terms of order v (each user force, the momentum matrix, each hydrodynamic term) of
    // their magnitudes |K_v|, entry by entry; and E = sum_v omega^v magnitude[v] = sum_t |A_t|, the term
    // magnitudes of eq. 6.1 that the solver's componentwise condition measures against (docs/mathematics.md 7).
    std::vector<MatrixX> magnitude;
    MatrixX termMagnitude;
    HydroMatrices hydro;  // scratch
    MatrixX cross[3];     // scratch
};

class GlobalAssembler {
public:
    // Everything that does not depend on frequency is assembled here once, from every force model
    // (forceModels(): the user reactive and cross-body sums, eq. 2.7, 2.8, placed per eq. 5.1, and the momentum
    // matrices, eq. 5.2, added per eq. 5.3). The models refer to this object's layout: it is neither copied nor
    // moved.
    explicit GlobalAssembler(const CaseModel& model);
    GlobalAssembler(const GlobalAssembler&) = delete;
    GlobalAssembler& operator=(const GlobalAssembler&) = delete;

    const GlobalLayout& layout() const { return layout_; }
    int maxOrder() const { return static_cast<int>(constant_.size()) - 1; }
    FrequencySystem workspace() const;

    // Eq. 5.1-5.4 at omega: the constant part plus every force model's terms at omega (the hydrodynamic
    // matrices, eq. 3.1-3.5, and the active forces, eq. 2.6); then eq. 6.1 into ws.total, and the term magnitudes into
    // ws.termMagnitude. A coefficient that is not finite (an input that overflows, such as a frequency of 1e300 rad/s
    // squared) is an InputError naming the input that caused it.
    void assemble(double omega, FrequencySystem& ws) const;
    // The reactive orders alone (ws.reactive), without the active forces: for the natural frequencies, where
    // omega is not a wave frequency of the run.
    void assembleReactive(double omega, FrequencySystem& ws) const;
    // The frequencies at which every database can be evaluated: [0, inf) without databases.
    std::pair<double, double> frequencyRange() const;
    // The frequencies at which every database holds its added mass and damping, in increasing order (the union
    // of the databases' grids within frequencyRange(), from 0 when every database has addedMassZero); empty
    // without databases. The natural frequencies search between them.
    std::vector<double> radiationGrid() const;

private:
    void assembleOrders(double omega, FrequencySystem& ws, bool active) const;
    [[noreturn]] void reportNonFinite(double omega, const FrequencySystem& ws) const;
    [[noreturn]] void reportNonFiniteConstant() const;
    std::string rowLabel(Eigen::Index row) const;
    const CaseModel& model_;
    GlobalLayout layout_;
    std::vector<MatrixX> constant_;           // [v], global
    std::vector<MatrixX> constantMagnitude_;  // [v], global: sum of |K_v| over the constant terms
    std::vector<std::unique_ptr<ForceModel>> models_;
};

// Eq. 6.1: [F_React] = sum_v [F_React]_v (i omega)^v.
void sumDerivativeOrders(const std::vector<MatrixX>& reactive, double omega, MatrixXc& total);

}  // namespace ofreq
