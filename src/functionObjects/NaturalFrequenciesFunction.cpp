// naturalFrequencies: the natural frequencies and modes of the coupled undamped system with the frequency-dependent
// added mass (docs/output.md): logged, and written to postProcessing/naturalFrequencies.
#include <cmath>
#include <cstdio>

#include "functionObjects/FunctionObject.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"

namespace ofreq {

namespace {

class NaturalFrequenciesFunction : public FunctionObject {
public:
    void execute(const SolvedRun& run, SharedResults&) override {
        natural_ = naturalFrequencies(run.assembler);
        const NaturalFrequencies& natural = natural_;
        std::printf("\nnatural frequencies (%zu modes, %d without restoring):\n", natural.modes.size(),
                    natural.freeModes);
        for (const std::string& n : natural.notes) std::printf("%s\n", n.c_str());
        for (const NaturalMode& m : natural.modes)
            std::printf(
                "  omega = %-12.6g rad/s  T = %-10.5g s  damping ratio %-10.4g %s (%.0f%% of the potential "
                "energy)%s%s\n",
                m.frequency, 2 * std::acos(-1.0) / m.frequency, m.dampingRatio, m.dominantDof.c_str(),
                100 * m.energyShare,
                m.note.empty() ? ""
                : m.converged  ? "  "
                               : "  warning: ",
                m.note.c_str());
        for (std::size_t k = 0; k < natural.modes.size(); ++k) {
            const NaturalMode& m = natural.modes[k];
            const std::string mode = "natural mode " + std::to_string(k + 1);
            if (!std::isfinite(m.frequency)) notFinite("the frequency of " + mode, m.frequency, "");
            if (!std::isfinite(m.dampingRatio)) notFinite("the damping ratio of " + mode, m.dampingRatio, "");
            for (Eigen::Index i = 0; i < m.shape.size(); ++i)
                if (!std::isfinite(m.shape(i)))
                    notFinite("the shape of " + mode + ", " + run.results.layout.labels[static_cast<std::size_t>(i)],
                              m.shape(i), "");
        }
    }

    void write(const SolvedRun& run, const SharedResults&, std::vector<OutputTarget>& targets) const override {
        targets.push_back({"postProcessing/naturalFrequencies",
                           {{"", [this, &run] { return naturalFrequenciesFile(run.model, run.results, natural_); }}}});
    }

private:
    NaturalFrequencies natural_;
};

}  // namespace

extern const FunctionObjectMaker newNaturalFrequencies = makeFunctionObject<NaturalFrequenciesFunction>;

}  // namespace ofreq
