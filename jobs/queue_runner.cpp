#include "jobs/queue_runner.hpp"

#include "io/atomic_file.hpp"
#include "io/campaign_layout.hpp"
#include "io/sha256.hpp"
#include "jobs/case_lock.hpp"
#include "jobs/case_record.hpp"
#include "jobs/case_state.hpp"
#include "os/host_name.hpp"
#include "os/machine_load.hpp"
#include "os/signals.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mixsph::jobs {

std::string mixsph_binary() {
    char buf[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) throw std::runtime_error("cannot find the mixsph binary (/proc/self/exe)");
    return std::string(buf, static_cast<std::size_t>(n));
}

namespace {

constexpr double kHeartbeatSeconds = 5;
constexpr double kRescanSeconds = 2;
constexpr double kProgressSeconds = 60;      ///< a one-line campaign summary in the log
constexpr int kMaxSelfStopsPerQueueRun = 20; ///< a case that keeps stopping itself (--max-wall)

/// The last few non-empty lines of a case's output: why it failed, in its own words.
std::string tail_lines(const std::string& path, std::size_t count) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
        if (!l.empty() && l.rfind("=== ", 0) != 0) lines.push_back(l);
    std::string out;
    for (std::size_t k = lines.size() > count ? lines.size() - count : 0; k < lines.size(); ++k)
        out += (out.empty() ? "" : " | ") + lines[k];
    return out;
}

struct Running {
    std::size_t index = 0;
    pid_t pid = 0;
    LockInfo lock;
    bool stop_sent = false; ///< the queue asked it to stop
    bool lock_lost = false; ///< another runner took the case over: not ours to record
};

enum class StartResult { Started, Finished, Backoff, HeldByOther };

class Queue {
  public:
    Queue(const Manifest& m, const QueueOptions& o) : m_(m), o_(o), exe_(mixsph_binary()) {
        fs::create_directories(m.root);
        auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
        auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(
            (fs::path(m.root) / io::kQueueLogFile).string(), false);
        log_ = std::make_shared<spdlog::logger>("queue", spdlog::sinks_init_list{console, file});
        log_->set_pattern("[%Y-%m-%d %H:%M:%S] [%l] %v");
        log_->flush_on(spdlog::level::info);
        if (o.only.empty())
            for (std::size_t i = 0; i < m.cases.size(); ++i)
                todo_.push_back(i);
        else
            todo_ = o.only;
    }

    int run() {
        os::install_stop_signal_handlers();
        log_->info("campaign {}: {} case(s) in {}, {} worker(s), pid {} on {}", m_.campaign,
                   todo_.size(), m_.root, o_.workers, ::getpid(), os::host_name());
        for (const auto& d : m_.duplicates)
            log_->warn("{}", d);
        double last_scan = -1e300, last_beat = epoch_seconds(), last_progress = last_beat;
        bool stopping = false, escalated = false, held_elsewhere = false;
        while (true) {
            const bool freed = reap(stopping);
            const double now = epoch_seconds();
            if (!stopping && os::stop_requested()) {
                stopping = true;
                // the same signal goes on (SLURM's USR1 shows as USR1 in the case's log)
                const int sig = os::stop_requested();
                log_->warn("{}: asking {} running case(s) to checkpoint and stop",
                           os::signal_name(sig), running_.size());
                for (auto& r : running_)
                    signal_case(r, sig);
            }
            if (stopping) {
                if (!escalated && os::interrupt_count() >= 2) {
                    escalated = true; // a second Ctrl-C: the cases stop without a new checkpoint
                    for (auto& r : running_)
                        for (int k = 0; k < 2; ++k)
                            ::kill(r.pid, SIGINT);
                }
                if (running_.empty()) break;
                pause_briefly();
                continue;
            }
            if (now - last_beat >= kHeartbeatSeconds) {
                heartbeat();
                last_beat = now;
            }
            if (now - last_progress >= kProgressSeconds) {
                log_->info("{}", progress_line(now));
                last_progress = now;
            }
            if (freed || now - last_scan >= kRescanSeconds) {
                last_scan = now;
                held_elsewhere = false;
                bool remaining = false;
                for (const std::size_t i : todo_) {
                    if (finished_.count(i) || is_running(i)) continue;
                    if (static_cast<int>(running_.size()) >= o_.workers) {
                        remaining = true;
                        break;
                    }
                    switch (try_start(i)) {
                    case StartResult::Finished:
                        finished_.insert(i);
                        break;
                    case StartResult::HeldByOther:
                        held_elsewhere = true;
                        remaining = true;
                        break;
                    case StartResult::Backoff:
                    case StartResult::Started:
                        remaining = true;
                        break;
                    }
                }
                if (running_.empty() &&
                    (!remaining || (held_elsewhere && !o_.wait_for_others && only_others_remain())))
                    break;
            }
            pause_briefly();
        }
        return summary(stopping, held_elsewhere);
    }

