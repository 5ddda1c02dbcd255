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

bool is_empty_directory(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec) && fs::is_empty(p, ec) && !ec;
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
                             "frames", "checkpoints"}) {
        const fs::path p = fs::path(dir) / name;
        std::error_code ec;
        if (!fs::exists(p, ec)) continue;
        if ((std::string(name) == "frames" || std::string(name) == "checkpoints") &&
            !fs::is_symlink(fs::symlink_status(p, ec)) && is_empty_directory(p))
            continue;
        found.emplace_back(name);
    }
    return found;
}

bool holds_only_an_unstarted_run(const std::string& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (n == ".lock" || n == "config.yaml.tmp") continue;
        if ((n == "frames" || n == "checkpoints") && !e.is_symlink(ec) &&
            is_empty_directory(e.path()))
            continue;
        return false;
    }
    return !ec || ec == std::errc::no_such_file_or_directory;
}

std::string links_out_of_run_directory(const std::string& dir) {
    const auto links = io::links_out_of(dir, 2); // DIR's entries, frames/*, checkpoints/*
    return links.empty() ? std::string() : io::links_out_refusal(links, "run directory", dir);
}

std::string create_run_directory(const std::string& dir, bool fresh) {
    std::string moved;
    if (fresh && fs::exists(dir) && !holds_only_an_unstarted_run(dir)) {
        char stamp[32];
        const std::time_t now = std::time(nullptr);
        std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", std::localtime(&now));
        moved = dir + ".old-" + stamp;
        for (int k = 1; fs::exists(moved); ++k)
            moved = dir + ".old-" + stamp + "-" + std::to_string(k);
        fs::rename(dir, moved);
    }
    std::error_code ec;
    fs::create_directories(fs::path(dir), ec);
    if (ec) throw std::runtime_error("cannot create run directory " + dir + ": " + ec.message());
    return moved;
}

} // namespace mixsph::runtime
