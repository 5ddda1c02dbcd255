#include "runtime/runner.hpp"

#include "core/case_builder.hpp"
#include "core/diagnostics.hpp"
#include "core/output_fields.hpp"
#include "core/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/case_config.hpp"
#include "io/frame_writer.hpp"
#include "io/hdf5_handle.hpp"
#include "io/series_writer.hpp"
#include "io/sha256.hpp"
#include "io/status_writer.hpp"
#include "mixsph/build_info.hpp"
#include "os/host_name.hpp"
#include "os/machine_load.hpp"
#include "os/signals.hpp"
#include "runtime/case_plan.hpp"
#include "runtime/checkpoint_store.hpp"
#include "runtime/progress.hpp"
#include "runtime/resume.hpp"
#include "runtime/run_directory.hpp"
#include "runtime/start_or_resume.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <omp.h>
#include <optional>
#include <sys/stat.h>
#include <unistd.h>

namespace mixsph::runtime {

namespace {

double wall_clock() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& log_path) {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_path, false);
    auto log = std::make_shared<spdlog::logger>("run", spdlog::sinks_init_list{console, file});
    log->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
    log->flush_on(spdlog::level::warn);
    return log;
}

const std::vector<std::string> kSeriesColumns = {"time",
                                                 "step",
                                                 "kinetic_energy_water",
                                                 "max_speed_water",
                                                 "water_front",
                                                 "water_max_height",
                                                 "kinetic_energy_soil",
                                                 "max_speed_soil",
                                                 "soil_front",
                                                 "soil_max_height"};

/// What to say when an allocation failed: the case did not fit the memory this process
/// may use. `particles` 0: not known yet (the case was being built).
std::string out_of_memory_message(std::size_t particles) {
    std::string m = "out of memory";
    if (particles > 0)
        m += " with " + std::to_string(particles) + " particles (about " +
             std::to_string((particles + 999) / 1000) + " MB at mixsph's ~1 KB a particle, " +
             "docs/performance.md)";
    return m + ": the case needs more memory than this process may use. Use a coarser "
               "resolution.dx, or give the process more memory (ulimit -v, the job's memory "
               "request); the run directory and its checkpoints are as they were";
}

std::int64_t file_size_synced(const std::string& path) {
    io::fsync_path(path);
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? static_cast<std::int64_t>(st.st_size) : 0;
}

/// The loop state that is not physics: schedules, output bookkeeping, timing.
class Runner {
  public:
    Runner(const io::CaseConfig& cc, const RunOptions& opt, const RunDirectory& dir,
           std::shared_ptr<spdlog::logger> log, std::optional<ResumePoint> resume)
        : cc_(cc), dir_(dir), log_(std::move(log)),
          sim_(cc.sim, resume ? std::move(resume->state) : build_case(cc.sim), domain_grid(cc.sim)),
          series_(dir.path("series.csv"), kSeriesColumns),
          store_(dir.path("checkpoints"), cc.run.checkpoint_keep) {
        config_sha_ = io::sha256_hex(cc.config.canonical_yaml());
        status_.pid = static_cast<long>(::getpid());
        status_.host = os::host_name();
        status_.version = std::string(build::kVersion) + "+" + build::kGitRevision;
        status_.config_sha256 = config_sha_;
        about_ = {build::kVersion,
                  build::kGitRevision,
                  cc.config.canonical_yaml(),
                  config_sha_,
                  cc.sim.resolution.dx,
                  cc.sim.h(),
                  2};
        status_.end_time = cc.run.end_time;
        max_wall_ = opt.max_wall_seconds > 0 ? opt.max_wall_seconds : cc.run.max_wall_seconds;
        if (resume) {
            resumed_ = true;
            meta_ = resume->meta;
            last_checkpoint_ = resume->path;
            // until a new one is written, the one resumed from is the last good one
            status_.last_checkpoint = last_checkpoint_;
        }
    }

