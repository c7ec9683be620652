// statistics: for each sea state of constant/waves, the spectral moments and short-term statistics of every
// response quantity (and of the points, and the absorbed power, when those outputs are on), and the motion
// spectra: postProcessing/statistics/<seaState>/ and postProcessing/spectra/<seaState>/.
#include <cstdio>
#include <functional>
#include <iostream>

#include "core/NumberFormat.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

// The spectrum of one response series (rows of `series(f)` are the directions) at every frequency of the run.
template <class Series>
std::vector<double> spectrumOf(const CaseModel& model, const SeaStateRun& run, Series series) {
    std::vector<double> s(model.control.frequencies.size());
    for (std::size_t f = 0; f < s.size(); ++f)
        s[f] = responseSpectrum(series(f), run.weights, run.state.spectrum(model.control.frequencies[f]));
    return s;
}

std::vector<ResponseStatistics> bodyStatistics(const CaseModel& model, const RunResults& results,
                                               const SeaStateRun& run, std::size_t b, Quantity q) {
    std::vector<ResponseStatistics> out;
    const Eigen::Index o = results.layout.offset[b];
    for (std::size_t i = 0; i < model.bodies[b].dofs.size(); ++i) {
        const auto s = spectrumOf(model, run, [&](std::size_t f) {
            return VectorXc(q.factor(model.control.frequencies[f]) *
                            results.motion[f].row(o + static_cast<Eigen::Index>(i)).transpose());
        });
        out.push_back(responseStatistics(spectralMoments(model.control.frequencies, s), run.state.duration));
    }
    return out;
}

// `values` [frequency]: the point's response, 3 x nDirections.
std::vector<ResponseStatistics> pointStatistics(const CaseModel& model, const SeaStateRun& run,
                                                const std::vector<MatrixXc>& values) {
    std::vector<ResponseStatistics> out;
    for (Eigen::Index k = 0; k < 3; ++k) {
        const auto s = spectrumOf(model, run, [&](std::size_t f) { return VectorXc(values[f].row(k).transpose()); });
        out.push_back(responseStatistics(spectralMoments(model.control.frequencies, s), run.state.duration));
    }
    return out;
}

// J = rho g^2 int S(omega) / (2 omega) d omega, W/m.
double seaStateEnergyFlux(const CaseModel& model, const SeaStateRun& run, const PowerSettings& power) {
    const std::vector<double>& w = model.control.frequencies;
    std::vector<double> flux(w.size());
    for (std::size_t f = 0; f < w.size(); ++f)
        flux[f] = w[f] > 0 ? power.rho * power.g * power.g * run.state.spectrum(w[f]) / (2 * w[f]) : 0.0;
    return spectralMoments(w, flux).m0;
}

// P = int 2 S(omega) sum_k w_k P1(omega, beta_k) d omega, W; `absorbed` [frequency][absorber] per direction.
double seaStateAbsorbedPower(const CaseModel& model, const SeaStateRun& run,
                             const std::vector<std::vector<VectorX>>& absorbed, std::size_t a) {
    const std::vector<double>& w = model.control.frequencies;
    std::vector<double> density(w.size());
    for (std::size_t f = 0; f < w.size(); ++f) {
        const VectorX& pw = absorbed[f][a];
        double sum = 0;
        for (std::size_t k = 0; k < run.weights.size(); ++k) sum += run.weights[k] * pw(static_cast<Eigen::Index>(k));
        density[f] = 2 * run.state.spectrum(w[f]) * sum;
    }
    return spectralMoments(w, density).m0;
}

void checkStatistics(const std::vector<ResponseStatistics>& st, const std::string& what, const SeaStateRun& run,
                     const std::function<std::string(std::size_t)>& component) {
    for (std::size_t i = 0; i < st.size(); ++i) {
        const ResponseStatistics& r = st[i];
        const std::pair<const char*, double> entries[] = {{"m0", r.m.m0},
                                                          {"m1", r.m.m1},
                                                          {"m2", r.m.m2},
                                                          {"m4", r.m.m4},
                                                          {"rms", r.rms},
                                                          {"significantAmplitude", r.significantAmplitude},
                                                          {"significantDoubleAmplitude", r.significantDoubleAmplitude},
                                                          {"Tz", r.tz},
                                                          {"mostProbableMaximum", r.mostProbableMaximum}};
        for (const auto& [key, v] : entries)
            if (!std::isfinite(v))
                notFinite(std::string("the statistic ") + key + " of " + what + " of " + component(i), v,
                          " in sea state " + run.state.name);
    }
}

class StatisticsFunction : public FunctionObject {
public:
    // constant/waves: the sea states, each with its weights over the case's directions and the share of its m0
    // that the case's frequencies cover.
    void read(const CaseModel& model, SharedResults&) override {
        Log notes;
        const dict::Dictionary waves =
            parseOutputInput(model.caseDir, model.control, "constant/waves", "waves", "statistics");
        for (waves::SeaState& st : waves::readSeaStates(waves, notes)) {
            SeaStateRun run{st, waves::directionWeights(st, model.control.directions), 0.0};
            std::vector<double> s(model.control.frequencies.size());
            for (std::size_t f = 0; f < s.size(); ++f) s[f] = st.spectrum(model.control.frequencies[f]);
            run.coverage = waves::frequencyCoverage(st, spectralMoments(model.control.frequencies, s).m0,
                                                    model.control.frequencies);
            seaStates_.push_back(std::move(run));
        }
        notes.print(std::cout);
        for (const SeaStateRun& r : seaStates_) {
            std::printf("sea state %s: %s; the run's frequencies hold %.4f of its m0\n", r.state.name.c_str(),
                        r.state.spectrum.describe().c_str(), r.coverage);
            if (r.coverage < 0.99 || r.coverage > 1.01)
                std::printf(
                    "warning: sea state %s: the trapezoidal m0 over the run's frequencies is %.4f of Hs^2/16: the "
                    "statistics miss part of the spectrum (give frequencies that span and resolve it)\n",
                    r.state.name.c_str(), r.coverage);
        }
    }

