#include "io/file_bytes.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mixsph::io {

namespace {
std::string kind_of(mode_t m) {
    if (S_ISDIR(m)) return "it is a directory";
    if (S_ISFIFO(m)) return "it is a FIFO, not a regular file";
    if (S_ISCHR(m) || S_ISBLK(m)) return "it is a device, not a regular file";
    if (S_ISSOCK(m)) return "it is a socket, not a regular file";
    return "it is not a regular file";
}
} // namespace

std::optional<std::string> read_file_bytes(const std::string& path, std::string* why,
                                           std::size_t limit) {
    const auto fail = [&](const std::string& w) -> std::optional<std::string> {
        if (why) *why = w;
        return std::nullopt;
    };
    // a FIFO or a device would block or never end (/dev/zero): regular files only, and
    // the open does not wait for a FIFO's writer
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return fail(std::strerror(errno));
    if (!S_ISREG(st.st_mode)) return fail(kind_of(st.st_mode));
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return fail(std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    if (::fstat(fd, &st) != 0) return fail(std::strerror(errno));
    if (!S_ISREG(st.st_mode)) return fail(kind_of(st.st_mode)); // replaced since the stat
    const auto too_large = [&] {
        return fail("it is larger than the " + std::to_string(limit >> 20) +
                    " MiB a file of this kind may have");
    };
    if (static_cast<std::uintmax_t>(st.st_size) > limit) return too_large();
    std::string out;
    out.reserve(static_cast<std::size_t>(st.st_size));
    char buf[65536];
    for (;;) {
        const ssize_t got = ::read(fd, buf, sizeof buf);
        if (got < 0) {
            if (errno == EINTR) continue;
            return fail(std::strerror(errno));
        }
        if (got == 0) break;
        if (out.size() + static_cast<std::size_t>(got) > limit) return too_large(); // growing
        out.append(buf, static_cast<std::size_t>(got));
    }
    return out;
}

} // namespace mixsph::io
