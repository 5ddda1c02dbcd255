#include "runtime/bench_command.hpp"

#include "core/case_builder.hpp"
#include "core/simulation.hpp"
#include "io/case_config.hpp"
#include "os/machine_load.hpp"
#include "runtime/exit_code.hpp"

#include <nlohmann/json.hpp>
#include <omp.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace mixsph::runtime {

namespace {

constexpr int kParts = static_cast<int>(StepPart::Count);

struct BenchResult {
    int threads = 1;
    int substeps = 1;
    double ns_per_particle_step = 0, steps_per_second = 0;
    double wall_per_simulated_second = 0;
    double part_ns[kParts] = {};
    std::vector<std::pair<std::string, double>> pass_ns; ///< each pass, in step order
    std::vector<double> positions; ///< every particle's x and y after the timed steps
};

/// N one-thread copies of the case stepped at the same time, one per thread.
struct SideBySide {
    int copies = 1;
    double ns_per_particle_step = 0; ///< a copy's, the slowest copy's wall time
    double alone_ns = 0;             ///< one copy's with the other threads idle
    /// the copies' work per second over one copy's alone (copies: perfect)
    double throughput() const { return copies * alone_ns / ns_per_particle_step; }
    bool same_positions = true; ///< every copy ended where the one-thread run did
};

std::vector<double> final_positions(const SimulationState& s) {
    std::vector<double> p;
    for (const auto* c : {&s.water.x, &s.water.y, &s.soil.x, &s.soil.y})
        p.insert(p.end(), c->begin(), c->end());
    return p;
}

double peak_rss_bytes() {
    struct rusage u {};
    ::getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0; // Linux: kilobytes
}

std::string shortest(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

void warm_up(Simulation& sim, long warmup) {
    sim.prepare();
    for (long s = 0; s < warmup; ++s)
        sim.step();
}

/// Wall seconds of `steps` steps; a step that fails ends the timing with an exception.
double timed_steps(Simulation& sim, long steps) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long s = 0; s < steps; ++s)
        if (!sim.step().ok()) throw std::runtime_error("the case failed while being timed");
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

BenchResult time_case(const io::CaseConfig& cc, int threads, long warmup, long steps) {
    omp_set_num_threads(threads);
    Simulation sim(cc.sim, build_case(cc.sim), domain_grid(cc.sim));
    warm_up(sim, warmup);
    sim.timings().reset();
    sim.timings().enabled = true;
    const double n = static_cast<double>(sim.state().water.n + sim.state().soil.n);
    const double wall = timed_steps(sim, steps);
    BenchResult r;
    r.threads = threads;
    r.substeps = cc.sim.numerics.substeps;
    r.ns_per_particle_step = wall * 1e9 / (static_cast<double>(steps) * n);
    r.steps_per_second = static_cast<double>(steps) / wall;
    r.wall_per_simulated_second = wall / (static_cast<double>(steps) * cc.sim.numerics.water_dt());
    for (int p = 0; p < kParts; ++p)
        r.part_ns[p] = sim.timings().seconds[p] * 1e9 / (static_cast<double>(steps) * n);
    for (const auto& [name, seconds] : sim.timings().pass_seconds)
        r.pass_ns.emplace_back(name, seconds * 1e9 / (static_cast<double>(steps) * n));
    r.positions = final_positions(sim.state());
    return r;
}

/// What this machine gives `copies` independent one-thread runs of the case, each on
/// its own thread: the ceiling of a `copies`-thread speed-up here. Two vCPUs that are
/// one core's hardware threads, or a host that shares its cores, give far less than
/// `copies` (docs/performance.md, "What limits scaling"); a speed-up is the code's only as a
/// fraction of this.
SideBySide time_side_by_side(const io::CaseConfig& cc, int copies, long warmup, long steps,
                             const BenchResult& alone) {
    const std::vector<double>& one_thread_positions = alone.positions;
    std::vector<double> wall(static_cast<std::size_t>(copies), 0.0);
    std::vector<char> same(static_cast<std::size_t>(copies), 0);
    std::vector<std::string> failed(static_cast<std::size_t>(copies));
    const double n = static_cast<double>(one_thread_positions.size()) / 2.0;
#pragma omp parallel num_threads(copies)
    {
        const auto i = static_cast<std::size_t>(omp_get_thread_num());
        // this thread's own parallel regions, the copy's passes, then run on it alone
        omp_set_num_threads(1);
        std::optional<Simulation> sim;
        // an exception must not leave the parallel region, and every thread must meet
        // the barrier: a copy that fails records why and still waits there
        try {
            sim.emplace(cc.sim, build_case(cc.sim), domain_grid(cc.sim));
            warm_up(*sim, warmup);
        } catch (const std::exception& e) {
            failed[i] = e.what();
        }
#pragma omp barrier
        if (failed[i].empty()) try {
                wall[i] = timed_steps(*sim, steps);
                same[i] = final_positions(sim->state()) == one_thread_positions;
            } catch (const std::exception& e) {
                failed[i] = e.what();
            }
    }
    for (const std::string& f : failed)
        if (!f.empty()) throw std::runtime_error(f);
    SideBySide r;
    r.copies = copies;
    r.alone_ns = alone.ns_per_particle_step;
    r.ns_per_particle_step =
        *std::max_element(wall.begin(), wall.end()) * 1e9 / (static_cast<double>(steps) * n);
    r.same_positions = std::all_of(same.begin(), same.end(), [](char c) { return c != 0; });
    return r;
}

/// One row a pass, one column a thread count, and each count's speed-up over the first.
void print_passes(const std::vector<BenchResult>& results) {
    std::printf("\n%-30s", "pass (ns per particle-step)");
    for (const auto& r : results)
        std::printf(" %4dx%2dthr", r.substeps, r.threads); // substeps x threads
    for (std::size_t k = 1; k < results.size(); ++k)
        std::printf("  speed-up %d", results[k].threads);
    std::printf("\n");
    const auto ns_of = [](const BenchResult& r, const std::string& name) {
        for (const auto& [n, v] : r.pass_ns)
            if (n == name) return v;
        return 0.0;
    };
    for (const auto& [name, first] : results.front().pass_ns) {
        std::printf("%-30s", name.c_str());
        for (const auto& r : results)
            std::printf(" %11.2f", ns_of(r, name));
        for (std::size_t k = 1; k < results.size(); ++k) {
            const double v = ns_of(results[k], name);
            std::printf(" %11.2f", v > 0 ? first / v : 0.0);
        }
        std::printf("\n");
    }
}

} // namespace