    int run() {
        try {
            return run_steps();
        } catch (const std::bad_alloc&) {
            // thrown where the step grows a list (RegionGuard carries it out of the region)
            const auto& s = sim_.state();
            const std::string msg = out_of_memory_message(s.water.n + s.soil.n + s.walls.n);
            log_->critical("{}", msg);
            try {
                update_status("failed", msg, -1);
            } catch (const std::exception&) { // no memory even for that: the log has it
            }
            return kInternalError;
        }
    }

  private:
    int run_steps() {
        const auto& w = sim_.state().water;
        t_start_ = wall_clock();
        last_load_check_ = t_start_; // the start was checked by run_command
        const NumericsParams& num = sim_.params().numerics;
        const std::string water_step =
            num.substeps > 1 ? fmt::format(" (the soil's; the water's {} dt = {:.3g} s)",
                                           num.substeps, num.water_dt())
                             : "";
        log_->info("case {} ({}): {} water, {} soil, {} wall particles, dt = {:.3g} s{}, end = {} "
                   "s, {} thread(s)",
                   cc_.run.name, cc_.config.text("case"), w.n, sim_.state().soil.n,
                   sim_.state().walls.n, num.dt, water_step, cc_.run.end_time,
                   omp_get_max_threads());
        if (resumed_) {
            const StepHealth h = sim_.resume();
            if (!h.ok()) return physics_failure(h);
            ++meta_.restarts;
            if (!output_or_fail([this] { rebuild_frame_index(); })) return kInternalError;
        } else {
            const StepHealth h = sim_.prepare();
            if (!h.ok()) return physics_failure(h);
            meta_.next_output_time = 0;
            meta_.next_checkpoint_time = cc_.run.checkpoint_every;
            if (!output_or_fail()) return kInternalError;
            // a checkpoint at t = 0 measures the write time for --max-wall and makes
            // even an early kill resumable
            if (!checkpoint("start")) return kInternalError;
        }
        status_.restarts = meta_.restarts;
        ProgressMeter meter(sim_.state().integrator.time, cc_.run.end_time,
                            sim_.state().integrator.step, t_start_);
        update_status("running", "", -1);
        const double dt = sim_.params().numerics.water_dt();
        // the last step may overshoot end_time by less than dt/2 (fixed dt)
        const std::int64_t last_step = steps_to(cc_.run.end_time, dt);
        const std::int64_t first_step = sim_.state().integrator.step;
        double wall_last_checkpoint = wall_clock();
        while (sim_.state().integrator.step < last_step) {
            const StepHealth h = sim_.step();
            if (!h.ok()) return physics_failure(h);
            const double t = sim_.state().integrator.time;
            const std::int64_t step = sim_.state().integrator.step;
            const double now = wall_clock();
            if (t >= meta_.next_output_time - 0.5 * dt) {
                if (!output_or_fail()) return kInternalError;
                update_status("running", "", meter.eta_seconds(t));
            }
            const bool by_time = t >= meta_.next_checkpoint_time - 0.5 * dt;
            const bool by_steps =
                cc_.run.checkpoint_every_steps > 0 && step % cc_.run.checkpoint_every_steps == 0;
            const bool by_wall =
                cc_.run.checkpoint_every_wall_minutes > 0 &&
                now - wall_last_checkpoint >= 60 * cc_.run.checkpoint_every_wall_minutes;
            if ((by_time || by_steps || by_wall) && step < last_step) {
                if (!checkpoint("cadence")) return kInternalError;
                wall_last_checkpoint = wall_clock();
            }
            if (meter.due(now, cc_.run.progress_every)) {
                meter.sample(t, step, now);
                log_->info("{}", meter.line(t, step));
                log_->flush(); // for `tail -f`: checkpoints, which also flush, are far apart
                update_status("running", "", meter.eta_seconds(t));
                watch_machine_load(now);
            }
            if (const int sig = os::stop_requested()) return stop(os::signal_name(sig));
            if (std::filesystem::exists(dir_.path("STOP"))) {
                std::filesystem::remove(dir_.path("STOP"));
                return stop("STOP file");
            }
            if (max_wall_ > 0) {
                // leave room for one more step and a checkpoint, measured
                const double per_step =
                    (now - t_start_) / std::max<std::int64_t>(1, step - first_step);
                const double margin = 1.5 * store_.last_write_seconds() + 3 * per_step + 0.5;
                if (now - t_start_ + margin >= max_wall_)
                    return stop("wall-clock limit of " + format_duration(max_wall_) +
                                " (h:mm:ss, --max-wall " + io::canonical_real(max_wall_) + ")");
            }
        }
        // a final checkpoint: raising time.end and running again continues from here. It
        // is written before the end frame that the output cadence does not call for: it
        // counts only the cadence's frames and series rows, so that a resume past the end
        // cuts that frame and its row back, and goes on numbering its frames as a run
        // straight to the new end does (a rerun to the same end writes them again, the same)
        if (sim_.state().integrator.step > first_step || !resumed_)
            if (!checkpoint("end")) return kInternalError;
        if (meta_.frames_written == 0 || last_frame_time_ < sim_.state().integrator.time - 0.5 * dt)
            if (!output_or_fail()) return kInternalError;
        const double elapsed = wall_clock() - t_start_;
        const double steps = static_cast<double>(sim_.state().integrator.step - first_step);
        if (steps > 0)
            log_->info("finished: {} steps in {} ({:.0f} steps/s, {:.1f} ns per particle-step)",
                       sim_.state().integrator.step - first_step, format_duration(elapsed),
                       steps / elapsed,
                       elapsed * 1e9 / (steps * static_cast<double>(w.n + sim_.state().soil.n)));
        else
            log_->info("already at the end time: nothing to do");
        update_status("finished", "reached end time", 0);
        log_->info("output: {}", dir_.root);
        log_->flush();
        return kDone;
    }

