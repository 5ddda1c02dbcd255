#include "runtime/run_lock.hpp"

#include "os/host_name.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>
#include <utility>

namespace mixsph::runtime {

namespace {
std::string read_all(int fd) {
    std::string text;
    char b[256];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, b, sizeof b)) > 0;)
        text.append(b, static_cast<std::size_t>(n));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\0'))
        text.pop_back();
    return text;
}
} // namespace

std::optional<RunLock> RunLock::acquire(const std::string& dir, std::string& holder,
                                        std::string& warning) {
    const std::string path = dir + "/.lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        if (err == ENOLCK || err == ENOSYS || err == EOPNOTSUPP) {
            ::close(fd);
            warning = "cannot lock " + path + " (" + std::strerror(err) +
                      "): this file system has no locks, so nothing stops a second run "
                      "from starting in this directory";
            return RunLock(-1);
        }
        holder = read_all(fd);
        ::close(fd);
        if (err != EWOULDBLOCK)
            throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
        if (holder.empty()) holder = "another process";
        return std::nullopt;
    }
    // who holds it, for the message the next one gets
    char when[32] = {};
    const std::time_t now = std::time(nullptr);
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    const std::string who = "pid " + std::to_string(::getpid()) + " on host " + os::host_name() +
                            " since " + when + "\n";
    if (::ftruncate(fd, 0) == 0) {
        ::lseek(fd, 0, SEEK_SET);
        [[maybe_unused]] const ssize_t n = ::write(fd, who.data(), who.size());
    }
    return RunLock(fd);
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

RunLock::~RunLock() {
    if (fd_ >= 0) ::close(fd_); // closing drops the flock
}

} // namespace mixsph::runtime
