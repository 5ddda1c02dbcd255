#pragma once
// What a case is doing, read from its directory alone (lock, job.json, run/status.json),
// so `jobs status` works while runners run, after they died, and on another machine.
#include "jobs/case_lock.hpp"
#include "jobs/case_record.hpp"
#include "jobs/manifest.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixsph::jobs {

std::string case_config_path(const ResolvedCase& c); ///< CASE/case.yaml: what is run
std::string case_run_dir(const ResolvedCase& c);     ///< CASE/run: the mixsph run directory

/// The `message` of CASE/run/status.json (why a run failed, in the run's words).
std::string run_message(const ResolvedCase& c);

struct CaseView {
    std::string state; ///< pending | running | done | failed | interrupted | lost
    double time = 0, end_time = 0;
    long restarts = 0;          ///< resumes from a checkpoint (run/status.json)
    int attempts = 0;           ///< `mixsph run` processes started by the queue
    double checkpoint_age = -1; ///< s since the last checkpoint; < 0 none
    double eta = -1;            ///< s; < 0 unknown
    /// Wall time of the queue's `mixsph run` processes for it, the running one so far;
    /// an attempt whose runner died unrecorded is not counted.
    double wall_seconds = 0;
    std::string message;          ///< failure reason, or what the case waits for
    std::optional<LockInfo> lock; ///< who holds it (running) or held it (lost)
    bool has_record = false;
    CaseRecord record;
};

CaseView inspect_case(const ResolvedCase& c, double now);

/// Whether a run stopped at `step` is short of the step the case's end time needs.
bool short_of_its_end(const ResolvedCase& c, long step);
/// A done case whose manifest now ends later than its run went: it resumes.
bool runs_further(const ResolvedCase& c);

/// Writes CASE/case.yaml from the manifest when it is missing, or when it differs only
/// in keys a resume may change (a campaign whose time.end moved on). Returns those
/// changes ("time.end: was 0.5, now 1.0"); a difference a resume would refuse is left
/// for the run to report.
std::vector<std::string> sync_case_config(const ResolvedCase& c);

} // namespace mixsph::jobs
