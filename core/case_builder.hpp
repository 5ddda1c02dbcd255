#pragma once
// Builds a case's geometry and analytic initial state (docs/formulation.md "Walls and initial
// state"): tank walls, water bodies in hydrostatic equilibrium, zero velocities. No settling run.
#include "core/params.hpp"
#include "core/simulation_state.hpp"
#include "core/sph/cell_grid.hpp"

namespace mixsph {

/// Height of the still water surface the hydrostatic reference is measured from.
double reference_water_surface(const SimulationParams& p);

/// The domain grid: the tank with its walls plus room above for splashes.
CellGrid domain_grid(const SimulationParams& p);

/// Particles of the case at t = 0.
SimulationState build_case(const SimulationParams& p);

/// The particles build_case makes (water, soil and walls), estimated from the areas the
/// case fills, without building it: at least the count, up to about twice it (a soil
/// column under water counts twice). For refusing a case too large before allocating it.
double estimated_particle_count(const SimulationParams& p);

/// Bytes a particle takes at least, measured at 1M particles (docs/performance.md, 839
/// bytes; 1,826 at 17k, where the binary dominates).
inline constexpr double kBytesPerParticle = 840;

} // namespace mixsph
