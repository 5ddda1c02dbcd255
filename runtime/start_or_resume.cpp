#include "runtime/start_or_resume.hpp"

#include "io/config.hpp"
#include "io/text_list.hpp"
#include "runtime/checkpoint_store.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace mixsph::runtime {

namespace {

RunStart refused(RunStart start, ExitCode code) {
    start.action = StartAction::kRefuse;
    start.refusal = code;
    start.lock.reset();
    return start;
}

/// No checkpoint to continue from but the one at t = 0, and none later ever named by
/// status.json: the run failed or stopped at its start (out of memory building the case or
/// in its first steps, a physics failure before its second checkpoint, a kill), and a
/// resume would start it from t = 0 all the same; starting it again loses nothing. (A
/// checkpoint at t = 0 holds the state the config builds, nothing computed.)
bool nothing_to_resume(const RunDirectory& dir) {
    const auto at_start = [](const std::string& path) {
        return std::filesystem::path(path).filename() == checkpoint_name(0);
    };
    std::error_code ec;
    if (std::filesystem::exists(dir.path("checkpoints"), ec))
        for (const auto& p : CheckpointStore(dir.path("checkpoints"), 1).list())
            if (!at_start(p)) return false;
    const std::string named = checkpoint_named_by_status(dir);
    return named.empty() || at_start(named);
}

/// `dir` holds a run and no --fresh: resume it, start it over at t = 0, or refuse. The
/// lock is held.
RunStart resume_or_refuse(const io::CaseConfig& cc, const RunDirectory& dir, RunStart start,
                          std::ostream& say) {
    auto& notes = start.notes;
    io::Config stored = io::read_config(dir.path("config.yaml"), {});
    if (!stored.errors.empty()) {
        const bool there = std::filesystem::exists(dir.path("config.yaml"));
        if (const std::string from = restore_run_config(dir); !from.empty()) {
            const std::string why =
                there ? stored.errors.front().format() : std::string("it is missing");
            say << "mixsph: " << dir.path("config.yaml") << " could not be read (" << why
                << "); restored from " << from
                << (there ? ", the damaged copy kept as config.yaml.damaged" : "") << "\n";
            notes.push_back("config.yaml could not be read (" + why + "); restored from " + from);
            stored = io::read_config(dir.path("config.yaml"), {});
        }
    }
    if (!stored.errors.empty()) {
        say << "mixsph: " << dir.path("config.yaml") << " cannot be read back:\n";
        for (const auto& e : stored.errors)
            say << "  " << e.format() << "\n";
        return refused(std::move(start), kBadInput);
    }
    const io::ConfigDrift drift = io::config_drift(stored, cc.config);
    if (!drift.refused.empty() && nothing_to_resume(dir)) {
        // failed or stopped at its start: the corrected config starts it again from t = 0
        for (const auto& d : drift.refused)
            notes.push_back("changed before any checkpoint after t = 0: " + d);
        notes.push_back("the config differs from the one " + dir.root +
                        " was started with, and no checkpoint after t = 0 was written: "
                        "starting again from t = 0 with the new config");
        start.action = StartAction::kStartOverAtZero;
        return start;
    }
    if (!drift.refused.empty()) {
        say << "mixsph: the config differs from the one " << dir.root
            << " was run with, in keys that cannot change on restart:\n";
        for (const auto& d : drift.refused)
            say << "  " << d << "\n";
        say << "Run with the original config (" << dir.path("config.yaml")
            << "), or start a new run with --fresh or another --out.\n";
        return refused(std::move(start), kBadInput);
    }
    for (const auto& d : drift.allowed)
        notes.push_back("changed on restart: " + d);
    const CheckpointStore store(dir.path("checkpoints"), cc.run.checkpoint_keep);
    ResumeSearch found = find_resume_point(store);
    for (const auto& s : found.skipped) {
        say << "mixsph: skipping damaged checkpoint " << s << "\n";
        notes.push_back("skipped damaged checkpoint " + s);
    }
    if (found.point) {
        start.action = StartAction::kResume;
        start.point = std::move(found.point);
        return start;
    }
    if (found.candidates > 0) {
        // every one without its checksum file: copied without them, most likely
        const bool sums_missing =
            !found.skipped.empty() &&
            std::all_of(found.skipped.begin(), found.skipped.end(), [](const auto& s) {
                return s.find(".sha256 is missing") != std::string::npos;
            });
        say << "mixsph: " << dir.root << " holds " << found.candidates
            << " checkpoint(s) and none is usable; refusing to start over silently. "
            << (sums_missing ? "If they were copied here without their .sha256 "
                               "files, copy those too. "
                             : "")
            << "Use --fresh to start again (the old run is kept).\n";
        return refused(std::move(start), kBadInput);
    }
    // checkpoints/ emptied or deleted since (to free the disk?): starting again would
    // delete every frame the run has written before it wrote them again
    if (const std::string named = checkpoint_named_by_status(dir); !named.empty()) {
        say << "mixsph: " << dir.root << ": its checkpoints are gone (status.json "
            << "names " << named << ", and checkpoints/ holds none), so the run "
            << "cannot be continued; its frames and series are left as they are. "
               "Use --fresh to run it again from t = 0 (the old run is kept).\n";
        return refused(std::move(start), kBadInput);
    }
    notes.push_back("no checkpoint was written before the run stopped: starting again from t = 0");
    start.action = StartAction::kStartOverAtZero;
    return start;
}

} // namespace

