#include "core/CaseTransaction.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <set>
#include <stdexcept>

#include "core/RegularFile.hpp"
#include "core/Text.hpp"

namespace ofreq {
namespace fs = std::filesystem;

namespace {

constexpr const char* stagingPrefix = ".oFreq-staging-";
constexpr const char* legacyImportStagingPrefix = ".import-staging-";  // what importers before the journal left

[[noreturn]] void fail(const std::string& action, const std::string& shown, int e) {
    throw std::runtime_error("cannot " + action + " " + shown + ": " + std::strerror(e));
}

bool lexists(const fs::path& p) {
    struct stat st {};
    return ::lstat(p.c_str(), &st) == 0;
}

void makeDir(const fs::path& p, const std::string& shown) {
    if (::mkdir(p.c_str(), 0755) == 0) return;
    const int e = errno;
    struct stat st {};
    if (e == EEXIST && ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return;
    fail("create the folder", shown, e);
}

void writeNewFile(const fs::path& p, const std::string& text, const std::string& shown) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) fail("write", shown, errno);
    const char* d = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, d, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            ::close(fd);
            fail("write", shown, e);
        }
        d += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) fail("write", shown, errno);
}

// What makes a rename or a journal durable against a power cut, not only a kill: fsync of a file or folder, or, with
// `fileSystem`, syncfs of the file system that holds it (the staged files all at once, instead of one fsync each).
void flushPath(const fs::path& p, const std::string& shown, bool fileSystem = false) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);  // reads nothing: the case folder may be a link
    if (fd < 0) fail("flush", shown, errno);
    const int r = fileSystem ? ::syncfs(fd) : ::fsync(fd);
    const int e = errno;
    ::close(fd);
    if (r != 0 && e != EINVAL) fail("flush", shown, e);  // EINVAL: a file system without fsync (a pipe-like mount)
}

void movePath(const fs::path& from, const fs::path& to, const std::string& shownFrom, const std::string& shownTo) {
    if (::rename(from.c_str(), to.c_str()) != 0) {
        const int e = errno;
        throw std::runtime_error("cannot move " + shownFrom + " to " + shownTo + ": " + std::strerror(e));
    }
}

void removeTree(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);  // never follows a link: a link in the staging folder is removed, not its target
}

// A path a journal may name: relative, inside the case, one line.
bool safeRelativePath(const std::string& p) {
    if (p.empty() || p.size() > 4096 || p.front() == '/') return false;
    for (char c : p)
        if (c == '\0' || c == '\n' || c == '\r') return false;
    std::size_t at = 0;
    while (at <= p.size()) {
        const std::size_t end = std::min(p.find('/', at), p.size());
        const std::string part = p.substr(at, end - at);
        if (part.empty() || part == "." || part == "..") return false;
        at = end + 1;
    }
    return true;
}

// The process id in a staging folder's name, 0 when the name is not one.
pid_t stagingPid(const std::string& name) {
    std::string_view digits;
    if (name.rfind(stagingPrefix, 0) == 0)
        digits = std::string_view(name).substr(std::strlen(stagingPrefix));
    else if (name.rfind(legacyImportStagingPrefix, 0) == 0)
        digits = std::string_view(name).substr(std::strlen(legacyImportStagingPrefix));
    long v = 0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size() || v <= 0) return 0;
    return static_cast<pid_t>(v);
}

// The commit of one write, as the journal lists it.
struct Journal {
    pid_t pid = 0;
    std::string staging;  // the staging folder's name, in the case
    int stagingLine = 0;  // where the journal names it (for messages)
    enum class Kind { makeDir, place, remove };
    struct Step {
        Kind kind;
        std::size_t index;  // place: the staged entry <staging>/<index>; remove: its place in <staging>/.old
        std::string path;   // relative to the case
        int line = 0;       // in the journal (for messages)
    };
    std::vector<Step> steps;
};

