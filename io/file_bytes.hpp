#pragma once
// Reading a whole file, with the reason when it cannot be read: every reader of a
// config, manifest, checkpoint checksum or queue record says why, the same way.
#include <optional>
#include <string>

namespace mixsph::io {

/// The file's bytes; nullopt when it cannot be read, with `why` (when given) set to the
/// system's reason or "it is a directory".
std::optional<std::string> read_file_bytes(const std::string& path, std::string* why = nullptr);

} // namespace mixsph::io
