#pragma once
// `mixsph bench CONFIG`: the cost of a case's step, in ns per particle-step in total and
// per part (sort, water, soil, coupling, update), steps per second, wall seconds per
// simulated second and peak memory, for each thread count (and numerics.substeps) asked
// (docs/performance.md). A step is the run's step, the water's (with its soil sub-steps).
// Measures; asserts nothing.
#include <string>
#include <vector>

namespace mixsph::runtime {

struct BenchOptions {
    std::string config_path;
    std::vector<std::string> overrides;
    long particles = 0; ///< > 0: scale dx (and dt with it) to about this many particles
    long steps = 200;
    long warmup = 50;
    std::vector<int> threads = {1, 2};
    bool json = false;
    /// also time, for each thread count N > 1, N one-thread copies at once: what the
    /// machine gives N independent runs, the ceiling of an N-thread speed-up on it
    bool side_by_side = false;
    /// also each pass's time by name (core's PassTimer), per thread count
    bool passes = false;
    /// numerics.substeps values ("auto" or a number) to time the case with, each at
    /// every thread count, in one run; empty: the config's own
    std::vector<std::string> substeps;
};

int bench_command(const BenchOptions& opt);

} // namespace mixsph::runtime
