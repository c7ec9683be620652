#include "core/RegularFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iterator>

#include "core/Text.hpp"

namespace ofreq {

namespace {

// Closes the descriptor on every path out of readRegularFile.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

std::string kindOf(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "a special file";
}

}  // namespace

std::string readRegularFile(const std::filesystem::path& path, const std::string& displayName,
                            const SourceLocation& where, std::uintmax_t maxBytes) {
    const std::string name = quoteInput(displayName);
    // O_NONBLOCK: opening a FIFO with no writer must not wait; it is refused below by fstat.
    const Descriptor d{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    if (d.fd < 0) {
        const int err = errno;
        if (err == ENOENT || err == ENOTDIR) throw InputError(where, "cannot find the file " + name);
        throw InputError(where, "cannot open the file " + name + ": " + std::strerror(err));
    }
    struct stat st {};
    if (::fstat(d.fd, &st) != 0) throw InputError(where, "cannot read the file " + name + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(where, "found a directory, expected the file " + name);
    if (!S_ISREG(st.st_mode))
        throw InputError(where, name + " is not a regular file (found " + kindOf(st.st_mode) + ")");
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > maxBytes)
        throw InputError(where, "the file " + name + " is larger than the " + std::to_string(maxBytes >> 20) +
                                    " MB limit (" + std::to_string(size) + " bytes)");
    std::string content(static_cast<std::size_t>(size), '\0');
    std::size_t got = 0;
    while (got < content.size()) {
        const ssize_t r = ::read(d.fd, content.data() + got, content.size() - got);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) throw InputError(where, "cannot read the file " + name + ": " + std::strerror(errno));
        if (r == 0) break;  // the file shrank while read: take what is there
        got += static_cast<std::size_t>(r);
    }
    content.resize(got);
    return content;
}

bool isInside(const std::filesystem::path& root, const std::filesystem::path& p) {
    auto r = root.begin(), q = p.begin();
    for (; r != root.end(); ++r, ++q) {
        if (r->empty() && std::next(r) == root.end()) return true;  // root written with a trailing '/'
        if (q == p.end() || *r != *q) return false;
    }
    return true;
}

std::filesystem::path linkDestination(std::filesystem::path p, std::error_code& ec) {
    namespace fs = std::filesystem;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return fs::weakly_canonical(p, ec);
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) return p;
        p = to.is_absolute() ? to : fs::weakly_canonical(p.parent_path(), ec) / to;
    }
    ec = std::make_error_code(std::errc::too_many_symbolic_link_levels);
    return p;
}

std::filesystem::path caseRootOf(const std::filesystem::path& caseDir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path root = fs::weakly_canonical(fs::absolute(caseDir, ec), ec);
    if (ec) root = fs::absolute(caseDir, ec).lexically_normal();
    return root;
}

void checkInsideCaseFile(const std::filesystem::path& caseRoot, const std::filesystem::path& caseDir,
                         const std::string& relativePath, const SourceLocation& where) {
    namespace fs = std::filesystem;
    const std::string advice =
        ", outside the case: oFreq reads only files inside the case (copy the file into the case)";
    std::error_code ec;
    // The first link on the way that leads out is what the user must replace: name it and where it points.
    fs::path p = caseDir;
    fs::path shown;
    for (const fs::path& part : fs::path(relativePath).lexically_normal()) {
        p /= part;
        shown /= part;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) continue;
        const fs::path resolved = linkDestination(fs::absolute(p, ec), ec);
        if (!ec && isInside(caseRoot, resolved)) continue;
        const fs::path target = fs::read_symlink(p, ec);
        throw InputError(where, quoteInput(shown.generic_string()) + " is a symbolic link to " +
                                    quoteInput(target.string()) + advice);
    }
    const fs::path resolved = fs::weakly_canonical(fs::absolute(caseDir / relativePath, ec), ec);
    if (ec || !isInside(caseRoot, resolved))
        throw InputError(where, quoteInput(relativePath) + " resolves to a file" + advice);
}

}  // namespace ofreq
