#include "apps/oFreq/SolveLog.hpp"

#include <cstdio>
#include <iostream>

#include "solver/FrequencySweep.hpp"
#include "solver/Solver.hpp"

namespace ofreq {

namespace {

void logSolution(const CaseModel& model, double omega, const Solution& s, const SolverLimits& limits) {
    std::printf(
        "omega = %-12.6g rad/s  solved %zu directions  rcond = %.3e  condition = %.3e  backward error = "
        "%.1e\n",
        omega, model.control.directions.size(), s.rcond, s.condition, s.backwardError);
    for (const std::string& w : conditionWarnings(s, omega, limits)) std::printf("%s\n", w.c_str());
}

}  // namespace

RunResults solveAndLog(const CaseModel& model, const GlobalAssembler& assembler, unsigned threads) {
    std::cout << "global system: " << assembler.layout().size << " equations, derivative orders 0 to "
              << assembler.maxOrder() << "; solving on " << threads << (threads == 1 ? " thread" : " threads")
              << "\n\n";
    RunResults results;
    results.layout = assembler.layout();
    results.motion.reserve(model.control.frequencies.size());
    std::vector<Solution> solutions = solveFrequencies(model, assembler, threads);
    const SolverLimits limits;
    for (std::size_t f = 0; f < solutions.size(); ++f) {
        logSolution(model, model.control.frequencies[f], solutions[f], limits);
        results.motion.push_back(std::move(solutions[f].x));
    }
    return results;
}

}  // namespace ofreq