std::string journalText(const Journal& j) {
    std::string s = "oFreq journal 1\nprocess " + std::to_string(j.pid) + "\nstaging " + j.staging + "\n";
    for (const Journal::Step& st : j.steps) {
        if (st.kind == Journal::Kind::makeDir)
            s += "mkdir " + st.path + "\n";
        else
            s += std::string(st.kind == Journal::Kind::place ? "place " : "remove ") + std::to_string(st.index) + " " +
                 st.path + "\n";
    }
    return s + "end\n";
}

// The one message for a journal that recovery refuses: its line and why; nothing has been touched.
std::runtime_error damagedJournal(int line, const std::string& why) {
    return std::runtime_error(std::string("the case holds a damaged journal ") + caseJournalName + " (line " +
                              std::to_string(line) + ": " + why + "): check the case and remove the journal and the " +
                              stagingPrefix + "* folders by hand");
}

// One line of a journal being parsed, split at its first space: `word rest`.
struct JournalLine {
    int number;
    std::string text, word, rest;
    std::runtime_error damaged(const std::string& why) const { return damagedJournal(number, why); }
    std::size_t count(const std::string& s) const {
        std::size_t v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
            throw damaged("found " + quoteInput(text));
        return v;
    }
    std::string casePath(const std::string& path) const {
        if (!safeRelativePath(path))
            throw damaged("found the path " + quoteInput(path) + ", expected one inside the case");
        return path;
    }
};

void journalProcess(const JournalLine& l, Journal& j) {
    j.pid = static_cast<pid_t>(l.count(l.rest));
}

void journalStaging(const JournalLine& l, Journal& j) {
    if (stagingPid(l.rest) == 0 || l.rest.rfind(stagingPrefix, 0) != 0)
        throw l.damaged("found the staging folder " + quoteInput(l.rest) + ", expected " + stagingPrefix + "<pid>");
    j.staging = l.rest;
    j.stagingLine = l.number;
}

void journalMakeDir(const JournalLine& l, Journal& j) {
    j.steps.push_back({Journal::Kind::makeDir, 0, l.casePath(l.rest), l.number});
}

// `place K path` / `remove K path`: K is the staged entry (or the place in .old) of the case path.
void journalMove(const JournalLine& l, Journal& j) {
    const std::size_t sp = l.rest.find(' ');
    const std::size_t k = l.count(l.rest.substr(0, sp));
    const std::string path = l.casePath(sp == std::string::npos ? "" : l.rest.substr(sp + 1));
    j.steps.push_back({l.word == "place" ? Journal::Kind::place : Journal::Kind::remove, k, path, l.number});
}

// The journal's lines by their first word: the inverse of journalText.
using JournalLineReader = void (*)(const JournalLine&, Journal&);
constexpr std::pair<std::string_view, JournalLineReader> journalLineReaders[] = {
    {"process", journalProcess}, {"staging", journalStaging}, {"mkdir", journalMakeDir},
    {"place", journalMove},      {"remove", journalMove},
};

Journal parseJournal(const std::string& text) {
    Journal j;
    std::size_t at = 0;
    int line = 0;
    bool ended = false;
    while (at < text.size()) {
        const std::size_t end = text.find('\n', at);
        if (end == std::string::npos) throw damagedJournal(line, "the last line is incomplete");
        JournalLine l{++line, text.substr(at, end - at), {}, {}};
        at = end + 1;
        if (ended) throw l.damaged("found " + quoteInput(l.text) + " after end");
        const std::size_t sp = l.text.find(' ');
        l.word = l.text.substr(0, sp);
        l.rest = sp == std::string::npos ? "" : l.text.substr(sp + 1);
        const auto reader = std::find_if(std::begin(journalLineReaders), std::end(journalLineReaders),
                                         [&](const auto& r) { return r.first == l.word; });
        if (line == 1) {
            if (l.text != "oFreq journal 1")
                throw l.damaged("found " + quoteInput(l.text) + ", expected oFreq journal 1");
        } else if (reader != std::end(journalLineReaders)) {
            reader->second(l, j);
        } else if (l.text == "end") {
            ended = true;
        } else {
            throw l.damaged("found " + quoteInput(l.text));
        }
    }
    if (!ended || j.staging.empty())
        throw damagedJournal(line, "it has no end line");  // written whole and renamed: never torn
    return j;
}

