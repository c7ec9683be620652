#include "writers/CaseOutput.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/FoamHeader.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {
namespace fs = std::filesystem;

namespace {

// The first bytes of a file (at most 512), or nothing when it is not a regular file.
std::string head(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return "";
    struct stat st {};
    std::string s(512, '\0');
    ssize_t n = -1;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) n = ::read(fd, s.data(), s.size());
    ::close(fd);
    s.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return s;
}

// Whether every entry of the folder is a file oFreq wrote: a .dat table ("# oFreq ...") when `tables`, or a
// dictionary with oFreq's header. An empty folder, a subfolder, a link or any other file means no.
bool writtenByOFreq(const fs::path& folder, bool tables, std::initializer_list<const char*> classes,
                    const std::string& location) {
    std::error_code ec;
    std::size_t files = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const std::string text = head(e.path());
        const bool table = tables && text.compare(0, 8, "# oFreq ") == 0;
        if (!table && !startsWithFoamFileHeader(text, classes, location)) return false;
        ++files;
    }
    return !ec && files > 0;
}

bool realFolder(const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::directory;
}

// A response quantity's name as oFreq writes it: motion, velocity, acceleration, derivative<N>.
bool quantityFolderName(const std::string& n) {
    if (n == "motion" || n == "velocity" || n == "acceleration") return true;
    return n.size() > 10 && n.rfind("derivative", 0) == 0 && n.find_first_not_of("0123456789", 10) == std::string::npos;
}

bool numberName(const std::string& n) {
    double v = 0;
    const auto r = std::from_chars(n.data(), n.data() + n.size(), v);
    return !n.empty() && r.ec == std::errc() && r.ptr == n.data() + n.size() && std::isfinite(v);
}

// The folders of postProcessing/points, statistics and spectra, each offered to `consider` with what oFreq writes
// there.
template <class Consider>
void considerGroups(const fs::path& caseDir, Consider consider) {
    std::error_code ec;
    for (const char* group : {"points", "statistics", "spectra"}) {
        const std::string g = std::string("postProcessing/") + group;
        if (!realFolder(caseDir / g)) continue;
        for (const fs::directory_entry& e : fs::directory_iterator(caseDir / g, ec)) {
            const std::string rel = g + "/" + e.path().filename().string();
            if (group == std::string("statistics"))
                consider(rel, true, {"responseStatistics", "seaStatePower"}, rel);
            else if (group == std::string("spectra") || quantityFolderName(e.path().filename().string()))
                consider(rel, true, {}, "");
        }
    }
}

}  // namespace

std::vector<std::string> staleOutputs(const fs::path& caseDir, const std::vector<OutputTarget>& targets) {
    std::set<std::string> written;
    for (const OutputTarget& t : targets) written.insert(t.path);
    std::vector<std::string> stale;
    auto consider = [&](const std::string& rel, bool tables, std::initializer_list<const char*> classes,
                        const std::string& location) {
        if (!written.count(rel) && realFolder(caseDir / rel) &&
            writtenByOFreq(caseDir / rel, tables, classes, location))
            stale.push_back(rel);
    };
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(caseDir, ec)) {
        const std::string n = e.path().filename().string();
        if (numberName(n)) consider(n, false, {"bodyResponse", "pointResponse", "bodyForces", "absorbedPower"}, n);
    }
    const fs::path post = caseDir / "postProcessing";
    if (!realFolder(post)) return stale;
    for (const fs::directory_entry& e : fs::directory_iterator(post, ec)) {
        const std::string n = e.path().filename().string();
        if (quantityFolderName(n) || n == "forces" || n == "power") consider("postProcessing/" + n, true, {}, "");
    }
    considerGroups(caseDir, consider);
    const std::string natural = "postProcessing/naturalFrequencies";
    std::error_code fec;
    if (!written.count(natural) && fs::symlink_status(caseDir / natural, fec).type() == fs::file_type::regular &&
        startsWithFoamFileHeader(head(caseDir / natural), {"naturalFrequencies"}, "postProcessing"))
        stale.push_back(natural);
    return stale;
}

