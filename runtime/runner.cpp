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
#include "runtime/progress.hpp"
#include "runtime/run_directory.hpp"
#include "runtime/signals.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <omp.h>
#include <unistd.h>

namespace mixsph::runtime {

namespace {

double wall_clock() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string hostname() {
    char b[256] = {};
    ::gethostname(b, sizeof b - 1);
    return b;
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& log_path) {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_path, false);
    auto log = std::make_shared<spdlog::logger>("run", spdlog::sinks_init_list{console, file});
    log->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
    log->flush_on(spdlog::level::warn);
    return log;
}

const std::vector<std::string> kSeriesColumns = {
    "time", "step", "kinetic_energy_water", "max_speed_water", "water_front", "water_max_height"};

/// The loop state that is not physics: schedules, output bookkeeping, timing.
class Runner {
  public:
    Runner(const io::CaseConfig& cc, const RunOptions& opt, const RunDirectory& dir,
           std::shared_ptr<spdlog::logger> log)
        : cc_(cc), opt_(opt), dir_(dir), log_(std::move(log)),
          sim_(cc.sim, build_case(cc.sim), domain_grid(cc.sim)),
          series_(dir.path("series.csv"), kSeriesColumns) {
        config_sha_ = io::sha256_hex(cc.config.canonical_yaml());
        status_.pid = static_cast<long>(::getpid());
        status_.host = hostname();
        status_.version = std::string(build::kVersion) + "+" + build::kGitRevision;
        status_.config_sha256 = config_sha_;
        status_.end_time = cc.run.end_time;
    }

    int run() {
        const auto& w = sim_.state().water;
        log_->info(
            "case {} ({}): {} water particles, {} wall particles, dt = {:.3g} s, end = {} s, "
            "{} thread(s)",
            cc_.run.name, cc_.config.text("case"), w.n, sim_.state().walls.n,
            sim_.state().integrator.dt, cc_.run.end_time, omp_get_max_threads());
        const StepHealth first = sim_.prepare();
        if (!first.ok()) return physics_failure(first);
        const double t_start = wall_clock();
        ProgressMeter meter(0.0, cc_.run.end_time, 0, t_start);
        write_output();
        update_status("running", "", -1, t_start);
        const double dt = sim_.state().integrator.dt;
        // the last step may overshoot end_time by less than dt/2 (fixed dt)
        const std::int64_t last_step = std::llround(std::ceil(cc_.run.end_time / dt - 1e-9));
        while (sim_.state().integrator.step < last_step) {
            const StepHealth h = sim_.step();
            if (!h.ok()) return physics_failure(h);
            const double t = sim_.state().integrator.time;
            if (t >= next_output_time() - 0.5 * dt) write_output();
            const double now = wall_clock();
            if (meter.due(now, cc_.run.progress_every)) {
                meter.sample(t, sim_.state().integrator.step, now);
                log_->info("{}", meter.line(t, sim_.state().integrator.step));
                update_status("running", "", meter.eta_seconds(t), t_start);
            }
            if (const int sig = stop_requested())
                return stopped("signal " + std::to_string(sig), t_start);
            if (opt_.max_wall_seconds > 0 && now - t_start > opt_.max_wall_seconds)
                return stopped(
                    "wall-clock limit of " + std::to_string(opt_.max_wall_seconds) + " s", t_start);
        }
        if (frames_.empty() || frames_.back().time < sim_.state().integrator.time - 0.5 * dt)
            write_output();
        const double elapsed = wall_clock() - t_start;
        const double steps = static_cast<double>(sim_.state().integrator.step);
        log_->info("finished: {} steps in {} ({:.0f} steps/s, {:.1f} ns per particle-step)",
                   sim_.state().integrator.step, format_duration(elapsed), steps / elapsed,
                   elapsed * 1e9 / std::max(1.0, steps * static_cast<double>(w.n)));
        update_status("finished", "reached end time", 0, t_start);
        log_->info("output: {}", dir_.root);
        log_->flush();
        return kDone;
    }

  private:
    double next_output_time() const {
        return static_cast<double>(frames_.size()) * cc_.run.output_every;
    }

