#pragma once
// `mixsph inspect FILE.h5`: what a checkpoint or frame holds, after checking every
// attribute, dataset type and dimension, and a checkpoint's SHA-256 sidecar: one without
// it is shown but refused as not usable, since a resume skips it.
#include <string>

namespace mixsph::runtime {
/// Prints a summary to stdout; returns 0, or 2 with a message on stderr for a damaged,
/// truncated or foreign file. A directory holding a symbolic link that leads out of it,
/// where inspect would read (in it, its checkpoints/, a campaign case's run/), is refused
/// unless `follow_symlinks`, as `mixsph run` refuses it; a file named is read as named.
int inspect_command(const std::string& path, bool follow_symlinks);
} // namespace mixsph::runtime
