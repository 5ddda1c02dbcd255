#pragma once
#include <string>

namespace mixsph::io {
/// Lower-case hex SHA-256 of bytes (OpenSSL's implementation).
std::string sha256_hex(const std::string& bytes);
} // namespace mixsph::io
