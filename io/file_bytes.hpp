#pragma once
// Reading a whole file, with the reason when it cannot be read: every reader of a
// config, manifest, checkpoint checksum or queue record says why, the same way.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace mixsph::io {

/// The most a config or a manifest may hold (the shipped ones are a few KB).
inline constexpr std::size_t kTextInputLimit = std::size_t{1} << 20;

/// The file's bytes; nullopt when it cannot be read, with `why` (when given) set to the
/// system's reason, "it is a directory", "it is a FIFO, not a regular file" (a FIFO or a
/// device is refused rather than read: it would block, or never end), or that it is
/// larger than `limit` bytes.
std::optional<std::string> read_file_bytes(const std::string& path, std::string* why = nullptr,
                                           std::size_t limit = SIZE_MAX);

} // namespace mixsph::io
