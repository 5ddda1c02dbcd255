#include "jobs/case_lock.hpp"

#include "jobs/json_file.hpp"
#include "os/host_name.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mixsph::jobs {

double epoch_seconds() {
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

namespace {

std::string lock_path(const std::string& case_dir) {
    return (fs::path(case_dir) / "lock").string();
}

void write_lock(const std::string& case_dir, const LockInfo& l) {
    const nlohmann::json j = {{"host", l.host},
                              {"pid", l.pid},
                              {"child_pid", l.child_pid},
                              {"start", l.start},
                              {"heartbeat", l.heartbeat},
                              {"holder", l.holder},
                              {"stale_after", l.stale_after}};
    write_json_file(lock_path(case_dir), j);
}

bool same_holder(const LockInfo& a, const LockInfo& b) {
    return a.host == b.host && a.pid == b.pid && a.start == b.start;
}

bool pid_alive(long pid) {
    if (pid <= 0) return false;
    // a zombie is dead: where nothing reaps orphans (containers), kill(pid, 0) still succeeds
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (stat) {
        std::string line;
        std::getline(stat, line);
        const auto close = line.rfind(')');
        return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z' &&
               line[close + 2] != 'X';
    }
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

} // namespace

std::optional<LockInfo> read_lock(const std::string& case_dir) {
    const std::string path = lock_path(case_dir);
    if (!fs::exists(path)) return std::nullopt;
    LockInfo l;
    try {
        const auto parsed = read_json_file(path);
        if (!parsed) throw std::runtime_error("unreadable lock");
        const auto& j = *parsed;
        l.host = j.at("host").get<std::string>();
        l.pid = j.at("pid").get<long>();
        l.child_pid = j.value("child_pid", 0L);
        l.start = j.at("start").get<double>();
        l.heartbeat = j.at("heartbeat").get<double>();
        l.holder = j.value("holder", std::string());
        l.stale_after = j.value("stale_after", 0.0); // absent from locks written before it
    } catch (const std::exception&) {
        // unreadable (a torn write cannot happen: it is replaced atomically): treat as
        // a lock with no live holder so the case is not blocked forever
        l.host = "?";
        l.readable = false;
    }
    return l;
}

bool lock_is_live(const LockInfo& l, double now, double stale_seconds) {
    const double stale =
        l.stale_after > 0 && l.stale_after < stale_seconds ? l.stale_after : stale_seconds;
    if (!(std::abs(now - l.heartbeat) <= stale)) return false;
    if (l.host != os::host_name()) return true;
    return pid_alive(l.pid) || pid_alive(l.child_pid);
}

std::string heartbeat_age(const LockInfo& l, double now) {
    const double age = now - l.heartbeat;
    char b[64];
    std::snprintf(b, sizeof b, age < 0 ? "%.6g s ahead of this host's clock" : "%.6g s ago",
                  std::round(std::abs(age)));
    return b;
}

QueueMutex::QueueMutex(const std::string& root) {
    fs::create_directories(root);
    const std::string p = (fs::path(root) / ".queue.lock").string();
    fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + p + ": " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
        if (errno == EINTR) continue;
        if (errno == ENOLCK || errno == ENOSYS || errno == EOPNOTSUPP) {
            // a file system without locks: the queue still runs, its claims unserialised
            static std::once_flag said;
            const int err = errno;
            std::call_once(said, [&] {
                std::cerr << "mixsph jobs: warning: cannot lock " << p << " (" << std::strerror(err)
                          << "): this file system has no locks; run one runner per campaign "
                             "here, or two could start the same case\n";
            });
            return;
        }
        throw std::runtime_error("cannot lock " + p + ": " + std::strerror(errno));
    }
}

QueueMutex::~QueueMutex() {
    if (fd_ >= 0) ::close(fd_); // closing releases the flock
}

Claim claim_lock(const std::string& case_dir, const LockInfo& me, double stale_seconds) {
    Claim c;
    fs::create_directories(case_dir);
    if (const auto held = read_lock(case_dir)) {
        if (same_holder(*held, me)) {
            c.won = true;
            return c;
        }
        if (lock_is_live(*held, epoch_seconds(), stale_seconds)) {
            c.holder = held;
            return c;
        }
        c.previous = held;
    }
    write_lock(case_dir, me);
    c.won = true;
    return c;
}

bool refresh_lock(const std::string& case_dir, LockInfo& me) {
    const auto held = read_lock(case_dir);
    if (!held || !same_holder(*held, me)) return false;
    me.heartbeat = epoch_seconds();
    write_lock(case_dir, me);
    return true;
}

void release_lock(const std::string& case_dir, const LockInfo& me) {
    const auto held = read_lock(case_dir);
    if (held && same_holder(*held, me)) fs::remove(lock_path(case_dir));
}

} // namespace mixsph::jobs
