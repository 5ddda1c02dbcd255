#include "runtime/resume.hpp"

#include "io/atomic_file.hpp"
#include "io/frame_writer.hpp"
#include "io/sha256.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace mixsph::runtime {

ResumeSearch find_resume_point(const CheckpointStore& store) {
    ResumeSearch out;
    const auto paths = store.list();
    out.candidates = paths.size();
    for (const auto& path : paths) {
        const std::string why = store.check_sum(path);
        if (!why.empty()) {
            out.skipped.push_back(path + ": " + why);
            continue;
        }
        try {
            ResumePoint rp;
            rp.path = path;
            std::vector<io::PhaseRef> phases = rp.state.phases();
            rp.meta =
                io::read_checkpoint_file(path, phases, [&](const std::string& name, std::size_t n) {
                    rp.state.resize_phase(name, n);
                });
            rp.state.integrator = {rp.meta.time, rp.meta.step, rp.meta.rates_valid};
            if (!rp.meta.rates_valid) throw io::CheckpointError(path + ": rates not valid");
            out.point = std::move(rp);
            return out;
        } catch (const std::exception& e) {
            out.skipped.push_back(path + ": " + e.what());
        }
    }
    return out;
}

namespace {
std::int64_t file_size(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? static_cast<std::int64_t>(st.st_size) : -1;
}
} // namespace

std::vector<std::string> cut_back_outputs(const RunDirectory& dir, const io::CheckpointMeta& meta) {
    std::vector<std::string> removed;
    for (const auto& [name, bytes] :
         {std::pair<std::string, std::int64_t>{"series.csv", meta.series_bytes},
          {"log.txt", meta.log_bytes}}) {
        const std::string p = dir.path(name);
        const auto size = file_size(p);
        if (name == "series.csv" && size >= 0 && size < bytes) {
            // shorter than when the checkpoint was written: cut or damaged from outside.
            // Its whole rows stay; appending to a cut row would glue two rows into one.
            const std::string aside = io::keep_aside_as_damaged(p);
            std::ifstream in(aside, std::ios::binary);
            const std::string text((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
            const auto whole = text.rfind('\n');
            if (whole != std::string::npos) io::write_file_atomically(p, text.substr(0, whole + 1));
            removed.push_back(name + ": " + std::to_string(bytes - size) +
                              " bytes shorter than at the checkpoint (damaged); kept as " +
                              fs::path(aside).filename().string() +
                              ", its whole rows kept, the rows since missing");
            continue;
        }
        if (size > bytes) {
            fs::resize_file(p, static_cast<std::uintmax_t>(bytes));
            removed.push_back(name + ": " + std::to_string(size - bytes) +
                              " bytes after the checkpoint");
        }
    }
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir.path("frames"), ec)) {
        const std::string n = e.path().filename().string();
        bool drop =
            n == "diagnostic.h5" || (n.size() > 3 && n.compare(n.size() - 4, 4, ".tmp") == 0);
        if (n.rfind("frame_", 0) == 0 && n.size() == 15) {
            const long long k = std::atoll(n.substr(6, 6).c_str());
            drop = drop || k >= meta.frames_written;
        }
        if (drop) {
            fs::remove(e.path(), ec);
            removed.push_back("frames/" + n);
        }
    }
    return removed;
}

std::vector<std::string> clear_for_start_over(const RunDirectory& dir) {
    std::vector<std::string> removed;
    std::error_code ec;
    // status.json first: naming a checkpoint that is gone, it would refuse the next run
    if (fs::remove(dir.path("status.json"), ec)) removed.push_back("status.json");
    if (fs::is_directory(dir.path("checkpoints"), ec))
        for (const auto& path : CheckpointStore(dir.path("checkpoints"), 1).list()) {
            fs::remove(path + ".sha256", ec);
            if (fs::remove(path, ec))
                removed.push_back("checkpoints/" + fs::path(path).filename().string());
        }
    io::CheckpointMeta zero; // no frames, no series rows; the log is kept whole
    zero.log_bytes = std::numeric_limits<std::int64_t>::max();
    for (auto& r : cut_back_outputs(dir, zero))
        removed.push_back(std::move(r));
    fs::remove(dir.path("series.csv"), ec); // its header too: the new run writes it again
    if (fs::remove(dir.path(io::kWallsFile), ec)) removed.push_back(io::kWallsFile);
    return removed;
}

std::string restore_run_config(const RunDirectory& dir) {
    for (const auto& path : CheckpointStore(dir.path("checkpoints"), 1).list()) {
        io::CheckpointMeta m;
        try {
            m = io::read_checkpoint_meta(path);
        } catch (const std::exception&) {
            continue; // a damaged checkpoint: an older one may hold it
        }
        if (m.config_yaml.empty() || io::sha256_hex(m.config_yaml) != m.config_sha256) continue;
        if (fs::exists(dir.path("config.yaml"))) io::keep_aside_as_damaged(dir.path("config.yaml"));
        io::write_file_atomically(dir.path("config.yaml"), m.config_yaml);
        return path;
    }
    return "";
}

std::string checkpoint_named_by_status(const RunDirectory& dir) {
    std::ifstream in(dir.path("status.json"));
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("last_checkpoint")) return "";
    return j["last_checkpoint"].is_string() ? j["last_checkpoint"].get<std::string>() : "";
}

} // namespace mixsph::runtime
