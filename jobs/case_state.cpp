#include "jobs/case_state.hpp"

#include "io/atomic_file.hpp"
#include "io/campaign_layout.hpp"
#include "io/case_config.hpp"
#include "io/file_bytes.hpp"
#include "jobs/json_file.hpp"
#include "runtime/case_plan.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mixsph::jobs {

std::string case_config_path(const ResolvedCase& c) {
    return (fs::path(c.dir) / io::kCaseConfigFile).string();
}
std::string case_run_dir(const ResolvedCase& c) {
    return (fs::path(c.dir) / io::kCaseRunDir).string();
}

namespace {

double file_age(const std::string& path, double now) {
    std::error_code ec;
    const auto t = fs::last_write_time(path, ec);
    if (ec) return -1;
    // file_clock and system_clock share the epoch on libstdc++ only after conversion
    const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
    return now - std::chrono::duration<double>(sys.time_since_epoch()).count();
}

std::optional<nlohmann::json> read_run_status(const ResolvedCase& c) {
    return read_json_file((fs::path(case_run_dir(c)) / "status.json").string());
}

} // namespace

std::string run_message(const ResolvedCase& c) {
    const auto s = read_run_status(c);
    return s ? s->value("message", std::string()) : std::string();
}

bool short_of_its_end(const ResolvedCase& c, long step) {
    return step < runtime::steps_to(c.end_time, c.dt); // the rule the run stops by
}

bool runs_further(const ResolvedCase& c) {
    CaseRecord rec;
    if (!read_record(c.dir, rec) || rec.final_state != "done") return false;
    const auto status = read_run_status(c);
    return status && short_of_its_end(c, status->value("step", 0L));
}

CaseView inspect_case(const ResolvedCase& c, double now) {
    CaseView v;
    v.end_time = c.end_time;
    v.has_record = read_record(c.dir, v.record);
    v.attempts = static_cast<int>(v.record.attempts.size());
    for (const auto& a : v.record.attempts)
        if (a.end > a.start) v.wall_seconds += a.end - a.start;
    std::string run_state, run_message;
    const auto status = read_run_status(c);
    if (const auto& s = status) {
        v.time = s->value("time", 0.0);
        v.restarts = s->value("restarts", 0L);
        run_state = s->value("state", "");
        run_message = s->value("message", "");
        if ((*s)["eta_seconds"].is_number()) v.eta = (*s)["eta_seconds"].get<double>();
        if ((*s)["last_checkpoint"].is_string())
            v.checkpoint_age = file_age((*s)["last_checkpoint"].get<std::string>(), now);
    }
    v.lock = read_lock(c.dir);
    const bool live = v.lock && lock_is_live(*v.lock, now, kStaleLockSeconds);
    if (live) {
        if (v.attempts > 0 && v.record.attempts.back().end == 0)
            v.wall_seconds += std::max(now - v.record.attempts.back().start, 0.0);
        v.state = "running";
        v.message =
            "by " + v.lock->holder + ", pid " + std::to_string(v.lock->pid) + " on " + v.lock->host;
        return v;
    }
    if (v.has_record && v.record.final_state == "done") {
        if (!status || !short_of_its_end(c, status->value("step", 0L))) {
            v.state = "done";
            v.eta = 0;
            return v;
        }
        v.state = "pending";
        v.eta = -1;
        std::ostringstream m;
        m << "done to " << v.time << " s; the manifest ends at " << c.end_time
          << " s: it resumes from its last checkpoint";
        v.message = m.str();
        return v;
    }
    if (v.has_record && v.record.final_state == "failed") {
        v.state = "failed";
        v.eta = -1;
        v.message = v.record.message;
        return v;
    }
    v.eta = -1;
    const bool died =
        v.has_record && !v.record.attempts.empty() && v.record.attempts.back().end == 0;
    if (v.lock || died) {
        v.state = "lost";
        v.message = !v.lock ? "its runner died; the next runner resumes it"
                    : !v.lock->readable
                        ? "its lock file could not be read; the next runner takes it over"
                        : "its runner (pid " + std::to_string(v.lock->pid) + " on " + v.lock->host +
                              ", heartbeat " + heartbeat_age(*v.lock, now) +
                              ") is gone; the next runner takes it over";
        return v;
    }
    if (run_state == "interrupted") {
        v.state = "interrupted";
        v.message = run_message;
        return v;
    }
    v.state = "pending";
    if (v.has_record && !v.record.message.empty()) v.message = v.record.message;
    return v;
}

std::vector<std::string> sync_case_config(const ResolvedCase& c) {
    const std::string path = case_config_path(c);
    if (!fs::exists(path)) {
        io::write_file_atomically(path, c.config_yaml);
        return {};
    }
    const auto stored_text = io::read_file_bytes(path);
    if (!stored_text || *stored_text == c.config_yaml) return {};
    const io::Config stored = io::read_config_text(*stored_text, path, {});
    const io::Config now = io::read_config_text(c.config_yaml, c.spec.name, {});
    if (!now.errors.empty()) return {};
    if (!stored.errors.empty()) {
        // the queue wrote it from the manifest, which still says what it was: written
        // again, the unreadable one kept beside it (a hand edit is not lost)
        const std::string aside = io::keep_aside_as_damaged(path);
        io::write_file_atomically(path, c.config_yaml);
        return {"it could not be read (" + stored.errors.front().format() + "); kept as " +
                fs::path(aside).filename().string() + " and written again from the manifest"};
    }
    const io::ConfigDrift drift = io::config_drift(stored, now);
    if (!drift.refused.empty() || drift.allowed.empty()) return {};
    io::write_file_atomically(path, c.config_yaml);
    return drift.allowed;
}

} // namespace mixsph::jobs
