#pragma once
// Global diagnostics of a state (series.csv, progress, tests). Reductions run in
// particle order on one thread: a fixed order, so the numbers are reproducible.
#include "core/simulation_state.hpp"

namespace mixsph {

struct PhaseDiagnostics {
    double kinetic_energy = 0; ///< J per metre of depth (2D)
    double max_speed = 0;      ///< m/s
    double front = 0;          ///< largest x of the phase, m
    double max_height = 0;     ///< largest y of the phase, m
    double mass = 0;           ///< kg per metre of depth
};

PhaseDiagnostics water_diagnostics(const WaterParticles& w);
PhaseDiagnostics soil_diagnostics(const SoilParticles& s);

} // namespace mixsph
