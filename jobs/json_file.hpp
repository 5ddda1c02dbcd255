#pragma once
// The queue's small JSON files (CASE/lock, CASE/job.json, CASE/run/status.json): read
// whole or not at all, written by atomic replacement so a reader never sees half.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace mixsph::jobs {

/// The parsed file, or nothing when it is absent or not valid JSON.
std::optional<nlohmann::json> read_json_file(const std::string& path);

/// Replaces the file atomically (io::write_file_atomically); throws on failure.
void write_json_file(const std::string& path, const nlohmann::json& j);

} // namespace mixsph::jobs