  private:
    bool is_running(std::size_t i) const {
        return std::any_of(running_.begin(), running_.end(),
                           [&](const Running& r) { return r.index == i; });
    }

    /// "campaign X: 3 done, 2 running (0.41/2 s, 0.38/2 s), 5 pending"
    std::string progress_line(double now) const {
        std::map<std::string, int> counts;
        std::string running;
        for (const std::size_t i : todo_) {
            const CaseView v = inspect_case(m_.cases[i], now);
            ++counts[v.state];
            if (v.state == "running") {
                char b[64];
                std::snprintf(b, sizeof b, "%s%.3g/%.3g s", running.empty() ? "" : ", ", v.time,
                              v.end_time);
                running += b;
            }
        }
        std::string line = "campaign " + m_.campaign + ":";
        bool first = true;
        for (const auto& [state, n] : counts) {
            line += (first ? " " : ", ") + std::to_string(n) + " " + state;
            if (state == "running") line += " (" + running + ")";
            first = false;
        }
        return line;
    }

    bool only_others_remain() const {
        const double now = epoch_seconds();
        for (const std::size_t i : todo_) {
            if (finished_.count(i)) continue;
            const auto l = read_lock(m_.cases[i].dir);
            if (!l || !lock_is_live(*l, now, kStaleLockSeconds)) return false;
        }
        return true;
    }

    static void pause_briefly() {
        // a signal cuts the sleep short; the loop looks at the flag right after
        ::usleep(200000);
    }

    void signal_case(Running& r, int sig) {
        r.stop_sent = true;
        ::kill(r.pid, sig);
    }

    /// A job.json that exists but cannot be read (a disk that filled mid-write on a system
    /// without atomic rename, a hand edit) is moved aside, not overwritten: the case starts a
    /// new record, and its run resumes from its own checkpoints.
    void keep_damaged_record(const ResolvedCase& c) {
        const fs::path record = fs::path(c.dir) / io::kCaseRecordFile;
        std::error_code ec;
        if (!fs::exists(record, ec)) return;
        const fs::path aside = io::keep_aside_as_damaged(record.string());
        log_->warn("case {}: its {} cannot be read; kept as {}, and a new record starts (the "
                   "run resumes from its own checkpoints)",
                   c.spec.name, record.string(), aside.filename().string());
    }

    StartResult try_start(std::size_t i) {
        const ResolvedCase& c = m_.cases[i];
        QueueMutex mutex(m_.root);
        CaseRecord rec;
        if (!read_record(c.dir, rec)) {
            rec = new_record(m_, c);
            keep_damaged_record(c);
        }
        const double now = epoch_seconds();
        const bool extended = runs_further(c); // done, but the manifest's end moved on since
        if (!rec.final_state.empty() && !extended) return StartResult::Finished;
        if (rec.not_before > now) return StartResult::Backoff;
        if (self_stops_[i] >= kMaxSelfStopsPerQueueRun) return StartResult::Finished;
        LockInfo me{os::host_name(), static_cast<long>(::getpid()), 0, now, now, o_.holder};
        const Claim claim = claim_lock(c.dir, me, kStaleLockSeconds);
        if (!claim.won) {
            if (!reported_holder_.count(i)) {
                log_->info("case {}: run by {} (pid {} on {}); not starting it here", c.spec.name,
                           claim.holder->holder, claim.holder->pid, claim.holder->host);
                reported_holder_.insert(i);
            }
            return StartResult::HeldByOther;
        }
        if (claim.previous && !claim.previous->readable)
            log_->warn("case {}: took over a lock file that could not be read", c.spec.name);
        else if (claim.previous)
            log_->warn("case {}: took over the lock of {} (pid {} on {}, heartbeat {}): "
                       "its holder is gone",
                       c.spec.name, claim.previous->holder, claim.previous->pid,
                       claim.previous->host, heartbeat_age(*claim.previous, now));
        if (!rec.attempts.empty() && rec.attempts.back().end == 0 &&
            rec.attempts.back().outcome.empty())
            rec.attempts.back().outcome = "lost";
        for (const auto& change : sync_case_config(c))
            log_->info("case {}: case.yaml follows the manifest: {}", c.spec.name, change);
        if (extended) {
            rec.final_state.clear();
            rec.config_sha256 = io::sha256_hex(c.config_yaml);
        }
        Attempt a;
        a.host = me.host;
        a.holder = o_.holder;
        a.start = now;
        if (const char* rc = std::getenv("SLURM_RESTART_COUNT")) a.slurm_restart_count = rc;
        rec.attempts.push_back(a);
        Running r;
        r.index = i;
        r.lock = me;
        r.pid = spawn(c, static_cast<int>(rec.attempts.size()));
        rec.attempts.back().pid = r.pid;
        rec.message.clear();
        write_record(c.dir, rec);
        r.lock.child_pid = r.pid;
        refresh_lock(c.dir, r.lock);
        log_->info("case {}: started (attempt {}, pid {}, {} thread(s)) in {}", c.spec.name,
                   rec.attempts.size(), r.pid, c.spec.policy.threads, c.dir);
        running_.push_back(r);
        return StartResult::Started;
    }

