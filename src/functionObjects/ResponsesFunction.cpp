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
        const CaseModel& model = run.model;
        for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
            const double omega = model.control.frequencies[f];
            for (Quantity q : model.control.outputs) {
                const MatrixXc v = q.factor(omega) * run.results.motion[f];
                for (std::size_t b = 0; b < model.bodies.size(); ++b) {
                    const Body& body = model.bodies[b];
                    checkValues(v.middleRows(run.results.layout.offset[b], static_cast<Eigen::Index>(body.dofs.size())),
                                model, omega, [&](Eigen::Index i) {
                                    return q.name() + " of " + bodyDof(body, static_cast<std::size_t>(i));
                                });
                }
            }
        }
    }

    void write(const SolvedRun& run, const SharedResults&, std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run.model;
        const RunResults& results = run.results;
        for (std::size_t f = 0; f < run.folderNames.size(); ++f)
            for (Quantity q : model.control.outputs)
                targets[f].files.push_back({q.name(), [&model, &results, f, q, name = run.folderNames[f]] {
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
};

}  // namespace

extern const FunctionObjectMaker newResponses = makeFunctionObject<ResponsesFunction>;

}  // namespace ofreq
