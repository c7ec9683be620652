// oFreq: solves the coupled linear frequency-domain equations of motion of all bodies of a case, at every wave
// frequency and direction, and writes one output folder per frequency.
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <unordered_set>

#include "assembly/GlobalSystem.hpp"
#include "core/Errors.hpp"
#include "model/CaseModel.hpp"
#include "solver/FrequencySweep.hpp"
#include "solver/Solver.hpp"
#include "dictionary/Parser.hpp"
#include "postprocessing/Points.hpp"
#include "functionObjects/FunctionObjects.hpp"
#include "writers/CaseOutput.hpp"
#include "writers/FiniteCheck.hpp"
#include "writers/PostWriters.hpp"
#include "writers/TimeName.hpp"

namespace {

const char* usage =
    "Usage: oFreq [-case DIR] [-threads N] [-help] [-version]\n"
    "\n"
    "Solves the frequency-domain equations of motion of the case in DIR (default: the current directory):\n"
    "reads system/controlDict, constant/bodies, constant/forces and constant/hydroData/*, and writes one folder\n"
    "per wave frequency (rad/s) with the responses listed in controlDict's outputs, plus\n"
    "postProcessing/<quantity>/<body>.dat. Time dependence exp(+i omega t). Exit status 0 on success, 1 on bad\n"
    "input or a singular system (nothing is written then).\n"
    "\n"
    "  -case DIR   the case directory\n"
    "  -threads N  solve the frequencies on N threads (default: the machine's cores); the results do not depend on N\n"
    "  -help       print this message\n"
    "  -version    print the version\n";

// Seconds since `start`, for OpenFOAM-style ExecutionTime lines.
double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const std::string& caseDir, unsigned threads) {
    using namespace ofreq;
    const auto start = std::chrono::steady_clock::now();
    std::cout << "oFreq " << OFREQ_VERSION << ": frequency-domain seakeeping solver\n"
              << "case: " << caseDir << "\n\n";
    // What a killed writer left is completed or removed before anything is read: an importer's unfinished write
    // would otherwise be read as a half-imported case.
    const WriteLog log = [](const std::string& line) { std::cout << line << '\n'; };
    recoverCase(caseDir, log);
    const CaseModel model = readCase(caseDir);
    for (const std::string& n : model.notes) std::cout << n << '\n';
    for (const std::string& w : model.warnings) std::cout << "warning: " << w << '\n';
    FunctionObjects functions(model);
    const std::vector<std::string>& names = functions.folderNames();
    const GlobalAssembler assembler(model);
    std::printf("ExecutionTime = %.3f s (case read)\n", since(start));
    std::cout << "global system: " << assembler.layout().size << " equations, derivative orders 0 to "
              << assembler.maxOrder() << "; solving on " << threads << (threads == 1 ? " thread" : " threads") << "\n\n";
    RunResults results;
    results.layout = assembler.layout();
    results.motion.reserve(model.control.frequencies.size());
    std::vector<Solution> solutions = solveFrequencies(model, assembler, threads);
    const SolverLimits limits;
    for (std::size_t f = 0; f < solutions.size(); ++f) {
        const double omega = model.control.frequencies[f];
        const Solution& s = solutions[f];
        std::printf(
            "omega = %-12.6g rad/s  solved %zu directions  rcond = %.3e  condition = %.3e  backward error = "
            "%.1e\n",
            omega, model.control.directions.size(), s.rcond, s.condition, s.backwardError);
        if (s.rcond < limits.warn)
            std::printf("warning: the equation of motion at omega = %.10g rad/s is ill-conditioned (rcond %.3e < 1e-8):"
                        " its motions may carry large round-off\n", omega, s.rcond);
        if (s.condition > limits.conditionWarn) {
            std::string dofs;
            for (const std::string& d : s.sensitiveDofs) dofs += " " + d;
            std::printf(
                "warning: the motions at omega = %.10g rad/s are sensitive to the coefficients (componentwise "
                "condition %.3e > 1e8), from the DOFs%s: a resonance with little damping?\n",
                omega, s.condition, dofs.c_str());
        }
        results.motion.push_back(std::move(solutions[f].x));
    }
    std::printf("ExecutionTime = %.3f s (all frequencies solved)\n", since(start));
    NaturalFrequencies natural;
    if (model.control.has("naturalFrequencies")) {
        natural = naturalFrequencies(assembler);
        std::printf("\nnatural frequencies (%zu modes, %d without restoring):\n", natural.modes.size(), natural.freeModes);
        for (const std::string& n : natural.notes) std::printf("%s\n", n.c_str());
        for (const NaturalMode& m : natural.modes)
            std::printf("  omega = %-12.6g rad/s  T = %-10.5g s  damping ratio %-10.4g %s (%.0f%% of the potential "
                        "energy)%s%s\n", m.frequency, 2 * std::acos(-1.0) / m.frequency, m.dampingRatio,
                        m.dominantDof.c_str(), 100 * m.energyShare, m.note.empty() ? "" : m.converged ? "  " : "  warning: ",
                        m.note.c_str());
    }
    std::fflush(stdout);
    functions.execute(assembler, results);
    std::vector<OutputTarget> targets = functions.targets();
    if (model.control.has("naturalFrequencies"))
        targets.push_back({"postProcessing/naturalFrequencies", {{"", [&] {
                               return naturalFrequenciesFile(model, results, natural);
                           }}}});
    if (model.control.has("naturalFrequencies"))
        for (std::size_t k = 0; k < natural.modes.size(); ++k) {
            const NaturalMode& m = natural.modes[k];
            const std::string mode = "natural mode " + std::to_string(k + 1);
            if (!std::isfinite(m.frequency)) notFinite("the frequency of " + mode, m.frequency, "");
            if (!std::isfinite(m.dampingRatio)) notFinite("the damping ratio of " + mode, m.dampingRatio, "");
            for (Eigen::Index i = 0; i < m.shape.size(); ++i)
                if (!std::isfinite(m.shape(i)))
                    notFinite("the shape of " + mode + ", " + results.layout.labels[static_cast<std::size_t>(i)],
                              m.shape(i), "");
        }
    writeOutputs(model.caseDir, targets, log);
    std::cout << "\nwrote " << names.size() << " frequency folders";
    for (std::size_t k = names.size(); k < targets.size(); ++k) std::cout << ", " << targets[k].path;
    std::printf("\nExecutionTime = %.3f s\nEnd\n", since(start));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string caseDir = ".";
    unsigned threads = ofreq::defaultThreads();
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        }
        if (a == "-version" || a == "--version") {
            std::cout << "oFreq " << OFREQ_VERSION << '\n';
            return 0;
        }
        if (a == "-case" && i + 1 < argc) {
            caseDir = argv[++i];
            continue;
        }
        if (a == "-threads" && i + 1 < argc) {
            const std::string v = argv[++i];
            unsigned n = 0;
            const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
            if (r.ec != std::errc() || r.ptr != v.data() + v.size() || n < 1 || n > 1024) {
                std::cerr << "oFreq: error: found -threads " << v << ", expected a whole number from 1 to 1024\n";
                return 1;
            }
            threads = n;
            continue;
        }
        std::cerr << "oFreq: error: "
                  << (a == "-case" ? "-case needs a directory" : a == "-threads" ? "-threads needs a number" : "unknown option " + a)
                  << " (oFreq -help lists the options)\n";
        return 1;
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(caseDir, ec)) {
        std::cerr << "oFreq: error: found no case directory " << caseDir << ", expected a directory holding system/ and constant/\n";
        return 1;
    }
    try {
        return run(caseDir, threads);
    } catch (const ofreq::InputError& e) {
        std::cerr << "oFreq: error: " << e.what() << '\n';
    } catch (const ofreq::SolveError& e) {
        std::cerr << "oFreq: error: " << e.what() << '\n';
    } catch (const std::bad_alloc&) {
        std::cerr << "oFreq: error: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "oFreq: error: " << e.what() << '\n';
    }
    return 1;
}
