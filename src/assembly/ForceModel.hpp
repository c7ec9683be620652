#pragma once
// What a force model is to the assembler: a contributor of K_v blocks (reactive terms, seed eq. 5.1 and 5.3) and
// active columns (eq. 5.4) to the global equation of motion sum_v (i omega)^v K_v X = F. The user forces, the
// bodies' momentum matrices and the hydrodynamic databases are the first models (ForceModels.hpp); a new one
// (a linearised drag, a mooring system) is one more class here, listed once in forceModels(), and the assembler
// does not change (docs/developing.md, "Where to add a force model").
#include <memory>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace ofreq {

struct CaseModel;
struct GlobalLayout;
struct FrequencySystem;

class ForceModel {
public:
    virtual ~ForceModel() = default;
    virtual const char* name() const = 0;

    // The frequency-independent terms, added once: constant[v] += K_v (global, n x n) and magnitude[v] += |K_v|
    // entry by entry, each term on its own so that terms that cancel show in the solver's condition estimate.
    virtual void addConstant(std::vector<MatrixX>& constant, std::vector<MatrixX>& magnitude) const {
        (void)constant, (void)magnitude;
    }

    // The terms at omega, added into ws.reactive[v]; with `active`, also ws.active (one column per direction) and
    // ws.magnitude[v]. Called concurrently for different frequencies on different workspaces: a model keeps no
    // state that changes here (its scratch lives in the FrequencySystem).
    virtual void addAtFrequency(double omega, FrequencySystem& ws, bool active) const {
        (void)omega, (void)ws, (void)active;
    }
};

// The models of a case, in the order their terms are added (which fixes the round-off of every sum).
std::vector<std::unique_ptr<ForceModel>> forceModels(const CaseModel& model, const GlobalLayout& layout);

}  // namespace ofreq