  private:
    /// Another job that starts beside a long run slows both several times over: said
    /// once when it happens (checked every few minutes, at a progress line).
    void watch_machine_load(double now) {
        constexpr double kEverySeconds = 300;
        if (now - last_load_check_ < kEverySeconds) return;
        last_load_check_ = now;
        const auto load = os::read_machine_load();
        if (!load) return;
        const std::string w = os::busy_machine_warning(*load, omp_get_max_threads());
        if (!w.empty() && !machine_busy_) log_->warn("{}", w);
        machine_busy_ = !w.empty();
    }

    /// `write` (a frame, the frame index, the walls), or (after logging why and marking
    /// the run failed) false: a full disk or a lost mount is not a bug, and the last
    /// checkpoint still resumes the run.
    template <class Write> bool output_or_fail(Write&& write) {
        try {
            write();
            return true;
        } catch (const std::bad_alloc&) { // no disk's fault: run() says out of memory
            throw;
        } catch (const std::exception& e) {
            fail_resumably(std::string("could not write the output: ") + e.what() +
                           " (the outputs after the checkpoint are written again)");
            return false;
        }
    }

    bool output_or_fail() {
        return output_or_fail([this] { write_output(); });
    }

    /// A write failed that the last checkpoint survives (a full disk, a lost mount): says
    /// so in the log and, if it can still be written, in status.json.
    void fail_resumably(const std::string& what) {
        const std::string msg = what + ". The last checkpoint (" + last_checkpoint_or_none() +
                                ") is intact; free space or fix the problem and run the same "
                                "command again to resume";
        log_->error("{}", msg);
        try {
            update_status("failed", msg, -1);
        } catch (const std::exception& again) { // the same full disk, most likely
            log_->error("status.json not updated either: {}", again.what());
        }
    }

    std::string last_checkpoint_or_none() const {
        return last_checkpoint_.empty() ? std::string("none") : last_checkpoint_;
    }

