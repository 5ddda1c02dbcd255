#include "jobs/status_report.hpp"

#include "jobs/case_lock.hpp"
#include "jobs/case_state.hpp"
#include "runtime/progress.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace mixsph::jobs {

namespace {

/// h:mm:ss as the run's own progress line prints it; "-" when unknown.
std::string duration(double s) {
    return s < 0 ? "-" : runtime::format_duration(s);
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
        std::snprintf(line, sizeof line, "%-*s %-11s %15s %8ld %9s %8s %9s  %s\n", width,
                      fs::path(c.dir).filename().c_str(), v.state.c_str(), progress, v.restarts,
                      duration(v.checkpoint_age).c_str(), duration(v.eta).c_str(),
                      duration(v.wall_seconds).c_str(), v.message.c_str());
        out += line;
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
    return j.dump(2) + "\n";
}

} // namespace mixsph::jobs
