#pragma once
// Crash-safe file replacement: write NAME.tmp in the same directory, fsync it, rename
// over NAME, fsync the directory. A reader sees the old file or the new, never a torn one.
#include <string>

namespace mixsph::io {

/// Throws std::runtime_error (with errno text) when any step fails; NAME is untouched then.
void write_file_atomically(const std::string& path, const std::string& content);

/// fsync a file or directory by path.
void fsync_path(const std::string& path);

/// Renames tmp over path and fsyncs the directory.
void commit_file(const std::string& tmp, const std::string& path);

/// A file found damaged is moved aside, never deleted or overwritten: PATH.damaged, or
/// PATH.damaged-K when that is taken. Returns the new path; throws when it cannot move.
std::string keep_aside_as_damaged(const std::string& path);

} // namespace mixsph::io
