#include "runtime/progress.hpp"

#include <cmath>
#include <cstdio>

namespace mixsph::runtime {

std::string format_duration(double s) {
    if (s < 0 || !std::isfinite(s)) return "?";
    const long t = std::lround(s);
    char b[32];
    if (t >= 86400)
        std::snprintf(b, sizeof b, "%ldd%02ldh%02ldm", t / 86400, (t % 86400) / 3600,
                      (t % 3600) / 60);
    else
        std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t % 3600) / 60, t % 60);
    return b;
}

ProgressMeter::ProgressMeter(double start_time, double end_time, std::int64_t start_step,
                             double wall_now)
    : end_time_(end_time), last_wall_(wall_now), last_time_(start_time), last_step_(start_step) {}

void ProgressMeter::sample(double sim_time, std::int64_t step, double wall_now) {
    const double dw = wall_now - last_wall_;
    if (dw > 0) {
        const double rs = (step - last_step_) / dw, rt = (sim_time - last_time_) / dw;
        // exponential smoothing; the first sample sets the rate
        rate_steps_ = rate_steps_ > 0 ? 0.5 * rate_steps_ + 0.5 * rs : rs;
        rate_sim_ = rate_sim_ > 0 ? 0.5 * rate_sim_ + 0.5 * rt : rt;
    }
    last_wall_ = wall_now;
    last_time_ = sim_time;
    last_step_ = step;
}

double ProgressMeter::eta_seconds(double sim_time) const {
    if (rate_sim_ <= 0) return -1;
    return std::max(0.0, (end_time_ - sim_time) / rate_sim_);
}

std::string ProgressMeter::line(double sim_time, std::int64_t step) const {
    char b[200];
    std::snprintf(b, sizeof b, "step %lld  t = %.5f / %.5f s (%.1f%%)  %.0f steps/s  ETA %s",
                  static_cast<long long>(step), sim_time, end_time_,
                  end_time_ > 0 ? 100.0 * sim_time / end_time_ : 0.0, rate_steps_,
                  format_duration(eta_seconds(sim_time)).c_str());
    return b;
}

} // namespace mixsph::runtime
