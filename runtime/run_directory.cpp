#include "runtime/run_directory.hpp"

#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mixsph::runtime {

bool holds_run(const std::string& dir) {
    return fs::exists(fs::path(dir) / "config.yaml") || fs::exists(fs::path(dir) / "status.json");
}

std::string create_run_directory(const std::string& dir, bool fresh) {
    std::string moved;
    if (fresh && fs::exists(dir) && !fs::is_empty(dir)) {
        char stamp[32];
        const std::time_t now = std::time(nullptr);
        std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", std::localtime(&now));
        moved = dir + ".old-" + stamp;
        for (int k = 1; fs::exists(moved); ++k)
            moved = dir + ".old-" + stamp + "-" + std::to_string(k);
        fs::rename(dir, moved);
    }
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "frames", ec);
    if (ec) throw std::runtime_error("cannot create run directory " + dir + ": " + ec.message());
    return moved;
}

} // namespace mixsph::runtime
