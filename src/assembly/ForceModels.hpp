#pragma once
// The first force models (ForceModel.hpp): what oFreq's assembler added by hand before issue 8.
#include <vector>

#include "assembly/ForceModel.hpp"
#include "assembly/HydroMatrices.hpp"
#include "model/CaseModel.hpp"

namespace ofreq {

// The user forces of constant/forces (seed section 2): the reactive and cross-body sums per order (eq. 2.7, 2.8)
// placed per eq. 5.1, once; the active forces (eq. 2.6) at each frequency, the same for every direction.
class UserForceModel : public ForceModel {
public:
    UserForceModel(const CaseModel& model, const GlobalLayout& layout) : model_(model), layout_(layout) {}
    const char* name() const override { return "user forces"; }
    void addConstant(std::vector<MatrixX>& constant, std::vector<MatrixX>& magnitude) const override;
    void addAtFrequency(double omega, FrequencySystem& ws, bool active) const override;

private:
    const CaseModel& model_;
    const GlobalLayout& layout_;
};

// The bodies' own inertia: the momentum matrix of each body about its reference point (eq. 4.1) as an order-2
// term (eq. 5.3), once.
class MomentumModel : public ForceModel {
public:
    MomentumModel(const CaseModel& model, const GlobalLayout& layout) : model_(model), layout_(layout) {}
    const char* name() const override { return "body inertia"; }
    void addConstant(std::vector<MatrixX>& constant, std::vector<MatrixX>& magnitude) const override;

private:
    const CaseModel& model_;
    const GlobalLayout& layout_;
};

// The hydrodynamic databases (seed section 3): restoring, radiation damping, added mass and wave excitation of
// each body at omega (eq. 3.1-3.4, interpolated in frequency and heading), then the hydrodynamic cross-body
// blocks (eq. 3.5).
class HydroDatabaseModel : public ForceModel {
public:
    HydroDatabaseModel(const CaseModel& model, const GlobalLayout& layout);
    const char* name() const override { return "hydrodynamic databases"; }
    void addAtFrequency(double omega, FrequencySystem& ws, bool active) const override;

private:
    const CaseModel& model_;
    const GlobalLayout& layout_;
    std::vector<std::vector<HeadingSource>> directionBrackets_;  // per database: the case's directions in its grid
};

}  // namespace ofreq
