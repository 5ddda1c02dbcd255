#include "runtime/case_plan.hpp"

#include "core/case_builder.hpp"
#include "runtime/progress.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace mixsph::runtime {

std::int64_t steps_to(double end_time, double dt) {
    // to_case_config bounds end_time / dt by io::kMaxSteps; saturate rather than overflow
    // for any caller that did not go through it
    const double steps = std::ceil(end_time / dt - 1e-9);
    if (!(steps < 9.2e18)) return std::numeric_limits<std::int64_t>::max();
    return std::llround(steps);
}

std::string case_plan(const io::CaseConfig& cc) {
    const SimulationState s = build_case(cc.sim);
    const double dt = cc.sim.numerics.dt;
    const std::int64_t steps = steps_to(cc.run.end_time, dt);
    const double particle_steps =
        static_cast<double>(steps) * static_cast<double>(s.water.n + s.soil.n);
    // a frame at t = 0 and one each output interval to the end
    const long frames =
        static_cast<long>(std::floor(cc.run.end_time / cc.run.output_every + 1e-9)) + 1;
    char line[512];
    std::snprintf(
        line, sizeof line,
        "%zu water + %zu soil particles (+ %zu wall); %lld steps of %.3g s to t = %g s: "
        "%.3g particle-steps, %s of wall time (h:mm:ss) for each 100 ns per particle-step "
        "(mixsph bench measures it); %ld frames, a checkpoint every %g s",
        s.water.n, s.soil.n, s.walls.n, static_cast<long long>(steps), dt, cc.run.end_time,
        particle_steps, format_duration(particle_steps * 100e-9).c_str(), frames,
        cc.run.checkpoint_every);
    return line;
}

} // namespace mixsph::runtime