fs::path asidePath(const fs::path& staging, const Journal::Step& st) {
    return staging / ".old" / ((st.kind == Journal::Kind::remove ? "r" : "") + std::to_string(st.index));
}

// Why the journal's staging folder cannot be used, empty when it can: it must be a real folder directly in the case
// (lstat: never a link, even one that leads inside the case), named for the journal's process, and its .old (where
// replaced outputs are moved aside) a real folder or absent. Checked before recovery and again before every step.
std::string stagingProblem(const fs::path& caseDir, const Journal& j) {
    if (j.staging != stagingPrefix + std::to_string(j.pid))
        return "found the staging folder " + quoteInput(j.staging) + " for process " + std::to_string(j.pid) +
               ", expected " + stagingPrefix + std::to_string(j.pid);
    struct stat st {};
    if (::lstat((caseDir / j.staging).c_str(), &st) != 0) return "";  // gone: the caller removes the journal
    if (!S_ISDIR(st.st_mode))
        return "the staging folder " + j.staging + " is " + (S_ISLNK(st.st_mode) ? "a symbolic link" : "not a folder");
    if (::lstat((caseDir / j.staging / ".old").c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
        return j.staging + "/.old is " + (S_ISLNK(st.st_mode) ? "a symbolic link" : "not a folder");
    return "";
}

// What a step of a commit checks at the moment it runs (not once before the commit: an earlier step, or a process
// meanwhile, may have put a link in place): its staging folder, and every existing folder on the way to its path
// (lstat of each, checkInsideCase). `recovering`: a refusal is the journal's damage, naming the step's line.
void checkStep(const fs::path& caseDir, const Journal& j, const Journal::Step& st, bool recovering) {
    const std::string problem = stagingProblem(caseDir, j);
    if (!problem.empty()) {
        if (recovering) throw damagedJournal(j.stagingLine, problem);
        throw std::runtime_error(problem);
    }
    try {
        checkInsideCase(caseDir, {st.path});
    } catch (const std::runtime_error& e) {
        if (recovering) throw damagedJournal(st.line, e.what());
        throw;
    }
}

// Redoes every step that is not done yet. Each step is decided by what is on the disk: a staged entry that still
// exists has not been placed; a removed path that still exists has not been moved aside.
void rollForward(const fs::path& caseDir, const Journal& j, bool recovering) {
    const fs::path staging = caseDir / j.staging;
    for (const Journal::Step& st : j.steps) {
        checkStep(caseDir, j, st, recovering);
        const fs::path target = caseDir / st.path;
        if (st.kind == Journal::Kind::makeDir) {
            makeDir(target, st.path);
            continue;
        }
        const fs::path from = staging / std::to_string(st.index);
        if (st.kind == Journal::Kind::place && !lexists(from)) continue;
        if (lexists(target)) {
            const fs::path aside = asidePath(staging, st);
            makeDir(staging / ".old", j.staging + "/.old");
            if (lexists(aside)) removeTree(aside);
            movePath(target, aside, st.path, j.staging + "/.old");
        }
        if (st.kind == Journal::Kind::place)
            movePath(from, target, j.staging + "/" + std::to_string(st.index), st.path);
    }
}

// Undoes the steps done so far, in reverse (only in the process that failed; a later run always rolls forward).
void rollBack(const fs::path& caseDir, const Journal& j) {
    const fs::path staging = caseDir / j.staging;
    // An undo never moves anything through a link out of the case either: each step that has something to undo is
    // checked when it is undone (a step not done, such as the one refused, has nothing to undo).
    for (auto it = j.steps.rbegin(); it != j.steps.rend(); ++it) {
        const fs::path target = caseDir / it->path;
        if (it->kind == Journal::Kind::makeDir) {
            try {
                checkStep(caseDir, j, *it, false);
            } catch (const std::runtime_error&) {
                continue;  // left: removing it would go through the link
            }
            ::rmdir(target.c_str());  // only if empty: a folder that held something before is not ours
            continue;
        }
        const fs::path aside = asidePath(staging, *it);
        if (it->kind == Journal::Kind::place) {
            const fs::path staged = staging / std::to_string(it->index);
            if (!lexists(staged) && lexists(target)) {
                checkStep(caseDir, j, *it, false);
                movePath(target, staged, it->path, j.staging);
            }
        }
        if (lexists(aside)) {
            checkStep(caseDir, j, *it, false);
            movePath(aside, target, j.staging + "/.old", it->path);
        }
    }
}

// After the last step: the renames made durable, the journal removed (the write is complete), then the staging
// folder with the replaced outputs removed (a kill here leaves only a staging folder, which the next run removes).
void finish(const fs::path& caseDir, const Journal& j) {
    std::set<fs::path> parents{caseDir};
    for (const Journal::Step& st : j.steps) parents.insert((caseDir / st.path).parent_path());
    for (const fs::path& p : parents) flushPath(p, p == caseDir ? "the case" : fs::relative(p, caseDir).string());
    if (::unlink((caseDir / caseJournalName).c_str()) != 0) fail("remove", caseJournalName, errno);
    flushPath(caseDir, "the case");
    removeTree(caseDir / j.staging);
}

// Before any step of a recovery runs: no staged entry is, or holds, a link or anything but files and folders (a
// writer stages nothing else, so such an entry was planted, and placing it would let a later step write through it
// out of the case), and no step's path goes through a link out of the case as the case is now.
void checkRecoverable(const fs::path& caseDir, const Journal& j) {
    for (const Journal::Step& st : j.steps) {
        if (st.kind == Journal::Kind::place) {
            const std::string shown = j.staging + "/" + std::to_string(st.index);
            const fs::path entry = caseDir / shown;
            std::error_code ec;
            const fs::file_status s = fs::symlink_status(entry, ec);
            auto refuse = [&](const fs::path& p, const fs::file_status& f) {
                const std::string name = p == entry ? shown : shown + "/" + p.lexically_relative(entry).string();
                throw damagedJournal(st.line, "the staged entry " + quoteInput(name) + " is " +
                                                  (fs::is_symlink(f) ? "a symbolic link" : "not a file or a folder"));
            };
            if (!fs::exists(s)) continue;  // placed already
            if (!fs::is_regular_file(s) && !fs::is_directory(s)) refuse(entry, s);
            if (fs::is_directory(s))
                for (fs::recursive_directory_iterator it(entry, ec), end; !ec && it != end; it.increment(ec)) {
                    const fs::file_status f = it->symlink_status(ec);  // the iterator never follows a link
                    if (!fs::is_regular_file(f) && !fs::is_directory(f)) refuse(it->path(), f);
                }
            if (ec) throw damagedJournal(st.line, "cannot read the staged entry " + shown + ": " + ec.message());
        }
        try {
            checkInsideCase(caseDir, {st.path});
        } catch (const std::runtime_error& e) {
            throw damagedJournal(st.line, e.what());
        }
    }
}

// Under the lock: completes a pending journal, then removes every staging folder left by a dead writer.
void recoverLocked(const fs::path& caseDir, const WriteLog& log) {
    const fs::path journalPath = caseDir / caseJournalName;
    if (lexists(journalPath)) {
        const Journal j = parseJournal(readRegularFile(journalPath, caseJournalName, {}, std::uintmax_t{64} << 20));
        const std::string problem = stagingProblem(caseDir, j);
        if (!problem.empty()) throw damagedJournal(j.stagingLine, problem);
        if (lexists(caseDir / j.staging)) {
            checkRecoverable(caseDir, j);
            rollForward(caseDir, j, true);
            finish(caseDir, j);
            log("recovered the case: completed the write of process " + std::to_string(j.pid) +
                ", which ended before it had finished (" + caseJournalName + ", " + std::to_string(j.steps.size()) +
                " steps)");
        } else {
            if (::unlink(journalPath.c_str()) != 0) fail("remove", caseJournalName, errno);
            log(std::string("recovered the case: removed the journal ") + caseJournalName + " of process " +
                std::to_string(j.pid) + ", whose staging folder " + j.staging + " is gone");
        }
    }
    std::vector<std::string> leftover;  // listed first: the folder is not changed while it is read
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(caseDir, ec))
        if (stagingPid(e.path().filename().string()) != 0) leftover.push_back(e.path().filename().string());
    for (const std::string& name : leftover) {
        const pid_t pid = stagingPid(name);
        std::error_code rec;
        fs::remove_all(caseDir / name, rec);
        if (rec) throw std::runtime_error("cannot remove the leftover staging folder " + name + ": " + rec.message());
        log("recovered the case: removed " + name + ", left by process " + std::to_string(pid) +
            ", which ended before it committed its write");
    }
}

// SIGINT and SIGTERM during a write: the handler only notes the signal (async-signal-safe); the write checks it
// between staged files, removes its staging folder (the case is as it was) and then dies of the signal. After the
// commit point the steps are finished first (a few renames), so the case is the new output when it dies.
volatile std::sig_atomic_t pendingSignal = 0;
extern "C" void noteSignal(int sig) {
    pendingSignal = sig;
}

struct StopSignals {
    struct sigaction oldInt {};
    struct sigaction oldTerm {};
    bool intSet = false, termSet = false;
    StopSignals() {
        pendingSignal = 0;
        struct sigaction sa {};
        sa.sa_handler = noteSignal;
        sa.sa_flags = SA_RESTART;
        sigemptyset(&sa.sa_mask);
        // A signal the process ignores (SIGINT of a background job) stays ignored.
        struct sigaction now {};
        if (::sigaction(SIGINT, nullptr, &now) == 0 && now.sa_handler != SIG_IGN)
            intSet = ::sigaction(SIGINT, &sa, &oldInt) == 0;
        if (::sigaction(SIGTERM, nullptr, &now) == 0 && now.sa_handler != SIG_IGN)
            termSet = ::sigaction(SIGTERM, &sa, &oldTerm) == 0;
    }
    ~StopSignals() {
        if (intSet) ::sigaction(SIGINT, &oldInt, nullptr);
        if (termSet) ::sigaction(SIGTERM, &oldTerm, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;
};

SignalCleanup signalCleanup = nullptr;
void* signalCleanupContext = nullptr;

// Ends the process by the signal it was sent (its exit status 128 + the signal, as a shell shows it), after the
// writer's cleanup when the case is as it was, and with the log flushed (a log redirected to a file is buffered).
[[noreturn]] void dieOfSignal(int sig, const WriteLog& log, const std::string& state, bool caseUnchanged) {
    log(std::string("stopped by signal ") + std::to_string(sig) + " (" + ::strsignal(sig) +
        ") while writing: " + state);
    if (caseUnchanged && signalCleanup) signalCleanup(signalCleanupContext);
    std::cout.flush();
    std::fflush(nullptr);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    ::_exit(128 + sig);
}

struct Interrupted : std::runtime_error {
    Interrupted() : std::runtime_error("interrupted") {}
};

bool hasDebris(const fs::path& caseDir) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(caseDir, ec)) {
        const std::string name = e.path().filename().string();
        if (name == caseJournalName || stagingPid(name) != 0) return true;
    }
    return false;
}

}  // namespace

