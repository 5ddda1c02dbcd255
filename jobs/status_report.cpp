#include "jobs/status_report.hpp"

#include "io/text_list.hpp"
#include "jobs/case_lock.hpp"
#include "jobs/case_record.hpp"
#include "jobs/case_state.hpp"
#include "runtime/progress.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace mixsph::jobs {

namespace {

/// h:mm:ss as the run's own progress line prints it; "-" when unknown.
std::string duration(double s) {
    return s < 0 ? "-" : runtime::format_duration(s);
}

/// Characters of a message the table shows (the whole message is in `--json`).
constexpr std::size_t kMessageColumn = 120;

/// A message as one cell of the table: control characters (a newline in a run's error)
/// become spaces and a long one is cut at kMessageColumn characters with "..." (whole
/// UTF-8 characters), so each case stays one row; `--json` has the whole message.
std::string message_cell(const std::string& message) {
    std::string cell;
    std::size_t chars = 0;
    for (std::size_t i = 0; i < message.size(); ++i) {
        const auto c = static_cast<unsigned char>(message[i]);
        const bool continuation = (c & 0xC0) == 0x80;
        if (!continuation && chars == kMessageColumn) return cell + "...";
        if (!continuation) ++chars;
        cell += c < 0x20 || c == 0x7F ? ' ' : static_cast<char>(c);
    }
    return cell;
}

/// Case directories under the root that no case of this manifest names: runs of settings
/// since edited, or of cases since removed. They are left as they are; status says so.
std::vector<std::string> other_case_directories(const Manifest& m) {
    std::set<fs::path> dirs;
    for (const auto& c : m.cases)
        dirs.insert(fs::path(c.dir).lexically_normal());
    std::vector<std::string> other;
    for (const auto& r : recorded_cases(m.root))
        if (!dirs.count(fs::path(r.dir).lexically_normal()))
            other.push_back(fs::path(r.dir).filename().string());
    return other;
}

} // namespace

std::string status_table(const Manifest& m) {
    const double now = epoch_seconds();
    std::string out = "campaign " + m.campaign + ": " + std::to_string(m.cases.size()) +
                      " case(s) in " + m.root + "\n";
    // the name column is as wide as the longest name (a zipped sweep's run past 40)
    int width = 40;
    for (const auto& c : m.cases)
        width = std::max(width, static_cast<int>(fs::path(c.dir).filename().string().size()));
    char line[512];
    std::snprintf(line, sizeof line, "%-*s %-11s %15s %8s %9s %8s %9s  %s\n", width, "CASE",
                  "STATE", "TIME/END (s)", "RESTARTS", "CKPT AGE", "ETA", "WALL", "MESSAGE");
    out += line;
    std::map<std::string, int> counts;
    double wall = 0, core_seconds = 0;
    for (const auto& c : m.cases) {
        const CaseView v = inspect_case(c, now);
        ++counts[v.state];
        wall += v.wall_seconds;
        core_seconds += v.wall_seconds * c.spec.policy.threads;
        char progress[64];
        std::snprintf(progress, sizeof progress, "%.3g/%.3g", v.time, v.end_time);
        // the name is at most 64 + 9 characters and the rest bounded: the line fits
        std::snprintf(line, sizeof line, "%-*s %-11s %15s %8ld %9s %8s %9s  ", width,
                      fs::path(c.dir).filename().c_str(), v.state.c_str(), progress, v.restarts,
                      duration(v.checkpoint_age).c_str(), duration(v.eta).c_str(),
                      duration(v.wall_seconds).c_str());
        out += line;
        out += message_cell(v.message) + "\n";
    }
    std::string summary;
    for (const auto& [state, n] : counts)
        summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + state;
    out += summary + "\n";
    // what a cluster's accounting will charge: each case's wall time times its threads
    char cost[160];
    std::snprintf(cost, sizeof cost,
                  "wall time of the queue's runs so far: %s, %.3g core-hours at their threads\n",
                  duration(wall).c_str(), core_seconds / 3600.0);
    out += cost;
    for (const auto& d : m.duplicates)
        out += "note: " + d + "\n";
    if (const auto other = other_case_directories(m); !other.empty())
        out += "note: " + std::to_string(other.size()) + " case director" +
               (other.size() == 1 ? "y" : "ies") + " in " + m.root +
               (other.size() == 1 ? " belongs" : " belong") +
               " to no case of this manifest (settings since changed, or cases "
               "removed; left as they are): " +
               io::joined(other) + "\n";
    return out;
}

std::string status_json(const Manifest& m) {
    const double now = epoch_seconds();
    nlohmann::ordered_json j;
    j["campaign"] = m.campaign;
    j["root"] = m.root;
    j["manifest"] = fs::absolute(m.path).string();
    j["manifest_sha256"] = m.sha256;
    j["cases"] = nlohmann::ordered_json::array();
    for (const auto& c : m.cases) {
        const CaseView v = inspect_case(c, now);
        nlohmann::ordered_json e;
        e["name"] = c.spec.name;
        e["id"] = c.id;
        e["dir"] = c.dir;
        e["state"] = v.state;
        e["time"] = v.time;
        e["end_time"] = v.end_time;
        e["restarts"] = v.restarts;
        e["attempts"] = v.attempts;
        e["retries_used"] = v.record.retries_used;
        e["checkpoint_age_seconds"] =
            v.checkpoint_age >= 0 ? nlohmann::ordered_json(v.checkpoint_age) : nullptr;
        e["eta_seconds"] = v.eta >= 0 ? nlohmann::ordered_json(v.eta) : nullptr;
        e["wall_seconds"] = v.wall_seconds;
        e["threads"] = c.spec.policy.threads;
        e["message"] = v.message;
        e["parameters"] = c.spec.parameters;
        if (v.lock)
            e["lock"] = {{"host", v.lock->host},
                         {"pid", v.lock->pid},
                         {"holder", v.lock->holder},
                         {"heartbeat_age_seconds", now - v.lock->heartbeat}};
        j["cases"].push_back(e);
    }
    j["duplicates"] = m.duplicates;
    j["other_case_directories"] = other_case_directories(m);
    return j.dump(2) + "\n";
}

} // namespace mixsph::jobs
