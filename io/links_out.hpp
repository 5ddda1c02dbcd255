#pragma once
// Symbolic links that lead out of a directory mixsph writes into (a run directory, a
// campaign root). A run writes through whatever its names point at: a frames/ or a
// case's run/ linked elsewhere would put the run outside the directory the user named,
// and a linked checkpoint or config would be read from anywhere. The run and the queue
// refuse such a directory unless the user allows it (--follow-symlinks, docs/cli.md).
#include <string>
#include <vector>

namespace mixsph::io {

/// The entries of DIR, and of its subdirectories down to `depth` levels (1: DIR's own
/// entries), that are symbolic links whose target (the whole chain followed) lies
/// outside DIR, as "PATH -> TARGET". Real subdirectories are walked, links never; a
/// link to a place inside DIR is fine. Empty when DIR does not exist.
std::vector<std::string> links_out_of(const std::string& dir, int depth);

/// The refusal for the first of them: "PATH is a symbolic link to TARGET, out of the
/// WHAT DIR: ...". `what` is "run directory" or "campaign root".
std::string links_out_refusal(const std::vector<std::string>& links, const std::string& what,
                              const std::string& dir);

} // namespace mixsph::io
