#pragma once
// Progress and ETA from the measured step rate, smoothed over the last reporting
// window so a slow start (or a checkpoint write) does not distort the estimate.
#include <cstdint>
#include <string>

namespace mixsph::runtime {

class ProgressMeter {
  public:
    ProgressMeter(double start_time, double end_time, std::int64_t start_step, double wall_now);

    /// Records a sample; returns true when a progress line is due (every `cadence` s).
    bool due(double wall_now, double cadence) const { return wall_now - last_wall_ >= cadence; }
    void sample(double sim_time, std::int64_t step, double wall_now);

    double steps_per_second() const { return rate_steps_; }
    /// Seconds of wall time to reach the end time, or -1 when not yet known.
    double eta_seconds(double sim_time) const;
    std::string line(double sim_time, std::int64_t step) const;

  private:
    double end_time_;
    double last_wall_, last_time_;
    std::int64_t last_step_;
    double rate_steps_ = 0, rate_sim_ = 0; ///< steps/s and simulated s per wall s
};

std::string format_duration(double seconds);

} // namespace mixsph::runtime
