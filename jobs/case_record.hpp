#pragma once
// CASE/job.json: the queue's memory of one case — its provenance (manifest and its hash,
// resolved config hash, mixsph version and revision) and every attempt (host, PID,
// start, end, exit code, how the exit was classified). Only the lock holder writes it,
// always atomically, so it survives any crash of the runner.
#include "jobs/manifest.hpp"

#include <string>
#include <vector>

namespace mixsph::jobs {

/// How one `mixsph run` process ended, as the queue sees it.
enum class Outcome {
    Done,           ///< exit 0: reached the end time
    BadInput,       ///< exit 2: never retried
    PhysicsFailure, ///< exit 4: retried only if the case says so
    Interrupted,    ///< exit 3, or killed by a signal the queue sent: resumed
    InternalError,  ///< exit 1, a crash (SIGSEGV, SIGABRT...): retried with backoff
    Killed,         ///< killed from outside (SIGKILL, OOM): resumed, counts as a retry
    Busy,           ///< exit 5: its run directory was held by another process: tried later
};
const char* outcome_name(Outcome o);

/// exit status from waitpid, and whether the queue itself asked the process to stop.
Outcome classify_exit(int wait_status, bool stop_requested_by_queue);

struct Attempt {
    std::string host, holder;
    long pid = 0;
    double start = 0, end = 0; ///< end 0: never recorded (the runner died)
    int exit_code = -1;        ///< -1 with a signal
    int signal = 0;
    std::string outcome; ///< outcome_name, or empty while running
    std::string slurm_restart_count;
};

struct CaseRecord {
    std::string campaign, name, id, manifest_path, manifest_sha256, config_sha256;
    std::string version, git_revision;
    std::map<std::string, std::string> parameters;
    std::vector<Attempt> attempts;
    int retries_used = 0;
    std::string final_state; ///< "", "done" or "failed"
    std::string message;     ///< why it failed / the last outcome
    double not_before = 0;   ///< epoch seconds: backoff before the next retry
};

CaseRecord new_record(const Manifest& m, const ResolvedCase& c);
/// Reads CASE/job.json; false when absent or unreadable.
bool read_record(const std::string& case_dir, CaseRecord& out);
void write_record(const std::string& case_dir, const CaseRecord& r);

/// A directory under a campaign root whose job.json names its case's id.
struct RecordedCase {
    std::string dir, id;
};
/// Every such directory under ROOT, in name order (the same on any file system); none
/// when ROOT does not exist.
std::vector<RecordedCase> recorded_cases(const std::string& root);

} // namespace mixsph::jobs