    void write_output() {
        const auto& it = sim_.state().integrator;
        const auto d = water_diagnostics(sim_.state().water);
        const auto e = soil_diagnostics(sim_.state().soil);
        series_.row({it.time, static_cast<double>(it.step), d.kinetic_energy, d.max_speed, d.front,
                     d.max_height, e.kinetic_energy, e.max_speed, e.front, e.max_height});
        auto groups = output_groups(sim_);
        const std::string rel = "frames/" + io::frame_name(meta_.frames_written);
        if (walls_layout_.name.empty()) write_walls();
        io::write_frame(dir_.path(rel), it.time, it.step, groups, about_);
        for (auto& g : groups)
            clear_data(g); // the index needs names and counts only
        frames_.push_back({rel, it.time, std::move(groups)});
        io::write_xdmf(dir_.path("frames.xdmf"), frames_, walls_layout_);
        ++meta_.frames_written;
        last_frame_time_ = it.time;
        while (meta_.next_output_time <= it.time + 0.5 * sim_.params().numerics.water_dt())
            meta_.next_output_time += cc_.run.output_every;
        if (!frame_size_said_) say_frame_size(rel);
    }

    /// What the frames will take, said once a process from a real one: a too-short
    /// output.every shows in the log before it fills a disk.
    void say_frame_size(const std::string& rel) {
        frame_size_said_ = true;
        std::error_code ec;
        const double bytes = static_cast<double>(std::filesystem::file_size(dir_.path(rel), ec));
        if (ec) return;
        const double every = cc_.run.output_every;
        const double next = meta_.next_output_time, end = cc_.run.end_time;
        const long more =
            next > end + 1e-9 ? 0 : static_cast<long>(std::floor((end - next) / every + 1e-9)) + 1;
        const double total = bytes * static_cast<double>(more);
        const auto size = [](double b) {
            return fmt::format("{:.3g} {}", b >= 1e9 ? b / 1e9 : b / 1e6, b >= 1e9 ? "GB" : "MB");
        };
        log_->info("frames: {:.3g} MB each; {} more to t = {} s, about {} in {}", bytes / 1e6, more,
                   end, size(total), dir_.path("frames"));
        const auto space = std::filesystem::space(dir_.root, ec);
        if (!ec && total > static_cast<double>(space.available))
            log_->warn("the frames still to come ({}) exceed the {} free on the file system of "
                       "{}: raise output.every, or make room before the disk fills",
                       size(total), size(static_cast<double>(space.available)), dir_.root);
    }

    static void clear_data(OutputGroup& g) {
        for (auto& f : g.fields)
            f.data.clear();
    }

    /// The wall particles, once per process: they do not move, and a resume writes the
    /// same file again (a run directory from before the file existed gets one).
    void write_walls() {
        walls_layout_ = wall_group(sim_);
        if (walls_layout_.count > 0)
            io::write_walls(dir_.path(io::kWallsFile), walls_layout_, about_);
        clear_data(walls_layout_);
    }

    void rebuild_frame_index() {
        write_walls();
        auto layout = output_groups(sim_);
        for (auto& g : layout)
            clear_data(g);
        for (std::int64_t k = 0; k < meta_.frames_written; ++k) {
            const std::string rel = "frames/" + io::frame_name(k);
            try {
                last_frame_time_ = io::read_frame_time(dir_.path(rel));
            } catch (const std::exception& e) {
                // deleted or damaged since it was written: the index leaves it out, and the
                // run goes on (its state at that time is gone; the checkpoint is not)
                std::error_code ec;
                std::string aside;
                if (std::filesystem::exists(dir_.path(rel), ec))
                    aside = std::filesystem::path(io::keep_aside_as_damaged(dir_.path(rel)))
                                .filename()
                                .string();
                log_->warn("frame {} {}; frames.xdmf leaves it out", rel,
                           aside.empty() ? std::string("is missing")
                                         : "cannot be read (" + std::string(e.what()) +
                                               "): kept as frames/" + aside);
                continue;
            }
            frames_.push_back({rel, last_frame_time_, layout});
        }
        io::write_xdmf(dir_.path("frames.xdmf"), frames_, walls_layout_);
    }

