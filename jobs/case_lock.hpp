#pragma once
// The per-case lock that keeps two runners (two users, two terminals, a SLURM task and
// a local runner) from running one case twice. CASE/lock records who holds it: host,
// PID, start time and a heartbeat the holder refreshes. A lock whose holder is dead
// (same host, PID gone) or whose heartbeat is older than the stale limit is taken over,
// and the takeover is reported. Claims happen under a short flock on ROOT/.queue.lock,
// so two claimers never both win.
#include <optional>
#include <string>

namespace mixsph::jobs {

/// A case lock is stale when its heartbeat is older than this (heartbeats come every 5 s).
inline constexpr double kStaleLockSeconds = 120;

struct LockInfo {
    std::string host;
    long pid = 0;       ///< the runner or worker holding the case
    long child_pid = 0; ///< its `mixsph run` process, 0 before it starts
    double start = 0;   ///< seconds since the epoch
    double heartbeat = 0;
    std::string holder; ///< "local runner", "slurm job 123_4"
    /// After how many seconds without a heartbeat the lock is stale, as the lock states
    /// it (its writer's kStaleLockSeconds); 0 in a lock that states none.
    double stale_after = kStaleLockSeconds;
    bool readable = true; ///< false: the file could not be parsed (no live holder)
};

std::optional<LockInfo> read_lock(const std::string& case_dir);

/// Whether the holder still runs: same host and PID alive with a fresh heartbeat, or
/// another host with a fresh heartbeat. Fresh: at most the lock's stated interval (or
/// `stale_seconds`, if it states none or a longer one) before `now`, and at most as far
/// after it: a heartbeat further ahead comes from a clock that is far off or a lock made
/// by hand, and trusted would block its case for as long as it is ahead.
bool lock_is_live(const LockInfo& l, double now, double stale_seconds);

/// "12 s ago", or "3600 s ahead of this host's clock" for one from the future.
std::string heartbeat_age(const LockInfo& l, double now);

double epoch_seconds();

/// Outcome of a claim attempt.
struct Claim {
    bool won = false;
    std::optional<LockInfo> previous; ///< set when a dead or stale lock was taken over
    std::optional<LockInfo> holder;   ///< set when a live holder keeps the case
};

/// Serialises claims on one campaign root (flock on ROOT/.queue.lock). On a file system
/// without locks it warns once and serialises nothing.
class QueueMutex {
  public:
    explicit QueueMutex(const std::string& root);
    ~QueueMutex();
    QueueMutex(const QueueMutex&) = delete;
    QueueMutex& operator=(const QueueMutex&) = delete;

  private:
    int fd_ = -1;
};

/// Takes CASE/lock for `me` unless a live holder has it. Call under a QueueMutex.
Claim claim_lock(const std::string& case_dir, const LockInfo& me, double stale_seconds);

/// Refreshes the heartbeat (and child PID). False if the lock is no longer ours (taken
/// over while we looked stale): the caller must stop the case.
bool refresh_lock(const std::string& case_dir, LockInfo& me);

/// Removes the lock if it is still ours.
void release_lock(const std::string& case_dir, const LockInfo& me);

} // namespace mixsph::jobs
