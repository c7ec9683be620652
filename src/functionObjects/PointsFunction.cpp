// points: the motions of the named points of constant/points, x_p = xi + theta x (p - referencePoint), for every
// response quantity: <folder>/point<Quantity> and postProcessing/points/<quantity>/<point>.dat.
#include <iostream>

#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

class PointsFunction : public FunctionObject {
public:
    void read(const CaseModel& model, SharedResults& shared) override {
        shared.points = readPoints(model.caseDir, model);
        std::cout << "read constant/points: " << shared.points.size() << " points\n";
    }

    void execute(const SolvedRun& run, SharedResults& shared) override {
        const CaseModel& model = run.model;
        const std::vector<BodyPoint>& points = shared.points;
        const std::size_t nF = model.control.frequencies.size();
        shared.pointValues.assign(model.control.outputs.size(),
                                  std::vector<std::vector<MatrixXc>>(points.size(), std::vector<MatrixXc>(nF)));
        static const char* axes[3] = {"x", "y", "z"};
        for (std::size_t f = 0; f < nF; ++f)
            for (std::size_t k = 0; k < model.control.outputs.size(); ++k) {
                const Quantity q = model.control.outputs[k];
                for (std::size_t i = 0; i < points.size(); ++i) {
                    const BodyPoint& p = points[i];
                    MatrixXc& v = shared.pointValues[k][i][f];
                    v = pointValues(model, run.results, p, f, q);
                    checkValues(v, model, model.control.frequencies[f], [&](Eigen::Index c) {
                        return q.name() + " of point " + p.name + " (body " + model.bodies[p.body].name +
                               "), component " + axes[c];
                    });
                }
            }
    }

    void write(const SolvedRun& run, const SharedResults& shared, std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run.model;
        const std::vector<std::string>& names = run.folderNames;
        for (std::size_t k = 0; k < model.control.outputs.size(); ++k) {
            const Quantity q = model.control.outputs[k];
            OutputTarget table{"postProcessing/points/" + q.name(), {}};
            for (std::size_t f = 0; f < names.size(); ++f)
                targets[f].files.push_back({pointResponseFileName(q), [&model, &shared, &names, f, k, q] {
                                                return pointResponseFile(model, shared.points, shared.pointValues[k], f,
                                                                         q, names[f]);
                                            }});
            for (std::size_t i = 0; i < shared.points.size(); ++i)
                table.files.push_back({shared.points[i].name + ".dat", [&model, &shared, i, k, q] {
                                           return pointTable(model, shared.points[i], shared.pointValues[k][i], q);
                                       }});
            targets.push_back(std::move(table));
        }
    }
};

}  // namespace

extern const FunctionObjectMaker newPoints = makeFunctionObject<PointsFunction>;

}  // namespace ofreq
