// forces: the force balance of each body by category (seed sections 4-5): <folder>/forces and
// postProcessing/forces/<body>.dat.
#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

// The force balance of every body at the run's f-th frequency, each value checked to be finite.
std::vector<BodyForces> forcesAt(const SolvedRun& run, std::size_t f) {
    const CaseModel& model = run.model;
    const double omega = model.control.frequencies[f];
    std::vector<BodyForces> forces;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        forces.push_back(bodyForces(model, run.results.layout, b, omega, run.results.motion[f]));
        const Body& body = model.bodies[b];
        eachCategory(forces[b], [&](const char* category, const std::string& name, const MatrixXc& v) {
            checkValues(v, model, omega, [&](Eigen::Index i) {
                return "the forces (" + std::string(category) + (name.empty() ? "" : " " + name) + ") on " +
                       bodyDof(body, static_cast<std::size_t>(i));
            });
        });
    }
    return forces;
}

class ForcesFunction : public FunctionObject {
public:
    void execute(const SolvedRun& run, SharedResults&) override {
        for (std::size_t f = 0; f < run.model.control.frequencies.size(); ++f) forces_.push_back(forcesAt(run, f));
    }

    void write(const SolvedRun& run, const SharedResults&, std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run.model;
        const std::vector<std::string>& names = run.folderNames;
        OutputTarget table{"postProcessing/forces", {}};
        for (std::size_t f = 0; f < names.size(); ++f)
            targets[f].files.push_back(
                {"forces", [this, &model, &names, f] { return forcesFile(model, forces_[f], f, names[f]); }});
        for (std::size_t b = 0; b < model.bodies.size(); ++b)
            table.files.push_back(
                {model.bodies[b].name + ".dat", [this, &model, b] { return forcesTable(model, forces_, b); }});
        targets.push_back(std::move(table));
    }

private:
    std::vector<std::vector<BodyForces>> forces_;  // [frequency][body]
};

}  // namespace

extern const FunctionObjectMaker newForces = makeFunctionObject<ForcesFunction>;

}  // namespace ofreq
