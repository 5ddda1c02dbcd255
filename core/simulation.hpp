#pragma once
// One case advancing in time. Owns the state, its sort by cell and the three phases
// (water, soil with its platen, and their coupling), which own everything derived from
// it; step() is the only place that knows the order of the passes.
//
// In core/, "paper Eq. (n)" is equation n of Wang, Wang, Peng & Meng (2017), the two-fluid
// model this code implements; docs/formulation.md gives the equations as implemented.
#include "core/coupling/coupling.hpp"
#include "core/params.hpp"
#include "core/simulation_state.hpp"
#include "core/soil/soil_phase.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/cell_sort.hpp"
#include "core/sph/kernel.hpp"
#include "core/step_timings.hpp"
#include "core/water/water_phase.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace mixsph {

/// What went wrong in a step, if anything (physics failure, exit code 4).
struct StepHealth {
    std::size_t escaped = 0;    ///< particles outside the domain grid
    std::size_t non_finite = 0; ///< particles with a NaN/inf in position, velocity or density
    std::int64_t first_bad_id = -1;
    std::string first_bad_field;
    /// When particles escaped: the one of lowest id, where and how fast it went
    std::string first_escape;
    bool ok() const { return escaped == 0 && non_finite == 0; }
};

class Simulation {
  public:
    Simulation(const SimulationParams& params, SimulationState state, const CellGrid& grid);
    // the phases keep references into its own state
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Advances one time step (kick-drift-kick, docs/architecture.md).
    StepHealth step();

    const SimulationState& state() const { return state_; }
    SimulationState& state() { return state_; }
    const SimulationParams& params() const { return params_; }
    const CellGrid& grid() const { return grid_; }
    const TaitEOS& eos() const { return water_.eos(); }
    const WendlandQuintic2D& kernel() const { return kernel_; }
    const WaterScratch& water_scratch() const { return water_.scratch(); }
    const DruckerPrager& soil_model() const { return soil_.model(); }
    /// Per-part wall time of the steps taken since timings were enabled (benchmarks).
    StepTimings& timings() { return timings_; }

    /// Hydrostatic intrinsic density at height y (reference surface of the case).
    double hydrostatic_density(double y) const { return water_.hydrostatic_density(y); }
    double hydrostatic_pressure(double y) const { return water_.hydrostatic_pressure(y); }

    /// Sorts by cell and evaluates the rates at the current state, without advancing:
    /// what a fresh start or a restart does before its first step.
    StepHealth prepare();

    /// For a state read from a checkpoint: rebuilds the derived structures (cell sort,
    /// tables) without re-evaluating the rates, which the checkpoint carries.
    StepHealth resume();

  private:
    /// Sorts the walls by cell, once (they never move): their order is part of the
    /// built geometry.
    CellTable sorted_walls();
    StepHealth sort_particles();
    std::string describe_first_escape() const;
    bool coupled() const { return state_.water.n > 0 && state_.soil.n > 0; }
    void evaluate_rates();
    /// The water's rates and the coupling's: the volume fraction's rate and the
    /// pore-pressure gradient on the soil (into its between-step columns).
    void water_and_coupling_rates();
    /// The soil's rates at the end of soil step `soil_step_end` (counted from 1), with
    /// the pore-pressure gradient its columns hold.
    void soil_rates(std::int64_t soil_step_end);
    void smooth_stress_on_schedule(std::int64_t soil_step_end);
    /// Single-rate: everything at numerics.dt (the reference scheme).
    StepHealth single_rate_step();
    /// Multi-rate: the water at substeps dt, the soil in substeps of dt inside it.
    StepHealth multi_rate_step();
    /// One soil step inside a multi-rate step; the particles that escaped the grid.
    std::size_t soil_step(std::int64_t soil_step_end);
    std::size_t sort_soil_within_water_step();
    /// The rates' inputs predicted to n+1 (v*, rho*, stress*), every phase.
    void predict(double half_dt);
    /// Both phases' half kick and drift over dt, and their closing half kick.
    void kick_and_drift(double dt);
    void closing_kick(double dt);
    void drag_step(double tau, Coupling::DragPlacement placement);
    StepHealth health() const;

    SimulationParams params_;
    SimulationState state_;
    CellGrid grid_;
    WendlandQuintic2D kernel_;
    StepTimings timings_;
    CellSorter sorter_;
    std::vector<RealColumn> permute_scratch_; ///< one per thread
    IndexColumn permute_index_scratch_;
    CellTable wall_cells_; ///< declared after the sorter, which sorts the walls into it
    CellTable water_cells_, soil_cells_, platen_cells_;
    /// Each moving phase's arrays, which the sort permutes together and health() scans
    /// (gathered once: building the registries every step was 20 us of heap work).
    RegistryColumns water_columns_, soil_columns_, platen_columns_;
    WaterPhase water_;
    SoilPhase soil_;
    Coupling coupling_;
};

} // namespace mixsph
