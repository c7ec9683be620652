#include "core/CaseLock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ofreq {

namespace {

// The process holding a conflicting lock on `fd`, 0 when none. F_GETLK needs no write access to the file.
pid_t lockHolder(int fd) {
    struct flock l {};
    l.l_type = F_WRLCK;
    l.l_whence = SEEK_SET;
    if (::fcntl(fd, F_GETLK, &l) != 0 || l.l_type == F_UNLCK) return 0;
    return l.l_pid > 0 ? l.l_pid : -1;
}

}  // namespace

std::string caseBusyMessage(pid_t writer) {
    return writer > 0
               ? "the case is being written by process " + std::to_string(writer) + " (run again when it has ended)"
               : "the case is being written by another process (run again when it has ended)";
}

CaseLock::CaseLock(const std::filesystem::path& caseDir) {
    const std::string path = (caseDir / caseLockName).string();
    // O_NOFOLLOW: a lock file replaced by a link to another file must not make us truncate that file.
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
    if (fd_ < 0) {
        const int e = errno;
        if (e == ELOOP)
            throw std::runtime_error(std::string(caseLockName) +
                                     " in the case is a symbolic link, expected the "
                                     "case's lock file (remove the link)");
        throw std::runtime_error("cannot create the lock file " + std::string(caseLockName) +
                                 " in the case: " + std::strerror(e));
    }
    // Checked on the open descriptor before anything is written (the open has no O_TRUNC): a hard link's other
    // name is a file elsewhere, which rewriting the lock would overwrite.
    struct stat st {};
    const bool stated = ::fstat(fd_, &st) == 0;
    if (!stated || !S_ISREG(st.st_mode) || st.st_nlink > 1) {
        const std::string what = !stated ? std::string("cannot be examined: ") + std::strerror(errno)
                                 : !S_ISREG(st.st_mode)
                                     ? std::string("it is not a regular file")
                                     : "it is a hard link (" + std::to_string(st.st_nlink) + " names)";
        ::close(fd_);
        throw std::runtime_error(std::string(caseLockName) + " in the case is not oFreq's lock file: " + what +
                                 "; remove it");
    }
    struct flock l {};
    l.l_type = F_WRLCK;
    l.l_whence = SEEK_SET;
    if (::fcntl(fd_, F_SETLK, &l) != 0) {
        const int e = errno;
        const pid_t holder = (e == EACCES || e == EAGAIN) ? lockHolder(fd_) : 0;
        ::close(fd_);
        if (e == EACCES || e == EAGAIN) throw std::runtime_error(caseBusyMessage(holder));
        throw std::runtime_error("cannot lock " + std::string(caseLockName) + " in the case: " + std::strerror(e));
    }
    // Rewriting the file renews its stamp (ctime), which readers compare before and after they read. Its text is
    // the same for every writer, so that two runs of a case leave the same bytes; the holder's process id is what
    // F_GETLK reports.
    const std::string text = "oFreq's case lock: held (fcntl) by the process writing the case; docs/output.md\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error("cannot write the lock file " + std::string(caseLockName) +
                                 " in the case: " + std::strerror(e));
    }
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
}

CaseWriteState caseWriteState(const std::filesystem::path& caseDir) {
    CaseWriteState s;
    const std::string path = (caseDir / caseLockName).string();
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return s;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        s.lockExists = true;
        s.lockInode = static_cast<long long>(st.st_ino);
        s.lockChangeNs = static_cast<long long>(st.st_ctim.tv_sec) * 1000000000LL + st.st_ctim.tv_nsec;
        s.writer = lockHolder(fd);
    }
    ::close(fd);
    return s;
}

}  // namespace ofreq