std::optional<RunLock> lock_for_run(const RunDirectory& dir, std::vector<std::string>& notes,
                                    std::ostream& say) {
    std::string holder, warning;
    std::optional<RunLock> lock = RunLock::acquire(dir.root, holder, warning);
    if (!warning.empty()) notes.push_back(warning);
    if (!lock)
        say << "mixsph: " << dir.root << " is in use by another mixsph run (" << holder
            << "); nothing was changed: run it again once that one ends\n";
    return lock;
}

RunStart start_or_resume(const io::CaseConfig& cc, const RunDirectory& dir, bool fresh,
                         std::ostream& say) {
    RunStart start;
    const auto refuse_clash = [&](const std::vector<std::string>& clash) {
        say << "mixsph: " << dir.root << " is not a run directory but holds " << io::joined(clash)
            << ", which a run would overwrite; nothing was written. Use another --out, "
               "or --fresh to move "
            << dir.root << " aside first.\n";
        return refused(std::move(start), kBadInput);
    };
    // refused before anything is written, the lock file included
    if (const auto clash = files_a_run_would_replace(dir.root); !clash.empty() && !fresh)
        return refuse_clash(clash);
    for (const auto& w : cc.warnings)
        start.notes.push_back(w.format());
    try {
        // the directory, then at once its lock, and only then anything else: a second run
        // started beside this one finds it locked (busy), never half made
        std::error_code ec;
        if (!std::filesystem::is_directory(dir.root)) {
            std::filesystem::create_directories(dir.root, ec);
            if (ec && !std::filesystem::is_directory(dir.root))
                throw std::runtime_error("cannot create run directory " + dir.root + ": " +
                                         ec.message());
        }
        start.lock = lock_for_run(dir, start.notes, say);
        if (!start.lock) return refused(std::move(start), kBusy);
    } catch (const std::exception& e) {
        say << "mixsph: " << e.what() << "\n";
        return refused(std::move(start), kBadInput);
    }
    // looked at again under the lock: what another run did before it let go counts
    if (const auto clash = files_a_run_would_replace(dir.root); !clash.empty() && !fresh)
        return refuse_clash(clash);
    if (holds_run(dir.root) && !fresh) return resume_or_refuse(cc, dir, std::move(start), say);
    start.action = StartAction::kStartNew;
    return start;
}

} // namespace mixsph::runtime
