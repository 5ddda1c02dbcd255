#pragma once
// The run directory (docs/cli.md): what exists in it, and making a fresh one without
// destroying anything that was there.
#include <string>
#include <vector>

namespace mixsph::runtime {

struct RunDirectory {
    std::string root;
    std::string path(const std::string& rel) const { return root + "/" + rel; }
};

/// True when DIR holds a previous run: a status.json, or a config.yaml that mixsph
/// wrote (a user's own config.yaml there is not a run).
bool holds_run(const std::string& dir);

/// For a DIR that is not a run: the names in it that starting a run there would
/// overwrite or write into (config.yaml, log.txt, frames, ...). Empty for a run, a
/// missing or empty directory, or one holding only other files. An empty `frames/` or
/// `checkpoints/` is not counted: there is nothing in it to overwrite, and a run killed
/// while it was creating its directory leaves one (with `.lock` and `config.yaml.tmp`).
std::vector<std::string> files_a_run_would_replace(const std::string& dir);

/// True when DIR holds nothing but what a run writes before its config.yaml: `.lock`,
/// `config.yaml.tmp`, an empty `frames/` or `checkpoints/` (or nothing at all).
bool holds_only_an_unstarted_run(const std::string& dir);

/// Why DIR may not be run in as it is: a symbolic link in it, or in frames/ or
/// checkpoints/, leads out of it (io/links_out.hpp); "" when none does.
std::string links_out_of_run_directory(const std::string& dir);

/// Creates DIR alone: the run writes its config.yaml, the mark that DIR is a run, before
/// anything else (docs/restart.md). With `fresh`, a DIR that holds more than
/// `holds_only_an_unstarted_run` allows is first renamed to DIR.old-YYYYmmddTHHMMSS,
/// never deleted. Returns the name it was moved to, or "". Throws std::runtime_error on
/// failure.
std::string create_run_directory(const std::string& dir, bool fresh);

} // namespace mixsph::runtime