void writeOutputs(const fs::path& caseDir, const std::vector<OutputTarget>& targets, const WriteLog& log) {
    const WriteLog say = log ? log : WriteLog([](const std::string&) {});
    try {
        std::vector<std::string> paths;
        for (const OutputTarget& t : targets) paths.push_back(t.path);
        checkInsideCase(caseDir, paths);
        CaseTransaction transaction(caseDir, say);
        const std::vector<std::string> stale = staleOutputs(caseDir, targets);
        for (const std::string& p : stale) say("removing " + p + ": written by an earlier oFreq run, not by this one");
        transaction.commit(targets, stale);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("writing the results failed: ") + e.what());
    }
}

OutputEstimate estimateOutput(const CaseModel& model, std::size_t points, std::uintmax_t blockSize) {
    // In doubles: 1e7 frequencies of many bodies overflow no count here, and the result is compared, not written.
    const double nF = static_cast<double>(model.control.frequencies.size());
    const double nD = static_cast<double>(model.control.directions.size());
    const double nQ = static_cast<double>(model.control.outputs.size());
    const double nP = static_cast<double>(points);
    const double number = model.control.writePrecision + 1;  // its digits and a point, fewer only for an exact 0
    const double block = static_cast<double>(std::max<std::uintmax_t>(blockSize, 1));
    auto onDisk = [block](double bytes) { return std::ceil(bytes / block) * block; };
    const double headerBytes = 300, tableLine = 4 * number + 9;  // omega, direction, dof, |X|, phase, re, im
    double dofs = 0, bodyBytes = 0, tableBytes = 0;
    for (const Body& b : model.bodies) {
        const double n = static_cast<double>(b.dofs.size());
        dofs += n;
        bodyBytes += 40 + nD * (n * (2 * number + 3) + 8);  // name, dofs and one row per direction
        tableBytes += onDisk(nF * nD * n * tableLine);
    }
    double files = nF * nQ + nQ * static_cast<double>(model.bodies.size());
    double bytes = nF * nQ * onDisk(headerBytes + bodyBytes) + nQ * tableBytes;
    if (points > 0) {  // x, y and z of each point, in each frequency folder and in a table per point
        files += nF * nQ + nQ * nP;
        bytes += nF * nQ * onDisk(headerBytes + nP * (60 + nD * (3 * (2 * number + 3) + 8))) +
                 nQ * nP * onDisk(nF * nD * 3 * tableLine);
    }
    files += nF + nQ + 2;  // the frequency folders, the tables' folders, postProcessing and the staging folder
    auto count = [](double x) {
        return x >= 1.8e19 ? std::numeric_limits<std::uintmax_t>::max() : static_cast<std::uintmax_t>(x);
    };
    return {count(files), count(bytes)};
}

namespace {

std::string sizeText(std::uintmax_t bytes) {
    const double b = static_cast<double>(bytes);
    return b >= 1e9 ? formatG(b / 1e9, 3) + " GB" : formatG(b / 1e6, 3) + " MB";
}

}  // namespace

void checkOutputFits(const CaseModel& model, std::size_t points) {
    struct statvfs fs {};
    if (::statvfs(model.caseDir.c_str(), &fs) != 0) return;  // nothing to compare with: the write will tell
    const OutputEstimate e = estimateOutput(model, points, fs.f_frsize);
    const std::uintmax_t freeBytes = static_cast<std::uintmax_t>(fs.f_bavail) * fs.f_frsize;
    const bool inodesKnown = fs.f_files > 0;  // some file systems (btrfs) have no inode limit and say 0
    const bool noRoom = e.bytes > freeBytes, noInodes = inodesKnown && e.files > fs.f_favail;
    if (!noRoom && !noInodes) return;
    throw std::runtime_error(
        "the run would write at least " + std::to_string(e.files) + " files and folders and " + sizeText(e.bytes) +
        " (the response files and tables of " + std::to_string(model.control.frequencies.size()) + " frequencies and " +
        std::to_string(model.control.directions.size()) + " directions), but the case's file system has " +
        (noRoom ? sizeText(freeBytes) + " free" : std::to_string(fs.f_favail) + " free files") +
        ": give fewer frequencies or directions in system/controlDict, or make room (nothing was solved)");
}

}  // namespace ofreq