    void write_output() {
        const auto& it = sim_.state().integrator;
        const auto d = water_diagnostics(sim_.state().water);
        series_.row({it.time, static_cast<double>(it.step), d.kinetic_energy, d.max_speed, d.front,
                     d.max_height});
        auto groups = output_groups(sim_);
        const std::string rel =
            "frames/" + io::frame_name(static_cast<std::int64_t>(frames_.size()));
        io::write_frame(dir_.path(rel), it.time, it.step, groups);
        for (auto& g : groups)
            for (auto& f : g.fields)
                f.data.clear(); // the index needs names and counts only
        frames_.push_back({rel, it.time, std::move(groups)});
        io::write_xdmf(dir_.path("frames.xdmf"), frames_);
    }

    void update_status(const std::string& state, const std::string& message, double eta,
                       double t_start) {
        status_.state = state;
        status_.step = sim_.state().integrator.step;
        status_.time = sim_.state().integrator.time;
        status_.wall_seconds = wall_clock() - t_start;
        status_.eta_seconds = eta;
        status_.message = message;
        io::write_status(dir_.path("status.json"), status_);
    }

    int physics_failure(const StepHealth& h) {
        std::string what;
        if (h.escaped) what += std::to_string(h.escaped) + " particle(s) left the domain; ";
        if (h.non_finite)
            what += std::to_string(h.non_finite) +
                    " particle(s) with non-finite values (first: id " +
                    std::to_string(h.first_bad_id) + ", field " + h.first_bad_field + "); ";
        const auto& it = sim_.state().integrator;
        const std::string msg = "physics failure at step " + std::to_string(it.step) +
                                ", t = " + std::to_string(it.time) + " s: " + what;
        log_->error("{}", msg);
        try {
            io::write_frame(dir_.path("frames/diagnostic.h5"), it.time, it.step,
                            output_groups(sim_));
            log_->error("diagnostic frame: {}", dir_.path("frames/diagnostic.h5"));
        } catch (const std::exception& e) {
            log_->error("could not write the diagnostic frame: {}", e.what());
        }
        update_status("failed", msg, -1, wall_clock());
        return kPhysicsFailure;
    }

    int stopped(const std::string& why, double t_start) {
        log_->warn("stopping on {} at step {}, t = {} s", why, sim_.state().integrator.step,
                   sim_.state().integrator.time);
        write_output();
        update_status("interrupted", "stopped on " + why, -1, t_start);
        return kStopped;
    }

    const io::CaseConfig& cc_;
    RunOptions opt_;
    RunDirectory dir_;
    std::shared_ptr<spdlog::logger> log_;
    Simulation sim_;
    io::SeriesWriter series_;
    std::vector<io::FrameRecord> frames_;
    io::RunStatus status_;
    std::string config_sha_;
};

} // namespace

int run_command(const RunOptions& opt) {
    io::CaseConfig cc;
    try {
        cc = io::load_case_config(opt.config_path, opt.overrides);
    } catch (const io::ConfigErrors& e) {
        std::cerr << e.format() << "mixsph: invalid configuration, nothing was written\n";
        return kBadInput;
    }
    RunDirectory dir{opt.out_dir.empty() ? "runs/" + cc.run.name : opt.out_dir};
    if (holds_run(dir.root) && !opt.fresh) {
        std::cerr
            << "mixsph: " << dir.root
            << " already holds a run. Resuming is not implemented yet; choose another --out, or "
               "pass --fresh (the old run is kept as "
            << dir.root << ".old-<timestamp>)\n";
        return kBadInput;
    }
    try {
        const std::string moved = create_run_directory(dir.root, opt.fresh);
        if (!moved.empty()) std::cerr << "mixsph: previous run moved to " << moved << "\n";
        io::write_file_atomically(dir.path("config.yaml"), cc.config.canonical_yaml());
    } catch (const std::exception& e) {
        std::cerr << "mixsph: " << e.what() << "\n";
        return kBadInput;
    }
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    io::hdf5_quiet();
    install_stop_signal_handlers();
    auto log = make_logger(dir.path("log.txt"));
    try {
        Runner runner(cc, opt, dir, log);
        return runner.run();
    } catch (const std::exception& e) {
        log->critical("internal error: {}", e.what());
        log->flush();
        return kInternalError;
    }
}

} // namespace mixsph::runtime