CaseTransaction::CaseTransaction(fs::path caseDir, WriteLog log)
    : caseDir_(std::move(caseDir)), log_(std::move(log)), lock_(caseDir_) {
    if (!log_) log_ = [](const std::string&) {};
    recoverLocked(caseDir_, log_);
}

namespace {

// Every target written in full into the staging folder, as <staging>/<k> (a file, or a folder of files).
void stageTargets(const fs::path& staging, const std::vector<OutputTarget>& targets) {
    for (std::size_t k = 0; k < targets.size(); ++k) {
        const OutputTarget& t = targets[k];
        const fs::path fresh = staging / std::to_string(k);
        if (t.files.size() == 1 && t.files[0].name.empty()) {
            writeNewFile(fresh, t.files[0].text(), t.path);
            if (pendingSignal != 0) throw Interrupted();
            continue;
        }
        makeDir(fresh, t.path);
        for (const OutputFile& f : t.files) {
            const std::string shown = t.path + "/" + f.name;
            for (std::size_t at = f.name.find('/'); at != std::string::npos; at = f.name.find('/', at + 1))
                makeDir(fresh / f.name.substr(0, at), t.path + "/" + f.name.substr(0, at));
            writeNewFile(fresh / f.name, f.text(), shown);
            if (pendingSignal != 0) throw Interrupted();
        }
    }
}

// The journal's steps: the folders of the case the targets need, then each place and each removal.
void planSteps(const fs::path& caseDir, Journal& j, const std::vector<OutputTarget>& targets,
               const std::vector<std::string>& removals) {
    std::set<std::string> planned;  // the folders of the case the targets need, made in the commit
    for (const OutputTarget& t : targets)
        for (std::size_t at = t.path.find('/'); at != std::string::npos; at = t.path.find('/', at + 1)) {
            const std::string parent = t.path.substr(0, at);
            if (!planned.count(parent) && !lexists(caseDir / parent)) {
                planned.insert(parent);
                j.steps.push_back({Journal::Kind::makeDir, 0, parent});
            }
        }
    for (std::size_t k = 0; k < targets.size(); ++k) j.steps.push_back({Journal::Kind::place, k, targets[k].path});
    for (std::size_t k = 0; k < removals.size(); ++k) j.steps.push_back({Journal::Kind::remove, k, removals[k]});
    for (const Journal::Step& st : j.steps)
        if (!safeRelativePath(st.path))
            throw std::runtime_error("found the output path " + quoteInput(st.path) +
                                     ", expected a path inside the case");
}

// Up to the commit point: a failure (or a signal) removes the staging folder and leaves the case as it was.
void stageAndJournal(const fs::path& caseDir, Journal& j, const std::vector<OutputTarget>& targets,
                     const std::vector<std::string>& removals, const WriteLog& log) {
    const fs::path staging = caseDir / j.staging;
    try {
        makeDir(staging, j.staging);
        stageTargets(staging, targets);
        makeDir(staging / ".old", j.staging + "/.old");
        planSteps(caseDir, j, targets, removals);
        flushPath(staging, j.staging, true);
        if (pendingSignal != 0) throw Interrupted();
        writeNewFile(staging / "journal", journalText(j), j.staging + "/journal");
        flushPath(staging / "journal", j.staging + "/journal");
        // The commit point: from here the write is decided.
        movePath(staging / "journal", caseDir / caseJournalName, j.staging + "/journal", caseJournalName);
    } catch (const std::exception& e) {
        removeTree(staging);
        if (pendingSignal != 0)
            dieOfSignal(pendingSignal, log, "removed the staging folder, the case is as it was", true);
        throw std::runtime_error(std::string(e.what()) + " (the case is as it was)");
    }
}

// After the commit point: every step done, or every step undone and the journal removed.
void rollForwardOrBack(const fs::path& caseDir, const Journal& j) {
    try {
        flushPath(caseDir, "the case");
        rollForward(caseDir, j, false);
    } catch (const std::exception& e) {
        try {
            rollBack(caseDir, j);
            if (::unlink((caseDir / caseJournalName).c_str()) != 0) fail("remove", caseJournalName, errno);
        } catch (const std::exception& undo) {
            throw std::runtime_error(std::string(e.what()) + "; undoing the write failed too (" + undo.what() +
                                     "): the next oFreq run on the case completes it");
        }
        removeTree(caseDir / j.staging);
        throw std::runtime_error(std::string(e.what()) + " (the case is as it was)");
    }
}

}  // namespace

