#pragma once
// Writes a run's outputs into the case, all or nothing, as one transaction (core/CaseTransaction.hpp): what the
// run writes replaces what was there, and the outputs of an earlier run that this run does not write are removed.
#include <string>
#include <vector>

#include "core/CaseTransaction.hpp"
#include "writers/ResponseWriter.hpp"

namespace ofreq {

// Writes every target (replacing what was there) and removes the earlier oFreq outputs the targets do not replace
// (staleOutputs), logging each. Throws std::runtime_error on a file-system failure, after restoring the case.
void writeOutputs(const std::filesystem::path& caseDir, const std::vector<OutputTarget>& targets,
                  const WriteLog& log = {});

// What an earlier oFreq run wrote and this one (writing `targets`) does not: frequency folders, and
// postProcessing folders and files of oFreq's own, recognised by the headers oFreq writes (every file of the folder
// must have one; anything else in it, and any folder oFreq did not write, is left alone). Relative to the case.
std::vector<std::string> staleOutputs(const std::filesystem::path& caseDir, const std::vector<OutputTarget>& targets);

// What a run writes at the least (docs/output.md, "Room for the output"): the response files and tables of `outputs`
// and of `points` points, each number with writePrecision digits, each file rounded up to whole blocks.
struct OutputEstimate {
    std::uintmax_t files = 0;  // files and folders: one inode each
    std::uintmax_t bytes = 0;  // on the disk
};
OutputEstimate estimateOutput(const CaseModel& model, std::size_t points, std::uintmax_t blockSize);

// Refuses (std::runtime_error), before anything is solved, a run whose estimate exceeds the free space or the free
// inodes of the case's file system, naming the estimate and what is free.
void checkOutputFits(const CaseModel& model, std::size_t points);

}  // namespace ofreq
