#pragma once
// The function objects of a run, selected from controlDict's outputs by the table in FunctionObjects.cpp, in the
// table's order (the order of their reads, executes and postProcessing targets).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "functionObjects/FunctionObject.hpp"

namespace ofreq {

class FunctionObjects {
public:
    // Selects and reads the function objects of the case's outputs (InputError for a name that is neither a
    // response quantity nor in the table, at its line of controlDict), then refuses, before anything is solved, a
    // run too big for the disk or whose output folders are links out of the case.
    explicit FunctionObjects(const CaseModel& model);
    // The function objects hold pointers to what they share and the files' text functions to them: not copied.
    FunctionObjects(const FunctionObjects&) = delete;
    FunctionObjects& operator=(const FunctionObjects&) = delete;

    // Executes each on the solved run (`results` must outlive write).
    void execute(const GlobalAssembler& assembler, const RunResults& results);

    // Writes every output into the case in one transaction (writers/CaseOutput.hpp), logging to `log`, and prints
    // what was written.
    void write(const WriteLog& log) const;

    // The targets of every output: the frequency folders first (one per frequency), then the postProcessing ones
    // (after execute; std::logic_error before).
    std::vector<OutputTarget> targets() const;

private:
    const CaseModel& model_;
    std::vector<std::unique_ptr<FunctionObject>> functions_;
    SharedResults shared_;
    std::optional<SolvedRun> run_;  // what the function objects executed on, until they are written
    std::vector<std::string> folderNames_;
};

}  // namespace ofreq
