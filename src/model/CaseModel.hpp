#pragma once
// The case model: everything read from a case, checked and resolved, immutable while solving
// (pinocchio's Model; the per-frequency workspace lives in assembly/).
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/Dofs.hpp"
#include "core/RigidBody.hpp"
#include "core/Types.hpp"
#include "hydro/HydroDatabase.hpp"
#include "model/Control.hpp"

namespace ofreq {

// A reactive coefficient matrix of one derivative order (seed eq. 2.3-2.5): rows are the owner's DOFs,
// columns the DOFs of the body whose motion it multiplies.
struct OrderMatrix {
    int order = 0;
    MatrixX k;
};

// One user active force on one body (seed eq. 2.1-2.2), complex per DOF of the body. Constant when
// `frequencies` is empty (values has one column), otherwise tabulated: one column per table frequency.
struct ActiveUserForce {
    std::string name;
    std::vector<double> frequencies;
    MatrixXc values;       // nDof x max(1, frequencies.size())
    SourceLocation where;  // the force's definition in constant/forces, for messages
};

struct ReactiveUserForce {
    std::string name;
    std::vector<OrderMatrix> orders;  // nDof x nDof each
    SourceLocation where;             // the force's definition in constant/forces, for messages
};

struct CrossBodyUserForce {
    std::string name;
    std::size_t linkedBody = 0;       // index into CaseModel::bodies
    std::vector<OrderMatrix> orders;  // nDof(owner) x nDof(linked) each
    SourceLocation where;             // the force's definition in constant/forces, for messages
};

// dofs: the body's equations, in the order of the global system.
struct Body : RigidBody {
    std::vector<ActiveUserForce> activeForces;
    std::vector<ReactiveUserForce> reactiveForces;
    std::vector<CrossBodyUserForce> crossBodyForces;
    int hydro = -1;                        // index into CaseModel::hydro, or -1
    std::vector<Eigen::Index> hydroIndex;  // for each body DOF, its row in the database
    // Where the inputs of the momentum matrix were read, for messages about coefficients that overflow.
    SourceLocation where, massAt, centreOfMassAt, referencePointAt;
};

// A hydrodynamic cross-body block placed in the global system (seed eq. 3.5).
struct HydroCrossLink {
    std::size_t owner = 0, linked = 0;  // body indices
    std::size_t block = 0;              // index into the owner's database crossBody blocks
};

struct CaseModel {
    std::filesystem::path caseDir;
    Control control;
    std::vector<Body> bodies;
    std::vector<HydroDatabase> hydro;
    std::vector<HydroCrossLink> hydroLinks;
    std::vector<std::string> notes;  // what was read and every default taken, for the log
    std::vector<std::string> warnings;
    int maxOrder = 2;  // highest derivative order present (at least 2: the mass)
    // Body name -> index, filled by readCase so that finding a body by name is O(1) (a model built by hand
    // may leave it empty: findBody then searches).
    std::unordered_map<std::string, std::size_t> bodyIndex;

    std::size_t findBody(const std::string& name) const;  // npos when absent
    // "(a, b, c)": the bodies' names, for messages that list them (the first 20, then how many more).
    std::string bodyList() const;
};

// Reads system/controlDict, constant/bodies, constant/forces and constant/hydroData/*; throws InputError.
CaseModel readCase(const std::filesystem::path& caseDir);

// Parses the file `relativePath` of the case (constant/points, constant/power, constant/waves) that the output
// `output` of controlDict's outputs needs; when the file does not exist, the error stands at that output:
// "found points in outputs, which needs the file constant/points: there is no such file".
dict::Dictionary parseOutputInput(const std::filesystem::path& caseDir, const Control& control,
                                  const std::string& relativePath, const std::string& name, std::string_view output);

}  // namespace ofreq
