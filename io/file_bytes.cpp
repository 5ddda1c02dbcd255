#include "io/file_bytes.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mixsph::io {

std::optional<std::string> read_file_bytes(const std::string& path, std::string* why) {
    std::error_code ec;
    // a directory opens as a stream on Linux and then reads as empty
    if (std::filesystem::is_directory(path, ec)) {
        if (why) *why = "it is a directory";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (why) *why = std::strerror(errno);
        return std::nullopt;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace mixsph::io
