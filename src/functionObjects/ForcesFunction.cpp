// forces: the force balance of each body by category (seed sections 4-5): <folder>/forces and
// postProcessing/forces/<body>.dat.
#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

class ForcesFunction : public FunctionObject {
public:
    void execute(const SolvedRun& run, SharedResults&) override {
        run_ = &run;
        const CaseModel& model = run.model;
        forces_.resize(model.control.frequencies.size());
        for (std::size_t f = 0; f < forces_.size(); ++f) {
            const double omega = model.control.frequencies[f];
            for (std::size_t b = 0; b < model.bodies.size(); ++b) {
                forces_[f].push_back(bodyForces(model, run.results.layout, b, omega, run.results.motion[f]));
                const Body& body = model.bodies[b];
                eachCategory(forces_[f][b], [&](const char* category, const std::string& name, const MatrixXc& v) {
                    checkValues(v, model, omega, [&](Eigen::Index i) {
                        return "the forces (" + std::string(category) + (name.empty() ? "" : " " + name) +
                               ") on body " + body.name + ", DOF " +
                               std::string(dofName(body.dofs[static_cast<std::size_t>(i)]));
                    });
                });
            }
        }
    }

    void write(std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run_->model;
        const std::vector<std::string>& names = run_->folderNames;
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
    const SolvedRun* run_ = nullptr;
    std::vector<std::vector<BodyForces>> forces_;  // [frequency][body]
};

}  // namespace

std::unique_ptr<FunctionObject> newForces() {
    return std::make_unique<ForcesFunction>();
}

}  // namespace ofreq
