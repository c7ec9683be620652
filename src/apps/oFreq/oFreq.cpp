// oFreq: solves the coupled linear frequency-domain equations of motion of all bodies of a case, at every wave
// frequency and direction, and writes what controlDict's outputs ask for (functionObjects/) in one transaction.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "apps/oFreq/CommandLine.hpp"
#include "apps/oFreq/SolveLog.hpp"
#include "functionObjects/FunctionObjects.hpp"

namespace {

// Seconds since `start`, for OpenFOAM-style ExecutionTime lines.
double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const ofreq::Options& options) {
    using namespace ofreq;
    const auto start = std::chrono::steady_clock::now();
    std::cout << "oFreq " << OFREQ_VERSION << ": frequency-domain seakeeping solver\n"
              << "case: " << options.caseDir << "\n\n";
    // What a killed writer left is completed or removed before anything is read: an importer's unfinished write
    // would otherwise be read as a half-imported case.
    const WriteLog log = [](const std::string& line) { std::cout << line << '\n'; };
    recoverCase(options.caseDir, log);
    const CaseModel model = readCase(options.caseDir);
    for (const std::string& n : model.notes) std::cout << n << '\n';
    for (const std::string& w : model.warnings) std::cout << "warning: " << w << '\n';
    FunctionObjects functions(model);  // their inputs read and checked before anything is solved
    const GlobalAssembler assembler(model);
    std::printf("ExecutionTime = %.3f s (case read)\n", since(start));
    const RunResults results = solveAndLog(model, assembler, options.threads);
    std::printf("ExecutionTime = %.3f s (all frequencies solved)\n", since(start));
    functions.execute(assembler, results);
    std::fflush(stdout);
    functions.write(log);
    std::printf("\nExecutionTime = %.3f s\nEnd\n", since(start));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int status = 0;
    const std::optional<ofreq::Options> options = ofreq::parseOptions(argc, argv, status);
    return options ? ofreq::reportErrors([&] { return run(*options); }) : status;
}
