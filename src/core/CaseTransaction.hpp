#pragma once
// Writing into a case as one transaction that a kill -9 cannot leave half done (docs/output.md, "Transactions").
//
// Under the case's lock (CaseLock.hpp), every new file is written into a staging folder in the case
// (.oFreq-staging-<pid>) and flushed to the disk. Then a journal (.oFreq-journal) listing every step of the commit
// is written, flushed and renamed into place: from that instant the write is decided, and a run that dies after it
// is completed (rolled forward) by the next writer of the case. The steps are renames inside the case, each of
// which can be redone from what is on the disk; the journal is removed after the last, and then the staging folder
// with the replaced outputs. A staging folder without a journal is a write that never committed: the next writer
// removes it (the case is as it was).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/CaseLock.hpp"

namespace ofreq {

inline constexpr const char* caseJournalName = ".oFreq-journal";

using WriteLog = std::function<void(const std::string&)>;

// One file of a write, its text made when it is written (so that a large run is never held as text).
struct OutputFile {
    std::string name;  // relative to its target folder (may contain '/')
    std::function<std::string()> text;
};

// A path of the case that a write replaces as a whole: a folder ("0.5", "postProcessing/motion") with files,
// or, with one file whose name is empty, a file ("postProcessing/naturalFrequencies", "constant/bodies").
struct OutputTarget {
    std::string path;  // relative to the case
    std::vector<OutputFile> files;
};

// What the process must undo when a signal ends it during a write that left the case as it was (an importer
// removes the case folder it created). At most one; set and cleared by the writer that needs it; runs in normal
// context (the signal is acted on after the write step it interrupted), then the process dies of the signal.
using SignalCleanup = void (*)(void* context);
void setSignalCleanup(SignalCleanup cleanup, void* context);

// A write of the case: takes its lock (or refuses, "the case is being written by process N") and recovers what a
// dead writer left (logged); commit() then writes.
class CaseTransaction {
public:
    CaseTransaction(std::filesystem::path caseDir, WriteLog log);

    // Replaces every target and removes every path of `removals` (relative to the case), all or nothing. Throws
    // std::runtime_error naming the reason (the system's: "No space left on device") after restoring the case.
    void commit(const std::vector<OutputTarget>& targets, const std::vector<std::string>& removals);

private:
    std::filesystem::path caseDir_;
    WriteLog log_;
    CaseLock lock_;
};

// Refuses (std::runtime_error) to write through a symbolic link that leads out of the case: every existing folder
// or file on the way to each path (relative to the case) is either no link or a link that resolves inside the case.
// The case folder itself may be a link. Writers call it before they take the lock, so that a refusal writes nothing.
void checkInsideCase(const std::filesystem::path& caseDir, const std::vector<std::string>& paths);

// Recovers what a dead writer left in the case (a pending journal, a staging folder), logged; touches nothing
// (and takes no lock) when there is nothing to recover. Throws when a live process is writing the case.
void recoverCase(const std::filesystem::path& caseDir, const WriteLog& log);

// For read-only tools: empty when the case can be read, else why not ("the case is being written by process N",
// "the case holds an unfinished write ...").
std::string unreadableCaseReason(const std::filesystem::path& caseDir);

}  // namespace ofreq
