// Cost of committing one checkpoint (write, fsync, read back and compare, SHA-256,
// rename, directory fsync) for the dam break at a given particle count:
//   build/mixsph_bench_checkpoint --benchmark_filter=Checkpoint
#include "core/case_builder.hpp"
#include "runtime/checkpoint_store.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

using namespace mixsph;

namespace {
void Checkpoint(benchmark::State& state) {
    SimulationParams p;
    const double a = 0.05715;
    p.column = {a, 2 * a};
    p.tank = {4 * a, 3 * a, 0.0};
    p.resolution.dx = a / std::sqrt(state.range(0) / 2.0);
    SimulationState s = build_case(p);
    const std::string dir = std::filesystem::temp_directory_path() / "mixsph_bench_checkpoint";
    std::filesystem::remove_all(dir);
    runtime::CheckpointStore store(dir, 2);
    io::CheckpointMeta meta;
    meta.dt = 1e-5;
    meta.config_yaml = "bench";
    const std::vector<io::PhaseRef> phases = s.phases();
    for (auto _ : state) {
        ++meta.step;
        store.write(meta, phases, [] { return false; });
    }
    state.counters["particles"] = static_cast<double>(s.water.n + s.walls.n);
    state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(store.list().front()));
    std::filesystem::remove_all(dir);
}
} // namespace

BENCHMARK(Checkpoint)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
