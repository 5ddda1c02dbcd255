#pragma once
// `mixsph inspect FILE.h5`: what a checkpoint or frame holds, after checking every
// attribute, dataset type and dimension, and a checkpoint's SHA-256 sidecar: one without
// it is shown but refused as not usable, since a resume skips it.
#include <string>

namespace mixsph::runtime {
/// Prints a summary to stdout; returns 0, or 2 with a message on stderr for a damaged,
/// truncated or foreign file.
int inspect_command(const std::string& path);
} // namespace mixsph::runtime
