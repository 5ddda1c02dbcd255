#pragma once
// Where a campaign's queue keeps its cases (docs/jobs.md): ROOT/queue.log, and for each
// case ROOT/<name>-<id8>/ with the queue's job.json, case.yaml and the case's run
// directory run/. One place, so that the queue, inspect and extract agree on it.
#include <filesystem>
#include <optional>

namespace mixsph::io {

inline constexpr const char* kQueueLogFile = "queue.log"; ///< in the campaign root
inline constexpr const char* kCaseRecordFile = "job.json";
inline constexpr const char* kCaseConfigFile = "case.yaml";
inline constexpr const char* kCaseRunDir = "run";
/// How deep below ROOT its names go: ROOT/<case>/run/frames/<frame> (io::links_out_of).
inline constexpr int kCampaignRootDepth = 4;

/// DIR's run directory, when DIR is a campaign case's directory (its job.json marks it).
inline std::optional<std::filesystem::path> campaign_case_run(const std::filesystem::path& dir) {
    if (std::filesystem::is_regular_file(dir / kCaseRecordFile) &&
        std::filesystem::is_directory(dir / kCaseRunDir))
        return dir / kCaseRunDir;
    return std::nullopt;
}

/// Whether DIR is a campaign's root (its queue's log is there).
inline bool is_campaign_root(const std::filesystem::path& dir) {
    return std::filesystem::is_regular_file(dir / kQueueLogFile);
}

} // namespace mixsph::io