    /// Writes a checkpoint; false (after logging) when it could not be written.
    bool checkpoint(const char* why) {
        const auto& it = sim_.state().integrator;
        meta_.step = it.step;
        meta_.time = it.time;
        meta_.dt = sim_.params().numerics.water_dt();
        meta_.rates_valid = it.rates_valid;
        while (meta_.next_checkpoint_time <= it.time + 0.5 * sim_.params().numerics.water_dt())
            meta_.next_checkpoint_time += cc_.run.checkpoint_every;
        meta_.config_yaml = cc_.config.canonical_yaml();
        meta_.config_sha256 = config_sha_;
        meta_.version = build::kVersion;
        meta_.git_revision = build::kGitRevision;
        try {
            // the outputs first: the checkpoint records their synced sizes
            meta_.series_bytes = series_.sync();
            log_->flush();
            meta_.log_bytes = file_size_synced(dir_.path("log.txt"));
            const std::vector<io::PhaseRef> phases = sim_.state().phases();
            last_checkpoint_ =
                store_.write(meta_, phases, [] { return os::interrupt_count() >= 2; });
            status_.last_checkpoint = last_checkpoint_;
            log_->debug("checkpoint ({}) {} in {:.3f} s", why, last_checkpoint_,
                        store_.last_write_seconds());
            return true;
        } catch (const CheckpointAborted& e) {
            log_->warn("{}; the last valid checkpoint is {}", e.what(), last_checkpoint_or_none());
            throw;
        } catch (const std::bad_alloc&) { // no disk's fault: run() says out of memory
            throw;
        } catch (const std::exception& e) {
            fail_resumably(e.what());
            return false;
        }
    }

    void update_status(const std::string& state, const std::string& message, double eta) {
        status_.state = state;
        status_.step = sim_.state().integrator.step;
        status_.time = sim_.state().integrator.time;
        status_.wall_seconds = wall_clock() - t_start_;
        status_.eta_seconds = eta;
        status_.message = message;
        io::write_status(dir_.path("status.json"), status_);
    }

    int physics_failure(const StepHealth& h) {
        std::string what;
        if (h.escaped)
            what += std::to_string(h.escaped) + " particle(s) left the domain (" + h.first_escape +
                    "); ";
        if (h.non_finite)
            what += std::to_string(h.non_finite) +
                    " particle(s) with non-finite values (first: id " +
                    std::to_string(h.first_bad_id) + ", field " + h.first_bad_field + "); ";
        const auto& it = sim_.state().integrator;
        const std::string msg = "physics failure at step " + std::to_string(it.step) +
                                ", t = " + std::to_string(it.time) + " s: " + what +
                                "last good checkpoint: " + last_checkpoint_or_none();
        log_->error("{}", msg);
        try {
            io::write_frame(dir_.path("frames/diagnostic.h5"), it.time, it.step,
                            output_groups(sim_), about_);
            log_->error("diagnostic frame: {}", dir_.path("frames/diagnostic.h5"));
        } catch (const std::exception& e) {
            log_->error("could not write the diagnostic frame: {}", e.what());
        }
        update_status("failed", msg, -1);
        return kPhysicsFailure;
    }

    int stop(const std::string& why) {
        log_->warn("stopping on {} at step {}, t = {} s", why, sim_.state().integrator.step,
                   sim_.state().integrator.time);
        try {
            if (!checkpoint("stop")) return kInternalError;
        } catch (const CheckpointAborted&) {
            update_status("interrupted",
                          "stopped on " + why + " (second interrupt: no new checkpoint)", -1);
            return kStopped;
        }
        update_status("interrupted", "stopped on " + why, -1);
        log_->info("resume with the same command; last checkpoint {}", last_checkpoint_);
        log_->flush();
        return kStopped;
    }

