#pragma once
// An output of the run, as OpenFOAM's functionObjects: read its input before anything is solved, execute once on
// the solved motions, write its files into the run's one transaction. The table in FunctionObjects.cpp selects
// them by the names of controlDict's outputs.
#include <memory>
#include <string>
#include <vector>

#include "core/CaseTransaction.hpp"
#include "postprocessing/Points.hpp"
#include "postprocessing/Power.hpp"
#include "writers/ResponseWriter.hpp"

namespace ofreq {

// What one output reads or computes and a later one uses (statistics writes the points' and the absorbers').
struct SharedResults {
    std::vector<BodyPoint> points;  // constant/points, read by the points output
    // [quantity of control.outputs][point][frequency]: the point's response, 3 x nDirections (points' execute)
    std::vector<std::vector<std::vector<MatrixXc>>> pointValues;
    const PowerSettings* power = nullptr;             // constant/power, read by the power output
    std::vector<std::vector<VectorX>> absorbedPower;  // [frequency][absorber]: per direction (power's execute)
};

// The solved run every function object executes on.
struct SolvedRun {
    const CaseModel& model;
    const GlobalAssembler& assembler;
    const RunResults& results;
    const std::vector<std::string>& folderNames;  // the frequency folders, [frequency]
};

class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    // Reads what the output needs from the case (InputError with the file and line), before anything is solved;
    // prints what it read.
    virtual void read(const CaseModel&, SharedResults&) {}
    // Computes the output from the solved motions, once, and checks that every value it will write is finite
    // (SolveError); what a later output uses goes to `shared`.
    virtual void execute(const SolvedRun& run, SharedResults& shared) = 0;
    // Appends its files to the frequency folders (targets[0 .. nFrequencies - 1]) and adds its postProcessing
    // targets, for the run and shared results it executed on. The files' text is made from what execute computed,
    // when the transaction writes them: the function object, `run` and `shared` (FunctionObjects holds them)
    // outlive the commit, so the text functions may keep references to them.
    virtual void write(const SolvedRun& run, const SharedResults& shared, std::vector<OutputTarget>& targets) const = 0;
};

// What the table of FunctionObjects.cpp calls to make a function object. Each output's file defines its own, with
// external linkage, after its class: `extern const FunctionObjectMaker newPoints = makeFunctionObject<PointsFunction>;`
// (a constant initialisation: ready before any code runs).
using FunctionObjectMaker = std::unique_ptr<FunctionObject> (*)();

template <class F>
std::unique_ptr<FunctionObject> makeFunctionObject() {
    return std::make_unique<F>();
}

// "body <name>, DOF <dof>": how a message names the i-th DOF of a body.
inline std::string bodyDof(const Body& body, std::size_t i) {
    return "body " + body.name + ", DOF " + std::string(dofName(body.dofs[i]));
}

}  // namespace ofreq
