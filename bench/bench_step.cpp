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

/// Counters every step benchmark reports: particles, threads, and ns per particle-step
/// (wall time / (iterations x particles)).
void report_per_particle(benchmark::State& state, double particles, double threads) {
    state.counters["particles"] = particles;
    state.counters["ns_per_particle_step"] =
        benchmark::Counter(particles * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
    state.counters["threads"] = threads;
}

/// Builds the case, lets it run `warmup` steps, then times whole steps on `threads`
/// threads; ns per particle-step counts the particles of every phase.
void time_steps(benchmark::State& state, const SimulationParams& p, int warmup, int threads) {
    omp_set_num_threads(threads);
    Simulation sim(p, build_case(p), domain_grid(p));
    sim.prepare();
    for (int s = 0; s < warmup; ++s)
        sim.step();
    for (auto _ : state)
        benchmark::DoNotOptimize(sim.step());
    const auto& st = sim.state();
    report_per_particle(state, static_cast<double>(st.water.n + st.soil.n), threads);
}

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
    // 100 warm-up steps: the column starts to move
    time_steps(state, dam_break(state.range(0)), 100, static_cast<int>(state.range(1)));
}

/// Dry soil column (Table 1 soil, theta = 25 deg), aspect ratio 0.8, ~n soil particles.
void DryColumn(benchmark::State& state) {
    const long n = state.range(0);
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    const double L = 0.06, H = 0.048;
    p.column = {L, H};
    p.tank = {5 * L, 1.5 * H, 0.0};
    p.resolution.dx = std::sqrt(L * H / n);
    p.numerics.dt = 0.3 * p.h() / (p.soil.sound_speed + 1.0) * 0.99;
    time_steps(state, p, 100, static_cast<int>(state.range(1)));
}

/// The paper's loose submerged collapse at its resolution (dx = 1.25 mm: 15,360 water
/// and 1,824 soil particles), the full two-phase step; ns per particle-step counts both
/// phases' particles.
SimulationParams submerged_loose() {
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    p.column = {0.06, 0.048};
    p.tank = {0.30, 0.12, 0.08};
    p.soil.density = 2700;
    p.soil.friction_angle_deg = 5;
    p.soil.volume_fraction = 0.55;
    p.coupling.conductivity = 0.005;
    p.numerics.dt = 2.5e-6;
    return p;
}

void SubmergedLoose(benchmark::State& state) {
    // 2000 warm-up steps (5 ms): the column is moving
    time_steps(state, submerged_loose(), 2000, static_cast<int>(state.range(0)));
}

/// The same tank with water only (no column): the reference for the coupling's cost.
void WaterTank(benchmark::State& state) {
    SimulationParams p = submerged_loose();
    p.kind = CaseKind::HydrostaticTank;
    time_steps(state, p, 2000, static_cast<int>(state.range(0)));
}

} // namespace

BENCHMARK(SubmergedLoose)
    ->ArgsProduct({{1, 2}})
    ->ArgNames({"threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK(WaterTank)
    ->ArgsProduct({{1, 2}})
    ->ArgNames({"threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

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
