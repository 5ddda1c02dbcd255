#pragma once
// What a run of a case will be, from its config alone, before any of it is spent: its
// particles, its steps and their product (what `mixsph bench` prices per unit), and the
// frames and checkpoints it will write. `mixsph check` prints it.
#include "io/case_config.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace mixsph::runtime {

/// The step count of a run from t = 0 to end_time at a fixed dt: the last step may
/// overshoot end_time by less than dt / 2.
std::int64_t steps_to(double end_time, double dt);

/// This machine's physical memory in bytes (sysconf: pages x page size), 0 if unknown.
double physical_memory_bytes();

/// The memory this process may use: the physical memory, or the address-space limit
/// (ulimit -v, RLIMIT_AS) when that is less; 0 if neither is known.
double usable_memory_bytes();

/// The error for a case whose particles (estimated_particle_count) need more memory, at
/// kBytesPerParticle each, than usable_memory_bytes(): at
/// resolution.dx, naming the memory needed and the memory there is. nullopt when it fits
/// or the memory is unknown. `mixsph check` refuses such a case before building it.
std::optional<io::ConfigError> memory_refusal(const io::CaseConfig& cc);

/// One line: particles of each phase, steps, particle-steps and what each 100 ns per
/// particle-step of them costs in hours, frames and checkpoints.
std::string case_plan(const io::CaseConfig& cc);

} // namespace mixsph::runtime