void CaseTransaction::commit(const std::vector<OutputTarget>& targets, const std::vector<std::string>& removals) {
    Journal j;
    j.pid = ::getpid();
    j.staging = stagingPrefix + std::to_string(j.pid);
    const StopSignals stopSignals;
    stageAndJournal(caseDir_, j, targets, removals, log_);
    rollForwardOrBack(caseDir_, j);
    // Every step is done: a failure from here on leaves a complete case (and at most a staging folder).
    try {
        finish(caseDir_, j);
    } catch (const std::exception& e) {
        log_(std::string("warning: the write is complete, but ") + e.what() + ": the next run tidies the case");
    }
    if (pendingSignal != 0) dieOfSignal(pendingSignal, log_, "the write had been committed and is complete", false);
}

void setSignalCleanup(SignalCleanup cleanup, void* context) {
    signalCleanup = cleanup;
    signalCleanupContext = context;
}

void checkInsideCase(const fs::path& caseDir, const std::vector<std::string>& paths) {
    std::error_code ec;
    const fs::path root = fs::canonical(caseDir, ec);
    if (ec) fail("find the case", caseDir.string(), ec.value());
    std::set<std::string> checked;
    for (const std::string& p : paths) {
        for (std::size_t at = p.find('/');; at = p.find('/', at + 1)) {
            const std::string prefix = p.substr(0, at);
            if (checked.insert(prefix).second) {
                const fs::path full = caseDir / prefix;
                struct stat st {};
                if (::lstat(full.c_str(), &st) != 0) break;  // nothing below a missing folder exists either
                const fs::path to = S_ISLNK(st.st_mode) ? linkDestination(full, ec) : root;
                if (ec || !isInside(root, to)) {
                    std::error_code lec;
                    throw std::runtime_error(prefix + " in the case is a symbolic link to " +
                                             quoteInput(fs::read_symlink(full, lec).string()) +
                                             ", outside the case: oFreq does not write through it (remove the link)");
                }
            }
            if (at == std::string::npos) break;
        }
    }
}

void recoverCase(const fs::path& caseDir, const WriteLog& log) {
    // Found now, not when the results are written after the solve: a case its user cannot write (a read-only file
    // system, a folder without write permission). A missing case is left to the reader's own message.
    const int writable = ::access(caseDir.c_str(), W_OK) == 0 ? 0 : errno;
    if (writable != 0 && writable != ENOENT && writable != ENOTDIR)
        throw std::runtime_error(std::string("cannot write the case (oFreq writes its results into it): ") +
                                 std::strerror(writable));
    if (!hasDebris(caseDir)) {
        const CaseWriteState s = caseWriteState(caseDir);
        if (s.writer != 0) throw std::runtime_error(caseBusyMessage(s.writer));
        return;
    }
    CaseLock lock(caseDir);
    recoverLocked(caseDir, log);
}

std::string unreadableCaseReason(const fs::path& caseDir) {
    const CaseWriteState s = caseWriteState(caseDir);
    if (s.writer != 0) return caseBusyMessage(s.writer);
    if (lexists(caseDir / caseJournalName))
        return std::string("the case holds an unfinished write (") + caseJournalName +
               ", left by a run that ended before it had finished): the next oFreq run on the case completes it";
    return "";
}

}  // namespace ofreq
