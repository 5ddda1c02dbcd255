#include "io/status_writer.hpp"

#include "io/atomic_file.hpp"

#include <nlohmann/json.hpp>

namespace mixsph::io {

void write_status(const std::string& path, const RunStatus& s) {
    nlohmann::ordered_json j;
    j["state"] = s.state;
    j["step"] = s.step;
    j["time"] = s.time;
    j["end_time"] = s.end_time;
    j["wall_seconds"] = s.wall_seconds;
    j["eta_seconds"] =
        s.eta_seconds >= 0 ? nlohmann::ordered_json(s.eta_seconds) : nlohmann::ordered_json();
    j["pid"] = s.pid;
    j["restarts"] = s.restarts;
    j["host"] = s.host;
    j["version"] = s.version;
    j["config_sha256"] = s.config_sha256;
    j["last_checkpoint"] = s.last_checkpoint.empty() ? nlohmann::ordered_json()
                                                     : nlohmann::ordered_json(s.last_checkpoint);
    j["message"] = s.message;
    write_file_atomically(path, j.dump(2) + "\n");
}

} // namespace mixsph::io