    void execute(const SolvedRun& run, SharedResults& shared) override {
        for (const SeaStateRun& state : seaStates_) results_.push_back(compute(run, shared, state));
    }

    void write(const SolvedRun& solved, const SharedResults& shared,
               std::vector<OutputTarget>& targets) const override {
        const CaseModel& model = solved.model;
        for (std::size_t s = 0; s < seaStates_.size(); ++s) {
            const SeaStateRun& run = seaStates_[s];
            const SeaStateResults& r = results_[s];
            OutputTarget stats{"postProcessing/statistics/" + run.state.name, {}};
            OutputTarget spectra{"postProcessing/spectra/" + run.state.name, {}};
            for (std::size_t k = 0; k < model.control.outputs.size(); ++k) {
                stats.files.push_back({model.control.outputs[k].name(),
                                       [&model, &run, &r, k] { return statisticsFile(model, run, r, k); }});
                if (!shared.points.empty())
                    stats.files.push_back(
                        {pointResponseFileName(model.control.outputs[k]), [&model, &run, &r, &shared, k] {
                             return pointStatisticsFile(model, run, r, shared.points, k);
                         }});
            }
            for (std::size_t b = 0; b < model.bodies.size(); ++b) {
                const std::string table = model.bodies[b].name + ".dat";
                stats.files.push_back({table, [&model, &run, &r, b] { return statisticsTable(model, run, r, b); }});
                spectra.files.push_back({table, [&model, &run, &r, b] { return spectraTable(model, run, r, b); }});
            }
            if (shared.power)
                stats.files.push_back(
                    {"power", [&model, &run, &r, &shared] { return seaStatePowerFile(model, run, r, *shared.power); }});
            targets.push_back(std::move(stats));
            targets.push_back(std::move(spectra));
        }
    }

private:
    // Everything the sea state's files hold, each value checked to be finite in the order they were checked before
    // anything was a function object (quantities by body then point, spectra, power).
    static SeaStateResults compute(const SolvedRun& solved, const SharedResults& shared, const SeaStateRun& run) {
        const CaseModel& model = solved.model;
        const std::vector<double>& w = model.control.frequencies;
        static const char* axes[3] = {"x", "y", "z"};
        SeaStateResults r;
        for (std::size_t k = 0; k < model.control.outputs.size(); ++k) {
            const Quantity q = model.control.outputs[k];
            r.bodies.emplace_back();
            r.points.emplace_back();
            for (std::size_t b = 0; b < model.bodies.size(); ++b) {
                r.bodies[k].push_back(bodyStatistics(model, solved.results, run, b, q));
                checkStatistics(r.bodies[k][b], q.name(), run,
                                [&](std::size_t i) { return bodyDof(model.bodies[b], i); });
            }
            for (std::size_t p = 0; p < shared.points.size(); ++p) {
                r.points[k].push_back(pointStatistics(model, run, shared.pointValues[k][p]));
                checkStatistics(r.points[k][p], q.name(), run, [&](std::size_t c) {
                    return "point " + shared.points[p].name + ", component " + axes[c];
                });
            }
        }
        for (std::size_t b = 0; b < model.bodies.size(); ++b)
            r.spectra.push_back(
                MatrixX(static_cast<Eigen::Index>(w.size()), static_cast<Eigen::Index>(model.bodies[b].dofs.size())));
        for (std::size_t f = 0; f < w.size(); ++f)
            for (std::size_t b = 0; b < model.bodies.size(); ++b)
                for (std::size_t i = 0; i < model.bodies[b].dofs.size(); ++i) {
                    const Eigen::Index row = solved.results.layout.offset[b] + static_cast<Eigen::Index>(i);
                    const double sx = responseSpectrum(solved.results.motion[f].row(row).transpose(), run.weights,
                                                       run.state.spectrum(w[f]));
                    r.spectra[b](static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(i)) = sx;
                    if (!std::isfinite(sx))
                        notFinite("the motion spectrum of " + bodyDof(model.bodies[b], i), sx,
                                  " at " + formatNumber(w[f], 10) + " rad/s in sea state " + run.state.name);
                }
        if (!shared.power) return r;
        r.energyFlux = seaStateEnergyFlux(model, run, *shared.power);
        if (!std::isfinite(r.energyFlux))
            notFinite("the energy flux J of constant/power", r.energyFlux, " in sea state " + run.state.name);
        for (std::size_t a = 0; a < shared.power->absorbers.size(); ++a) {
            const double pm = r.power.emplace_back(seaStateAbsorbedPower(model, run, shared.absorbedPower, a));
            if (!std::isfinite(pm) || (r.energyFlux > 0 && !std::isfinite(pm / r.energyFlux)))
                notFinite("the power (or capture width) of absorber " + shared.power->absorbers[a].name, pm,
                          " in sea state " + run.state.name);
        }
        return r;
    }

    std::vector<SeaStateRun> seaStates_;
    std::vector<SeaStateResults> results_;  // [sea state]
};

}  // namespace

extern const FunctionObjectMaker newStatistics = makeFunctionObject<StatisticsFunction>;

}  // namespace ofreq
