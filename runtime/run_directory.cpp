#include "runtime/run_directory.hpp"

#include "io/links_out.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mixsph::runtime {

namespace {
/// The first line of every config.yaml mixsph writes (Config::canonical_yaml), since the
/// first version: what tells a run's resolved config from a user's own config.yaml.
constexpr const char* kResolvedConfigHeader = "# mixsph resolved config";

bool is_resolved_config(const fs::path& p) {
    std::ifstream in(p);
    std::string first;
    std::getline(in, first);
    return first.rfind(kResolvedConfigHeader, 0) == 0;
}
} // namespace

bool holds_run(const std::string& dir) {
    // a run killed before its first status.json still has its resolved config
    return fs::exists(fs::path(dir) / "status.json") ||
           (fs::exists(fs::path(dir) / "config.yaml") &&
            is_resolved_config(fs::path(dir) / "config.yaml"));
}

std::vector<std::string> files_a_run_would_replace(const std::string& dir) {
    std::vector<std::string> found;
    if (holds_run(dir)) return found;
    for (const char* name : {"config.yaml", "status.json", "log.txt", "series.csv", "frames.xdmf",
                             "frames", "checkpoints"})
        if (fs::exists(fs::path(dir) / name)) found.emplace_back(name);
    return found;
}

std::string links_out_of_run_directory(const std::string& dir) {
    const auto links = io::links_out_of(dir, 2); // DIR's entries, frames/*, checkpoints/*
    return links.empty() ? std::string() : io::links_out_refusal(links, "run directory", dir);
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
