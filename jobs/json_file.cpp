#include "jobs/json_file.hpp"

#include "io/atomic_file.hpp"

#include <fstream>
#include <sstream>

namespace mixsph::jobs {

std::optional<nlohmann::json> read_json_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
        return nlohmann::json::parse(ss.str());
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
    io::write_file_atomically(path, j.dump(2) + "\n");
}

} // namespace mixsph::jobs