int bench_command(const BenchOptions& opt) {
    io::CaseConfig cc;
    std::vector<io::CaseConfig> cases; ///< one a numerics.substeps asked
    std::vector<std::string> overrides = opt.overrides;
    try {
        cc = io::load_case_config(opt.config_path, overrides);
        if (opt.particles > 0) {
            // dx scales as 1/sqrt(N) in 2D; dt with dx keeps the acoustic CFL number
            const SimulationState s = build_case(cc.sim);
            const double n0 = static_cast<double>(s.water.n + s.soil.n);
            const double f = std::sqrt(n0 / static_cast<double>(opt.particles));
            overrides.push_back("resolution.dx=" + shortest(cc.sim.resolution.dx * f));
            overrides.push_back("numerics.dt=" + shortest(cc.sim.numerics.dt * f));
            cc = io::load_case_config(opt.config_path, overrides);
        }
        for (const std::string& substeps : opt.substeps) {
            auto with = overrides;
            with.push_back("numerics.substeps=" + substeps);
            cases.push_back(io::load_case_config(opt.config_path, with));
        }
        if (cases.empty()) cases.push_back(cc);
    } catch (const io::ConfigErrors& e) {
        std::cerr << e.format() << "mixsph bench: invalid configuration\n";
        return kBadInput;
    }
    std::vector<BenchResult> results;
    std::size_t nw = 0, ns = 0, nwall = 0;
    {
        const SimulationState s = build_case(cc.sim);
        nw = s.water.n;
        ns = s.soil.n;
        nwall = s.walls.n;
    }
    // a timing on a busy machine measures the other work: said on stderr, the figures kept
    if (!opt.threads.empty()) {
        const int most = *std::max_element(opt.threads.begin(), opt.threads.end());
        if (const std::string busy = os::start_warning(most); !busy.empty())
            std::cerr << "mixsph bench: " << busy << "\n";
    }
    for (const auto& c : cases)
        for (const int t : opt.threads)
            results.push_back(time_case(c, t, opt.warmup, opt.steps));
    // before the copies, which hold one case each
    const double rss = peak_rss_bytes();
    std::vector<SideBySide> side;
    if (opt.side_by_side) {
        const auto one = std::find_if(results.begin(), results.end(),
                                      [](const BenchResult& r) { return r.threads == 1; });
        const BenchResult alone =
            one != results.end() ? *one : time_case(cases.front(), 1, opt.warmup, opt.steps);
        for (const auto& r : results)
            if (r.threads > 1 && r.substeps == results.front().substeps)
                side.push_back(
                    time_side_by_side(cases.front(), r.threads, opt.warmup, opt.steps, alone));
    }
    const double n = static_cast<double>(nw + ns);
    // the speed-up of a thread count over the first, at the same substeps; and of a
    // substeps over the first, at the same thread count
    const auto first_of = [&](const BenchResult& r) -> const BenchResult& {
        return *std::find_if(results.begin(), results.end(),
                             [&](const BenchResult& q) { return q.substeps == r.substeps; });
    };
    const auto same_threads = [&](const BenchResult& r) -> const BenchResult& {
        return *std::find_if(results.begin(), results.end(),
                             [&](const BenchResult& q) { return q.threads == r.threads; });
    };
    // the figures depend on it (docs/performance.md, "Precision"): say which was measured
    const auto name = [](PairPrecision q) {
        return q == PairPrecision::Single ? "single" : "double";
    };
    const char* precision = name(cc.sim.water.pair_precision);
    const char* soil_precision = name(cc.sim.soil.pair_precision);
    const char* coupling_precision = name(cc.sim.coupling.pair_precision);
    if (opt.json) {
        nlohmann::ordered_json j;
        j["case"] = cc.run.name;
        j["dx"] = cc.sim.resolution.dx;
        j["water_particles"] = nw;
        j["soil_particles"] = ns;
        j["wall_particles"] = nwall;
        j["water_pair_precision"] = precision;
        j["soil_pair_precision"] = soil_precision;
        j["coupling_pair_precision"] = coupling_precision;
        j["steps"] = opt.steps;
        j["peak_rss_bytes"] = rss;
        j["bytes_per_particle"] = rss / n;
        for (const auto& r : results) {
            nlohmann::ordered_json e;
            e["threads"] = r.threads;
            e["substeps"] = r.substeps;
            e["ns_per_particle_step"] = r.ns_per_particle_step;
            e["steps_per_second"] = r.steps_per_second;
            e["wall_per_simulated_second"] = r.wall_per_simulated_second;
            e["speed_up"] = first_of(r).ns_per_particle_step / r.ns_per_particle_step;
            e["simulated_speed_up"] =
                same_threads(r).wall_per_simulated_second / r.wall_per_simulated_second;
            for (int p = 0; p < kParts; ++p)
                e["parts_ns"][step_part_name(static_cast<StepPart>(p))] = r.part_ns[p];
            if (opt.passes)
                for (const auto& [name, ns] : r.pass_ns)
                    e["passes_ns"][name] = ns;
            for (const auto& b : side)
                if (b.copies == r.threads) {
                    e["side_by_side"]["ns_per_particle_step"] = b.ns_per_particle_step;
                    e["side_by_side"]["throughput"] = b.throughput();
                    e["side_by_side"]["same_positions"] = b.same_positions;
                }
            j["results"].push_back(e);
        }
        std::cout << j.dump(2) << "\n";
        return kDone;
    }
    std::printf(
        "case %s: %zu water + %zu soil = %zu particles (+ %zu wall), dx = %.4g m, %ld steps "
        "after %ld warm-up, water pairs in %s precision, soil pairs in %s, soil-water pairs "
        "in %s\n",
        cc.run.name.c_str(), nw, ns, nw + ns, nwall, cc.sim.resolution.dx, opt.steps, opt.warmup,
        precision, soil_precision, coupling_precision);
    std::printf("%8s %7s %12s %9s %8s %11s %8s |", "substeps", "threads", "ns/part-step", "steps/s",
                "speed-up", "wall s/sim s", "vs first");
    for (int p = 0; p < kParts; ++p)
        std::printf(" %8s", step_part_name(static_cast<StepPart>(p)));
    std::printf("   (ns per particle-step)\n");
    for (const auto& r : results) {
        std::printf("%8d %7d %12.1f %9.1f %8.2f %11.4g %8.2f |", r.substeps, r.threads,
                    r.ns_per_particle_step, r.steps_per_second,
                    first_of(r).ns_per_particle_step / r.ns_per_particle_step,
                    r.wall_per_simulated_second,
                    same_threads(r).wall_per_simulated_second / r.wall_per_simulated_second);
        for (int p = 0; p < kParts; ++p)
            std::printf(" %8.1f", r.part_ns[p]);
        std::printf("\n");
    }
    if (opt.passes) print_passes(results);
    for (const auto& b : side)
        std::printf("side by side: %d one-thread copies took %.1f ns each, %.2f times one "
                    "copy's throughput (the ceiling of a %d-thread speed-up here)%s\n",
                    b.copies, b.ns_per_particle_step, b.throughput(), b.copies,
                    b.same_positions ? "" : "; THE COPIES' RESULTS DIFFER");
    std::printf("peak resident memory %.1f MB, %.0f bytes per particle\n", rss / 1048576.0,
                rss / n);
    return kDone;
}

} // namespace mixsph::runtime
