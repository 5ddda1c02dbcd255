#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace mixsph::io {

namespace {
std::runtime_error sys_error(const std::string& what, const std::string& path) {
    return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

std::string parent_dir(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}
} // namespace

void fsync_path(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw sys_error("cannot open", path);
    const int rc = ::fsync(fd);
    ::close(fd);
    if (rc != 0) throw sys_error("fsync failed for", path);
}

void commit_file(const std::string& tmp, const std::string& path) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw sys_error("cannot rename to", path);
    fsync_path(parent_dir(path));
}

void write_file_atomically(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp";
    // never through a link: a FILE.tmp linked elsewhere would have its target truncated
    // and written; the link itself is removed instead (rename replaces FILE itself)
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ELOOP && ::unlink(tmp.c_str()) == 0)
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw sys_error("cannot create", tmp);
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const auto err = sys_error("cannot write", tmp);
            ::close(fd);
            ::unlink(tmp.c_str());
            throw err;
        }
        done += static_cast<std::size_t>(n);
    }
    const bool synced = ::fsync(fd) == 0;
    const bool closed = ::close(fd) == 0;
    if (!synced || !closed) {
        const auto err = sys_error("cannot flush", tmp);
        ::unlink(tmp.c_str());
        throw err;
    }
    commit_file(tmp, path);
}

std::string keep_aside_as_damaged(const std::string& path) {
    std::string aside = path + ".damaged";
    for (int k = 1; std::filesystem::exists(aside); ++k)
        aside = path + ".damaged-" + std::to_string(k);
    std::filesystem::rename(path, aside);
    return aside;
}

} // namespace mixsph::io
