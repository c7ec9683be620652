// power: the mean absorbed power and capture width of the absorbers of constant/power: <folder>/power and
// postProcessing/power/<absorber>.dat.
#include <iostream>

#include "core/NumberFormat.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

class PowerFunction : public FunctionObject {
public:
    void read(const CaseModel& model, SharedResults& shared) override {
        Log notes;
        power_ = readPower(model.caseDir, model, notes);
        notes.print(std::cout);
        std::cout << "read constant/power: " << power_.absorbers.size() << " absorbers\n";
        shared.power = &power_;
    }

    void execute(const SolvedRun& run, SharedResults& shared) override {
        const CaseModel& model = run.model;
        const std::vector<double>& w = model.control.frequencies;
        shared.absorbedPower.assign(w.size(), {});
        for (std::size_t f = 0; f < w.size(); ++f) {
            // rho g^2 / (4 omega) overflows for a huge rho or g, or a tiny omega: the capture width would be 0.
            const double flux = w[f] > 0 ? energyFlux(power_, w[f]) : 0.0;
            if (!std::isfinite(flux))
                notFinite("the energy flux rho g^2 / (4 omega) of constant/power", flux,
                          " at " + formatNumber(w[f], 10) + " rad/s");
            for (const Absorber& a : power_.absorbers) {
                const VectorX& pw = shared.absorbedPower[f].emplace_back(
                    absorbedPower(model, run.results.layout, a, w[f], run.results.motion[f]));
                for (Eigen::Index j = 0; j < pw.size(); ++j)
                    if (!std::isfinite(pw(j)) || (flux > 0 && !std::isfinite(pw(j) / flux)))
                        notFinite("the power (or capture width) of absorber " + a.name, pw(j) / (flux > 0 ? flux : 1.0),
                                  atFrequency(w[f], model.control.directions[static_cast<std::size_t>(j)]));
            }
        }
    }

    void write(const SolvedRun& run, const SharedResults& shared, std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = run.model;
        const std::vector<std::string>& names = run.folderNames;
        const std::vector<std::vector<VectorX>>& absorbed = shared.absorbedPower;
        OutputTarget table{"postProcessing/power", {}};
        for (std::size_t f = 0; f < names.size(); ++f)
            targets[f].files.push_back({"power", [this, &model, &names, &absorbed, f] {
                                            return powerFile(model, power_, absorbed[f], f, names[f]);
                                        }});
        for (std::size_t k = 0; k < power_.absorbers.size(); ++k)
            table.files.push_back({power_.absorbers[k].name + ".dat",
                                   [this, &model, &absorbed, k] { return powerTable(model, power_, absorbed, k); }});
        targets.push_back(std::move(table));
    }

private:
    PowerSettings power_;
};

}  // namespace

extern const FunctionObjectMaker newPower = makeFunctionObject<PowerFunction>;

}  // namespace ofreq
