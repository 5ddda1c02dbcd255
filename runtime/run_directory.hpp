#pragma once
// The run directory of CLI.md: what exists in it, and making a fresh one without
// destroying anything that was there.
#include <string>

namespace mixsph::runtime {

struct RunDirectory {
    std::string root;
    std::string path(const std::string& rel) const { return root + "/" + rel; }
};

/// True when DIR holds a previous run (a config.yaml or status.json).
bool holds_run(const std::string& dir);

/// Creates DIR (and DIR/frames). With `fresh`, an existing run is first renamed to
/// DIR.old-YYYYmmddTHHMMSS, never deleted. Returns the name it was moved to, or "".
/// Throws std::runtime_error on failure.
std::string create_run_directory(const std::string& dir, bool fresh);

} // namespace mixsph::runtime
