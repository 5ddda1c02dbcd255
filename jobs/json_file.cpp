#include "jobs/json_file.hpp"

#include "io/atomic_file.hpp"
#include "io/file_bytes.hpp"

namespace mixsph::jobs {

std::optional<nlohmann::json> read_json_file(const std::string& path) {
    const auto text = io::read_file_bytes(path);
    if (!text) return std::nullopt;
    try {
        return nlohmann::json::parse(*text);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
    io::write_file_atomically(path, j.dump(2) + "\n");
}

} // namespace mixsph::jobs
