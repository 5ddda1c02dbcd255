#include "runtime/case_plan.hpp"

#include "core/case_builder.hpp"
#include "runtime/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sys/resource.h>
#include <unistd.h>

namespace mixsph::runtime {

std::int64_t steps_to(double end_time, double dt) {
    // to_case_config bounds end_time / dt by io::kMaxSteps; saturate rather than overflow
    // for any caller that did not go through it
    const double steps = std::ceil(end_time / dt - 1e-9);
    if (!(steps < 9.2e18)) return std::numeric_limits<std::int64_t>::max();
    return std::llround(steps);
}

double physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0;
}

double usable_memory_bytes() {
    double have = physical_memory_bytes();
    struct rlimit lim {};
    if (::getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
        const double as = static_cast<double>(lim.rlim_cur);
        have = have > 0 ? std::min(have, as) : as;
    }
    return have;
}

std::optional<io::ConfigError> memory_refusal(const io::CaseConfig& cc) {
    const double have = usable_memory_bytes();
    const double n = estimated_particle_count(cc.sim);
    const double need = n * kBytesPerParticle;
    if (!(have > 0) || !(need > have)) return std::nullopt;
    char b[320];
    std::snprintf(b, sizeof b,
                  "%.4g m makes about %.3g particles, which need at least %.3g GB at %.0f "
                  "bytes a particle (docs/performance.md); this process may use %.3g GB (the "
                  "machine's physical memory, or ulimit -v if less): use a coarser "
                  "resolution.dx",
                  cc.sim.resolution.dx, n, need / 1e9, kBytesPerParticle, have / 1e9);
    return io::ConfigError(cc.config.where("resolution.dx"), "resolution.dx", b);
}

std::string case_plan(const io::CaseConfig& cc) {
    const SimulationState s = build_case(cc.sim);
    const NumericsParams& num = cc.sim.numerics;
    const double dt = num.water_dt(); // the step the run counts
    const std::int64_t steps = steps_to(cc.run.end_time, dt);
    // a particle-step is one particle's advance by one step of the run (with its soil
    // sub-steps), the unit mixsph bench prices
    const double particle_steps =
        static_cast<double>(steps) * static_cast<double>(s.water.n + s.soil.n);
    // a frame at t = 0 and one each output interval to the end
    const long frames =
        static_cast<long>(std::floor(cc.run.end_time / cc.run.output_every + 1e-9)) + 1;
    char steps_text[160];
    if (num.substeps > 1)
        std::snprintf(steps_text, sizeof steps_text,
                      "%lld water steps of %.3g s, each %d soil steps of %.3g s,",
                      static_cast<long long>(steps), dt, num.substeps, num.dt);
    else
        std::snprintf(steps_text, sizeof steps_text, "%lld steps of %.3g s",
                      static_cast<long long>(steps), dt);
    char line[640];
    std::snprintf(
        line, sizeof line,
        "%zu water + %zu soil particles (+ %zu wall); %s to t = %g s: "
        "%.3g particle-steps, %s of wall time (h:mm:ss) for each 100 ns per particle-step "
        "(mixsph bench measures it); %ld frames, a checkpoint every %g s",
        s.water.n, s.soil.n, s.walls.n, steps_text, cc.run.end_time, particle_steps,
        format_duration(particle_steps * 100e-9).c_str(), frames, cc.run.checkpoint_every);
    return line;
}

} // namespace mixsph::runtime
