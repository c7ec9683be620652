#include "importers/capytaine/IsolatedRead.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <new>

#include "core/Errors.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define OFREQ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OFREQ_ASAN 1
#endif
#endif

namespace ofreq::import::capytaine {

namespace {

// What the child tells the parent through the pipe: 'o' (done), 'e' + an InputError's fields, 'm' (out of
// memory). Fields are separated by NUL bytes; the messages are the importer's own (they quote input safely).
void writeAll(int fd, const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
        const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return;
        done += static_cast<std::size_t>(w);
    }
}

std::string readAll(int fd) {
    std::string s;
    char buf[4096];
    for (;;) {
        const ssize_t r = ::read(fd, buf, sizeof buf);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        s.append(buf, static_cast<std::size_t>(r));
        if (s.size() > (1u << 20)) break;  // a message is short; never trust the child for more
    }
    return s;
}

std::uint64_t mappedBytes() {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    statm >> pages;
    return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void childMain(int fd, const std::function<void()>& read, const IsolationLimits& limits) {
    // What the library (HDF5's error stack) or a sanitizer's signal handler prints in the child is not the
    // importer's message: the parent reports the child's fate in one line of its own.
    const int devNull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (devNull >= 0) {
        ::dup2(devNull, STDOUT_FILENO);
        ::dup2(devNull, STDERR_FILENO);
        ::close(devNull);
    }
#ifndef OFREQ_ASAN
    const rlim_t as = static_cast<rlim_t>(mappedBytes() + limits.extraBytes);
    const struct rlimit asLimit { as, as };
    ::setrlimit(RLIMIT_AS, &asLimit);
#endif
    const struct rlimit cpu { limits.cpuSeconds, limits.cpuSeconds + 1 };
    ::setrlimit(RLIMIT_CPU, &cpu);
    std::string reply;
    try {
        read();
        reply = "o";
    } catch (const InputError& e) {
        const SourceLocation& w = e.where();
        reply = "e" + w.file + '\0' + std::to_string(w.firstLine) + '\0' + std::to_string(w.lastLine) + '\0' + w.path +
                '\0' + e.message();
    } catch (const std::bad_alloc&) {
        reply = "m";
    } catch (...) {
        reply = "x";
    }
    writeAll(fd, reply);
    ::_exit(0);
}

std::string megabytes(std::uint64_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MB";
}

}  // namespace

void runIsolated(const std::function<void()>& read, const std::string& displayName, const IsolationLimits& limits) {
    const auto fail = [&](const std::string& why) {
        throw InputError({displayName, 0, 0, ""}, "found a file the netCDF library cannot read: " + why +
                                                      ", expected a Capytaine NetCDF dataset (a corrupt file?)");
    };
    int fds[2];
    if (::pipe(fds) != 0) {
        read();
        return;
    }
    std::fflush(nullptr);  // the child must not flush the parent's buffered output a second time
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        read();
        return;
    }
    if (pid == 0) {
        ::close(fds[0]);
        childMain(fds[1], read, limits);
    }
    ::close(fds[1]);
    const std::string reply = readAll(fds[0]);
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        if (sig == SIGXCPU || sig == SIGKILL)
            fail("reading it took more than " + std::to_string(limits.cpuSeconds) + " s of CPU time");
        fail(std::string("the library crashed reading it (signal ") + std::to_string(sig) + ", " + ::strsignal(sig) +
             ", in an isolated process)");
    }
    if (reply.empty() && WIFEXITED(status))  // a sanitizer's report, or an exit inside the library
        fail("the library stopped reading it (exit status " + std::to_string(WEXITSTATUS(status)) +
             ", in an isolated process)");
    if (reply == "m") fail("reading it needs more than the " + megabytes(limits.extraBytes) + " memory limit");
    if (reply == "x" || reply.empty()) fail("reading it failed in an isolated process");
    if (reply[0] == 'e') {
        std::string parts[5];
        std::size_t k = 0, start = 1;
        for (std::size_t i = 1; i <= reply.size() && k < 5; ++i)
            if (i == reply.size() || (reply[i] == '\0' && k < 4)) {
                parts[k++] = reply.substr(start, i - start);
                start = i + 1;
            }
        SourceLocation where{parts[0], std::atoi(parts[1].c_str()), std::atoi(parts[2].c_str()), parts[3]};
        throw InputError(where, parts[4]);
    }
    // 'o': the child read everything; the parent's identical reading is known to fit.
    read();
}

}  // namespace ofreq::import::capytaine