    pid_t spawn(const ResolvedCase& c, int attempt) {
        const std::string out = (fs::path(c.dir) / "output.txt").string();
        {
            std::ofstream o(out, std::ios::app);
            o << "=== attempt " << attempt << " on " << os::host_name() << " by " << o_.holder
              << " at " << static_cast<long>(epoch_seconds()) << " ===\n";
        }
        const std::string threads = std::to_string(c.spec.policy.threads);
        const std::string config = case_config_path(c), run_dir = case_run_dir(c);
        std::vector<const char*> argv = {"mixsph",        "run",       config.c_str(), "--out",
                                         run_dir.c_str(), "--threads", threads.c_str()};
        if (o_.follow_symlinks) argv.push_back("--follow-symlinks");
        argv.push_back(nullptr);
        const pid_t parent = ::getpid();
        const pid_t pid = ::fork();
        if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
        if (pid == 0) {
            // its own process group: a Ctrl-C in the runner's terminal reaches the runner,
            // which stops the cases itself; and if the runner dies, the case is told to stop
            ::setpgid(0, 0);
            ::prctl(PR_SET_PDEATHSIG, SIGTERM);
            if (::getppid() != parent) ::_exit(3);
            const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd >= 0) {
                ::dup2(fd, 1);
                ::dup2(fd, 2);
                ::close(fd);
            }
            struct sigaction dfl {};
            dfl.sa_handler = SIG_DFL;
            for (int s : os::stop_signals())
                ::sigaction(s, &dfl, nullptr);
            ::execv(exe_.c_str(), const_cast<char* const*>(argv.data()));
            ::_exit(127);
        }
        return pid;
    }

    /// Collects every case process that ended. True if a slot was freed.
    bool reap(bool stopping) {
        bool any = false;
        for (auto it = running_.begin(); it != running_.end();) {
            int status = 0;
            const pid_t p = ::waitpid(it->pid, &status, WNOHANG);
            if (p == it->pid) {
                finish(*it, status, stopping);
                it = running_.erase(it);
                any = true;
            } else {
                ++it;
            }
        }
        return any;
    }

    double backoff(int n) const {
        return std::min(600.0, o_.backoff_seconds * static_cast<double>(1 << std::min(n - 1, 16)));
    }

    void finish(const Running& r, int status, bool stopping) {
        const ResolvedCase& c = m_.cases[r.index];
        if (r.lock_lost) {
            log_->warn("case {}: our process ended after another runner took the case over",
                       c.spec.name);
            return;
        }
        QueueMutex mutex(m_.root);
        CaseRecord rec;
        if (!read_record(c.dir, rec)) rec = new_record(m_, c);
        const double now = epoch_seconds();
        const Outcome outcome = classify_exit(status, r.stop_sent);
        if (!rec.attempts.empty()) {
            Attempt& a = rec.attempts.back();
            a.end = now;
            a.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            a.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
            a.outcome = outcome_name(outcome);
        }
        const CasePolicy& p = c.spec.policy;
        const std::string out = (fs::path(c.dir) / "output.txt").string();
        auto retry_or_fail = [&](const std::string& what, bool allowed) {
            if (allowed && rec.retries_used < p.retries) {
                ++rec.retries_used;
                const double wait = backoff(rec.retries_used);
                rec.not_before = now + wait;
                rec.message = what + "; retry " + std::to_string(rec.retries_used) + " of " +
                              std::to_string(p.retries) + " in " + std::to_string(int(wait)) + " s";
                log_->warn("case {}: {}", c.spec.name, rec.message);
            } else {
                rec.final_state = "failed";
                rec.message = what;
                log_->error("case {}: failed: {}", c.spec.name, what);
            }
        };
        switch (outcome) {
        case Outcome::Done:
            rec.final_state = "done";
            rec.message.clear();
            log_->info("case {}: done", c.spec.name);
            break;
        case Outcome::BadInput:
            rec.final_state = "failed";
            rec.message = "bad input (not retried): " + tail_lines(out, 3);
            log_->error("case {}: {}", c.spec.name, rec.message);
            break;
        case Outcome::PhysicsFailure:
            retry_or_fail("physics failure (exit 4): " + run_message(c), p.retry_physics);
            break;
        case Outcome::Interrupted:
            rec.message = "interrupted: resumes from its last checkpoint";
            if (!stopping) ++self_stops_[r.index];
            log_->info("case {}: stopped after a checkpoint", c.spec.name);
            break;
        case Outcome::InternalError:
            retry_or_fail("internal error, " +
                              (WIFSIGNALED(status)
                                   ? os::signal_name(WTERMSIG(status))
                                   : "exit " + std::to_string(WEXITSTATUS(status))) +
                              ": " + tail_lines(out, 2),
                          true);
            break;
        case Outcome::Killed:
            retry_or_fail("killed by " + os::signal_name(WTERMSIG(status)) +
                              " from outside the queue; resumes from its last checkpoint",
                          true);
            break;
        case Outcome::Busy: {
            // e.g. the process of a runner killed a moment ago, still writing its last
            // checkpoint: not a failure, and no retry is spent on it
            const double wait = backoff(1);
            rec.not_before = now + wait;
            rec.message = "its run directory is in use by another process (" + tail_lines(out, 1) +
                          "); tried again in " + std::to_string(static_cast<int>(wait)) + " s";
            log_->warn("case {}: {}", c.spec.name, rec.message);
            break;
        }
        }
        write_record(c.dir, rec);
        release_lock(c.dir, r.lock);
        if (!rec.final_state.empty()) finished_.insert(r.index);
    }

    void heartbeat() {
        for (auto& r : running_) {
            if (r.lock_lost) continue;
            if (!refresh_lock(m_.cases[r.index].dir, r.lock)) {
                log_->error("case {}: another runner took over its lock; stopping our process",
                            m_.cases[r.index].spec.name);
                r.lock_lost = true;
                signal_case(r, SIGTERM);
            }
        }
    }

    int summary(bool stopping, bool held_elsewhere) {
        const double now = epoch_seconds();
        int done = 0, failed = 0, other = 0;
        for (const std::size_t i : todo_) {
            const std::string s = inspect_case(m_.cases[i], now).state;
            done += s == "done";
            failed += s == "failed";
            other += s != "done" && s != "failed";
        }
        log_->info("campaign {}: {} done, {} failed, {} not finished{}", m_.campaign, done, failed,
                   other,
                   stopping         ? " (stopped: run the same command to resume)"
                   : held_elsewhere ? " (run by another runner)"
                                    : "");
        if (stopping) return 3;
        if (failed > 0) return 4;
        return other > 0 && !held_elsewhere ? 3 : 0;
    }

    const Manifest& m_;
    QueueOptions o_;
    std::string exe_;
    std::shared_ptr<spdlog::logger> log_;
    std::vector<std::size_t> todo_;
    std::vector<Running> running_;
    std::set<std::size_t> finished_, reported_holder_;
    std::map<std::size_t, int> self_stops_;
};

} // namespace

int run_queue(const Manifest& m, const QueueOptions& opt) {
    // the cores this process may use (taskset, cgroups), not all the machine has
    const auto cores = static_cast<unsigned>(os::usable_cores());
    int threads = 1;
    for (const auto& c : m.cases)
        threads = std::max(threads, c.spec.policy.threads);
    const int workers = std::max(1, opt.workers);
    if (!opt.oversubscribe && static_cast<unsigned>(workers * threads) > cores) {
        std::fprintf(stderr,
                     "mixsph jobs: %d worker(s) x %d thread(s) = %d > %u cores; lower --workers "
                     "or the cases' threads, or pass --oversubscribe\n",
                     workers, threads, workers * threads, cores);
        return 2;
    }
    if (const std::string busy = os::start_warning(workers * threads); !busy.empty())
        std::fprintf(stderr, "mixsph jobs: %s\n", busy.c_str());
    Queue q(m, opt);
    return q.run();
}

} // namespace mixsph::jobs
