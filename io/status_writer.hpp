#pragma once
// DIR/status.json (docs/outputs.md): the small file a person, a script or the job queue reads
// to know how a run is doing. Replaced atomically at every update.
#include <cstdint>
#include <string>

namespace mixsph::io {

struct RunStatus {
    std::string state; ///< running | finished | interrupted | failed
    std::int64_t step = 0;
    double time = 0, end_time = 0;
    double wall_seconds = 0;
    double eta_seconds = -1; ///< < 0: unknown
    long pid = 0;
    std::int64_t restarts = 0;
    std::string host, version, config_sha256, last_checkpoint, message;
};

void write_status(const std::string& path, const RunStatus& s);

} // namespace mixsph::io