    const io::CaseConfig& cc_;
    RunDirectory dir_;
    std::shared_ptr<spdlog::logger> log_;
    Simulation sim_;
    io::SeriesWriter series_;
    CheckpointStore store_;
    io::CheckpointMeta meta_;
    std::vector<io::FrameRecord> frames_;
    io::FrameProvenance about_; ///< what every frame says of the run
    OutputGroup walls_layout_;  ///< the walls' names and count, once written
    io::RunStatus status_;
    std::string config_sha_, last_checkpoint_;
    double last_frame_time_ = -1, max_wall_ = 0, t_start_ = 0, last_load_check_ = 0;
    bool resumed_ = false, machine_busy_ = false;
    bool frame_size_said_ = false; ///< the frames' projected size is logged once a process
};

} // namespace

int run_command(const RunOptions& opt) {
    io::CaseConfig cc;
    try {
        cc = io::load_case_config(opt.config_path, opt.overrides);
        // as `mixsph check`: a case too large for this machine is refused before anything
        // is created, rather than failing for want of memory in a half-made run directory
        if (const auto e = memory_refusal(cc)) throw io::ConfigErrors({*e});
    } catch (const io::ConfigErrors& e) {
        std::cerr << e.format() << "mixsph: invalid configuration, nothing was written\n";
        return kBadInput;
    }
    const RunDirectory dir{opt.out_dir.empty() ? "runs/" + cc.run.name : opt.out_dir};
    if (const std::string links = links_out_of_run_directory(dir.root);
        !links.empty() && !opt.follow_symlinks) {
        std::cerr << "mixsph: " << links << "\n";
        return kBadInput;
    }
    RunStart start = start_or_resume(cc, dir, opt.fresh, std::cerr);
    std::vector<std::string>& notes = start.notes; // logged once the log is open
    switch (start.action) {
    case StartAction::kRefuse:
        return start.refusal;
    case StartAction::kResume:
        for (const auto& r : cut_back_outputs(dir, start.point->meta))
            notes.push_back("cut back " + r);
        break;
    case StartAction::kStartOverAtZero:
        for (const auto& r : clear_for_start_over(dir))
            notes.push_back("removed " + r);
        break;
    case StartAction::kStartNew:
        try {
            const std::string moved = create_run_directory(dir.root, opt.fresh);
            if (!moved.empty()) std::cerr << "mixsph: previous run moved to " << moved << "\n";
            // a new directory, or the old one moved aside with its lock: lock the new one
            if (!start.lock || !moved.empty()) {
                start.lock = lock_for_run(dir, notes, std::cerr);
                if (!start.lock) return kBusy;
            }
        } catch (const std::exception& e) {
            std::cerr << "mixsph: " << e.what() << "\n";
            return kBadInput;
        }
        break;
    }
    try {
        // config.yaml first: it marks the directory as a run, so a kill at any later point
        // leaves one that resumes or starts again (before it, only .lock and
        // config.yaml.tmp, which a run started there ignores)
        io::write_file_atomically(dir.path("config.yaml"), cc.config.canonical_yaml());
        std::filesystem::create_directories(dir.path("frames"));
    } catch (const std::exception& e) {
        std::cerr << "mixsph: " << e.what() << "\n";
        return kBadInput;
    }
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    io::hdf5_quiet();
    os::install_stop_signal_handlers();
    auto log = make_logger(dir.path("log.txt"));
    for (const auto& n : notes)
        log->warn("{}", n);
    if (const std::string busy = os::start_warning(omp_get_max_threads()); !busy.empty())
        log->warn("{}", busy);
    if (const auto& point = start.point) {
        const char* slurm = std::getenv("SLURM_RESTART_COUNT");
        log->info("resumed from {} at step {}, t = {} s (restart #{}{})", point->path,
                  point->meta.step, point->meta.time, point->meta.restarts + 1,
                  slurm ? std::string(", SLURM_RESTART_COUNT=") + slurm : std::string());
    }
    try {
        Runner runner(cc, opt, dir, log, std::move(start.point));
        return runner.run();
    } catch (const std::bad_alloc&) { // building the case
        log->critical("{}", out_of_memory_message(0));
        log->flush();
        return kInternalError;
    } catch (const std::exception& e) {
        log->critical("internal error: {}", e.what());
        log->flush();
        return kInternalError;
    }
}

} // namespace mixsph::runtime
