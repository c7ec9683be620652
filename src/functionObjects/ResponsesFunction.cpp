// The response quantities of controlDict's outputs (motion, velocity, acceleration, derivative<N>):
// <folder>/<quantity> and postProcessing/<quantity>/<body>.dat.
#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"

namespace ofreq {

namespace {

class ResponsesFunction : public FunctionObject {
public:
    // The values are the motions times (i omega)^v, made as each file is written: nothing to keep.
    void execute(const SolvedRun& run, SharedResults&) override {
        run_ = &run;
        const CaseModel& model = run.model;
        for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
            const double omega = model.control.frequencies[f];
            for (Quantity q : model.control.outputs) {
                const MatrixXc v = q.factor(omega) * run.results.motion[f];
                for (std::size_t b = 0; b < model.bodies.size(); ++b) {
                    const Body& body = model.bodies[b];
                    checkValues(v.middleRows(run.results.layout.offset[b], static_cast<Eigen::Index>(body.dofs.size())),
                                model, omega, [&](Eigen::Index i) {
                                    return q.name() + " of body " + body.name + ", DOF " +
                                           std::string(dofName(body.dofs[static_cast<std::size_t>(i)]));
                                });
                }
            }
        }
    }

    void write(std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run_->model;
        const RunResults& results = run_->results;
        for (std::size_t f = 0; f < run_->folderNames.size(); ++f)
            for (Quantity q : model.control.outputs)
                targets[f].files.push_back({q.name(), [&model, &results, f, q, name = run_->folderNames[f]] {
                                                return responseFile(model, results, f, q, name);
                                            }});
        for (Quantity q : model.control.outputs) {
            OutputTarget t{"postProcessing/" + q.name(), {}};
            for (std::size_t b = 0; b < model.bodies.size(); ++b)
                t.files.push_back({model.bodies[b].name + ".dat",
                                   [&model, &results, b, q] { return responseTable(model, results, b, q); }});
            targets.push_back(std::move(t));
        }
    }

private:
    const SolvedRun* run_ = nullptr;
};

}  // namespace

std::unique_ptr<FunctionObject> newResponses() {
    return std::make_unique<ResponsesFunction>();
}

}  // namespace ofreq
