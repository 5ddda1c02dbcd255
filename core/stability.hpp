#pragma once
// Time-step limits of the explicit scheme (docs/formulation.md "Time integration"). A fixed dt is
// checked against them before a run starts; the caller turns violations into input errors.
#include "core/params.hpp"

#include <string>
#include <vector>

namespace mixsph {

struct TimeStepLimit {
    std::string name; ///< "acoustic", "viscous", "soil acoustic", "soil elastic", "force"
    double limit;     ///< largest stable dt for this criterion, s
    std::string why;  ///< the formula with numbers, for the message
    /// A limit of the soil's own step: multi-rate stepping checks numerics.dt against
    /// it, and the water's step (numerics.substeps dt) against the others.
    bool soil = false;
};

/// Every limit that applies to the case; the scheme is stable for dt <= min(limit) of the
/// soil's limits and substeps dt <= min(limit) of the others.
std::vector<TimeStepLimit> time_step_limits(const SimulationParams& p);

/// The largest number of soil steps of numerics.dt the water's step may hold: N dt
/// within every limit that is not the soil's; 1 when none allows 2.
int largest_substeps(const std::vector<TimeStepLimit>& limits, double dt);

/// A choice that is stable but likely inaccurate: the key that makes it, and why.
struct AccuracyWarning {
    std::string key;
    std::string message;
};

/// What a run of this case would get wrong without failing: weak compressibility with a
/// slow water sound speed.
std::vector<AccuracyWarning> accuracy_warnings(const SimulationParams& p);

/// Largest velocity the case can develop from rest (free fall over its height), m/s.
double expected_max_speed(const SimulationParams& p);

} // namespace mixsph
