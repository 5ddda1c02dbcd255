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

} // namespace mixsph
