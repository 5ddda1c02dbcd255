// Cost of one full solver step, per particle, for the water dam break at a given
// particle count and thread count:
//   build/mixsph_bench --benchmark_filter=DamBreak --benchmark_repetitions=5
// Counters: ns_per_particle_step (wall time / (steps x water particles)), particles.
#include "core/case_builder.hpp"
#include "core/simulation.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

using namespace mixsph;

namespace {

/// Martin & Moyce geometry (a x 2a column) with dx chosen for ~n water particles.
SimulationParams dam_break(long n) {
    SimulationParams p;
    p.kind = CaseKind::DamBreak;
    const double a = 0.05715;
    p.column = {a, 2 * a};
    p.tank = {4 * a, 3 * a, 0.0};
    p.resolution.dx = a / std::sqrt(n / 2.0);
    p.water.viscosity = 0.001;
    p.water.sound_speed = 25;
    p.numerics.dt = 0.3 * p.h() / (25 + 1.5) * 0.99;
    return p;
}

void DamBreak(benchmark::State& state) {
    const long n = state.range(0);
    const int threads = static_cast<int>(state.range(1));
    omp_set_num_threads(threads);
    const SimulationParams p = dam_break(n);
    Simulation sim(p, build_case(p), domain_grid(p));
    sim.prepare();
    for (int s = 0; s < 100; ++s)
        sim.step(); // let the column start to move
    for (auto _ : state) {
        const StepHealth h = sim.step();
        benchmark::DoNotOptimize(h);
    }
    const double particles = static_cast<double>(sim.state().water.n);
    state.counters["particles"] = particles;
    state.counters["ns_per_particle_step"] =
        benchmark::Counter(particles * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
    state.counters["threads"] = threads;
}

/// Dry soil column (Table 1 soil, theta = 25 deg), aspect ratio 0.8, ~n soil particles.
void DryColumn(benchmark::State& state) {
    const long n = state.range(0);
    omp_set_num_threads(static_cast<int>(state.range(1)));
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    const double L = 0.06, H = 0.048;
    p.column = {L, H};
    p.tank = {5 * L, 1.5 * H, 0.0};
    p.resolution.dx = std::sqrt(L * H / n);
    p.numerics.dt = 0.3 * p.h() / (p.soil.sound_speed + 1.0) * 0.99;
    Simulation sim(p, build_case(p), domain_grid(p));
    sim.prepare();
    for (int s = 0; s < 100; ++s)
        sim.step();
    for (auto _ : state)
        benchmark::DoNotOptimize(sim.step());
    const double particles = static_cast<double>(sim.state().soil.n);
    state.counters["particles"] = particles;
    state.counters["ns_per_particle_step"] =
        benchmark::Counter(particles * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
    state.counters["threads"] = static_cast<double>(state.range(1));
}

} // namespace

BENCHMARK(DryColumn)
    ->ArgsProduct({{20000}, {1, 2}})
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK(DamBreak)
    ->ArgsProduct({{20000, 80000}, {1, 2}})
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
