#include "solver/FrequencySweep.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace ofreq {

unsigned defaultThreads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<Solution> solveFrequencies(const CaseModel& model, const GlobalAssembler& assembler, unsigned threads) {
    const std::vector<double>& omegas = model.control.frequencies;
    std::vector<Solution> solutions(omegas.size());
    std::vector<std::exception_ptr> failures(omegas.size());
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> firstFailure{omegas.size()};
    auto work = [&] {
        FrequencySystem ws = assembler.workspace();
        for (;;) {
            const std::size_t f = next++;
            // Frequencies after a failed one need not be solved: the run stops at the first failure.
            if (f >= omegas.size() || f > firstFailure.load()) return;
            try {
                assembler.assemble(omegas[f], ws);
                solutions[f] =
                    solveEquationOfMotion(ws.total, ws.termMagnitude, ws.active, assembler.layout().labels, omegas[f]);
            } catch (...) {
                failures[f] = std::current_exception();
                std::size_t seen = firstFailure.load();
                while (f < seen && !firstFailure.compare_exchange_weak(seen, f)) {
                }
            }
        }
    };
    const unsigned n = static_cast<unsigned>(std::min<std::size_t>(std::max(1u, threads), omegas.size()));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : failures)
        if (e) std::rethrow_exception(e);
    return solutions;
}

}  // namespace ofreq
