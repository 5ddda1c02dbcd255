#pragma once
// Whether `mixsph run` starts afresh, resumes, or refuses, from what its run directory
// holds (docs/restart.md). Decided before the log is opened; run_command acts on it.
#include "io/case_config.hpp"
#include "runtime/exit_code.hpp"
#include "runtime/resume.hpp"
#include "runtime/run_directory.hpp"
#include "runtime/run_lock.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace mixsph::runtime {

enum class StartAction {
    kRefuse,          ///< run nothing: exit with `refusal`, the reason already said
    kStartNew,        ///< create the directory (with --fresh, move an old run aside first)
    kResume,          ///< cut the outputs back to `point` and continue from it
    kStartOverAtZero, ///< a run stopped before its first checkpoint: remove its outputs
};

struct RunStart {
    StartAction action = StartAction::kRefuse;
    ExitCode refusal = kBadInput;     ///< kRefuse: kBadInput, or kBusy (another run holds it)
    std::optional<RunLock> lock;      ///< held unless refused
    std::optional<ResumePoint> point; ///< kResume: the newest usable checkpoint
    std::vector<std::string> notes;   ///< for the run's log, once it is open
};

/// Decides what `mixsph run` does with `dir`. Says on `say` (stderr) why it refuses and
/// what it found on the way (a config.yaml restored from a checkpoint, a skipped damaged
/// checkpoint). Writes nothing but the directory when it is missing, its lock, and such a
/// restored config.yaml; a refusal for a directory that is not a run writes nothing.
RunStart start_or_resume(const io::CaseConfig& cc, const RunDirectory& dir, bool fresh,
                         std::ostream& say);

/// Locks `dir` for the run; without the lock, says who holds it and returns nullopt. A
/// lock that cannot guard (no flock on this file system) adds its warning to `notes`.
std::optional<RunLock> lock_for_run(const RunDirectory& dir, std::vector<std::string>& notes,
                                    std::ostream& say);

} // namespace mixsph::runtime
