#include "jobs/case_record.hpp"

#include "io/campaign_layout.hpp"
#include "io/sha256.hpp"
#include "jobs/json_file.hpp"
#include "mixsph/build_info.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace mixsph::jobs {

const char* outcome_name(Outcome o) {
    switch (o) {
    case Outcome::Done:
        return "done";
    case Outcome::BadInput:
        return "bad_input";
    case Outcome::PhysicsFailure:
        return "physics_failure";
    case Outcome::Interrupted:
        return "interrupted";
    case Outcome::InternalError:
        return "internal_error";
    case Outcome::Killed:
        return "killed";
    case Outcome::Busy:
        return "busy";
    }
    return "?";
}

Outcome classify_exit(int status, bool stop_requested_by_queue) {
    if (WIFEXITED(status)) {
        switch (WEXITSTATUS(status)) {
        case 0:
            return Outcome::Done;
        case 2:
            return Outcome::BadInput;
        case 3:
            return Outcome::Interrupted;
        case 4:
            return Outcome::PhysicsFailure;
        case 5:
            return Outcome::Busy;
        default:
            return Outcome::InternalError;
        }
    }
    if (WIFSIGNALED(status)) {
        const int s = WTERMSIG(status);
        if (s == SIGSEGV || s == SIGABRT || s == SIGBUS || s == SIGFPE || s == SIGILL)
            return Outcome::InternalError;
        return stop_requested_by_queue ? Outcome::Interrupted : Outcome::Killed;
    }
    return Outcome::InternalError;
}

CaseRecord new_record(const Manifest& m, const ResolvedCase& c) {
    CaseRecord r;
    r.campaign = m.campaign;
    r.name = c.spec.name;
    r.id = c.id;
    r.manifest_path = fs::absolute(m.path).string();
    r.manifest_sha256 = m.sha256;
    r.config_sha256 = io::sha256_hex(c.config_yaml);
    r.version = build::kVersion;
    r.git_revision = build::kGitRevision;
    r.parameters = c.spec.parameters;
    return r;
}

namespace {
std::string record_path(const std::string& case_dir) {
    return (fs::path(case_dir) / io::kCaseRecordFile).string();
}
} // namespace

std::vector<RecordedCase> recorded_cases(const std::string& root) {
    std::error_code ec;
    std::vector<std::filesystem::path> dirs;
    for (const auto& e : std::filesystem::directory_iterator(root, ec))
        if (e.is_directory(ec)) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    std::vector<RecordedCase> found;
    for (const auto& d : dirs)
        if (const auto j = read_json_file(record_path(d.string())); j && j->contains("id"))
            if (const auto& id = (*j)["id"]; id.is_string()) found.push_back({d.string(), id});
    return found;
}

bool read_record(const std::string& case_dir, CaseRecord& r) {
    const auto parsed = read_json_file(record_path(case_dir));
    if (!parsed) return false;
    try {
        const auto& j = *parsed;
        r.campaign = j.at("campaign");
        r.name = j.at("name");
        r.id = j.at("id");
        r.manifest_path = j.value("manifest_path", "");
        r.manifest_sha256 = j.value("manifest_sha256", "");
        r.config_sha256 = j.value("config_sha256", "");
        r.version = j.value("version", "");
        r.git_revision = j.value("git_revision", "");
        r.parameters = j.value("parameters", std::map<std::string, std::string>{});
        r.retries_used = j.value("retries_used", 0);
        r.final_state = j.value("final_state", "");
        r.message = j.value("message", "");
        r.not_before = j.value("not_before", 0.0);
        r.attempts.clear();
        for (const auto& a : j.value("attempts", nlohmann::json::array())) {
            Attempt t;
            t.host = a.value("host", "");
            t.holder = a.value("holder", "");
            t.pid = a.value("pid", 0L);
            t.start = a.value("start", 0.0);
            t.end = a.value("end", 0.0);
            t.exit_code = a.value("exit_code", -1);
            t.signal = a.value("signal", 0);
            t.outcome = a.value("outcome", "");
            t.slurm_restart_count = a.value("slurm_restart_count", "");
            r.attempts.push_back(t);
        }
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void write_record(const std::string& case_dir, const CaseRecord& r) {
    nlohmann::json attempts = nlohmann::json::array();
    for (const auto& a : r.attempts)
        attempts.push_back({{"host", a.host},
                            {"holder", a.holder},
                            {"pid", a.pid},
                            {"start", a.start},
                            {"end", a.end},
                            {"exit_code", a.exit_code},
                            {"signal", a.signal},
                            {"outcome", a.outcome},
                            {"slurm_restart_count", a.slurm_restart_count}});
    const nlohmann::json j = {{"campaign", r.campaign},
                              {"name", r.name},
                              {"id", r.id},
                              {"manifest_path", r.manifest_path},
                              {"manifest_sha256", r.manifest_sha256},
                              {"config_sha256", r.config_sha256},
                              {"version", r.version},
                              {"git_revision", r.git_revision},
                              {"parameters", r.parameters},
                              {"retries_used", r.retries_used},
                              {"final_state", r.final_state},
                              {"message", r.message},
                              {"not_before", r.not_before},
                              {"attempts", attempts}};
    write_json_file(record_path(case_dir), j);
}

} // namespace mixsph::jobs
