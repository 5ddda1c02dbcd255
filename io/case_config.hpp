#pragma once
// From a validated Config to the plain structs core and runtime take, with the checks
// that involve several keys (a column larger than the tank, dt above its limit).
#include "core/params.hpp"
#include "io/config.hpp"

#include <string>

namespace mixsph::io {

/// What the run loop needs beyond the physics: the config's time, output, checkpoint
/// and limits sections (their defaults are these members' own, io/config_table.cpp).
struct RunSettings {
    std::string name;
    double end_time = 0;                       ///< s (time.end, required)
    double output_every = 0.02;                ///< simulated s between frames and series rows
    double progress_every = 10;                ///< wall-clock s between progress lines
    double checkpoint_every = 0.1;             ///< simulated s
    long checkpoint_every_steps = 0;           ///< 0 = off
    double checkpoint_every_wall_minutes = 30; ///< 0 = off
    int checkpoint_keep = 3;
    double max_wall_seconds = 0; ///< 0 = no limit
};

/// The most steps a run may take (2^53: every step count and t = step dt exact in a
/// double); to_case_config refuses a time.end beyond it.
inline constexpr double kMaxSteps = 9007199254740992.0;

struct CaseConfig {
    Config config;
    SimulationParams sim;
    RunSettings run;
    /// Valid, but likely not what was meant: `mixsph check` prints them, a run logs them.
    std::vector<ConfigError> warnings;
};

/// Throws ConfigErrors listing every problem: those the Config already carries and
/// every cross-key one (checks involving a key whose own value was invalid are skipped).
CaseConfig to_case_config(const Config& config);

/// Keys whose values differ between a run's stored config and a new one: `refused`
/// lists those that may not change on restart ("key: was X, now Y"), `allowed` those
/// documented as changeable (time.end, output and checkpoint cadence, limits).
struct ConfigDrift {
    std::vector<std::string> refused, allowed;
};
ConfigDrift config_drift(const Config& stored, const Config& now);

/// read_config + to_case_config: the one call `mixsph run` and `check` make.
CaseConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides);

} // namespace mixsph::io
