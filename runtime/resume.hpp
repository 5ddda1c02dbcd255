#pragma once
// Resuming a run directory: pick the newest checkpoint that passes every check (and say
// why others were skipped), and cut the outputs back to what that checkpoint had seen,
// so the resumed run neither duplicates nor skips frames, series rows or log lines.
#include "core/simulation_state.hpp"
#include "io/checkpoint.hpp"
#include "runtime/checkpoint_store.hpp"
#include "runtime/run_directory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixsph::runtime {

struct ResumePoint {
    std::string path;
    io::CheckpointMeta meta;
    SimulationState state; ///< water and walls as saved
};

struct ResumeSearch {
    std::optional<ResumePoint> point; ///< empty: no usable checkpoint
    std::vector<std::string> skipped; ///< "PATH: reason" for each rejected one
    std::size_t candidates = 0;       ///< checkpoint files found
};

ResumeSearch find_resume_point(const CheckpointStore& store);

/// Truncates series.csv and log.txt to the checkpoint's sizes, removes frames it had
/// not written and any diagnostic frame. Returns what was removed, for the log.
std::vector<std::string> cut_back_outputs(const RunDirectory& dir, const io::CheckpointMeta& meta);

/// For a run started again from t = 0 (StartAction::kStartOverAtZero): removes its
/// status.json, its checkpoints (at t = 0, of the config it was started with), every
/// frame and series row, and the walls' file; the log is kept whole. In that order, so that a kill
/// on the way leaves a directory that starts again the same. Returns what was removed, for the log.
std::vector<std::string> clear_for_start_over(const RunDirectory& dir);

/// DIR/config.yaml that cannot be read (a hand edit, a copy cut short) or is gone is
/// given back by the newest checkpoint whose config matches the SHA-256 it records beside
/// it; a damaged file is kept as config.yaml.damaged. Returns the checkpoint, or "".
std::string restore_run_config(const RunDirectory& dir);

/// The checkpoint DIR/status.json names as its last, or "" (none yet, or no status.json):
/// tells a run whose checkpoints were deleted from one stopped before its first.
std::string checkpoint_named_by_status(const RunDirectory& dir);

} // namespace mixsph::runtime
