#pragma once
// The water phase (docs/water.md): its equation of state and float mirrors, the walls'
// extrapolated pressure and velocity, the viscous stress, the density gradient of the
// delta term, the rates, and its part of the kick-drift-kick. It operates on the water
// of the SimulationState and owns everything derived from it.
#include "core/params.hpp"
#include "core/particles.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/thread_split.hpp"
#include "core/step_timings.hpp"
#include "core/water/equation_of_state.hpp"
#include "core/water/water_rates.hpp"
#include "core/water/water_scratch.hpp"

namespace mixsph {

/// What the coupling reads of the water, and what its drag changes.
struct WaterForCoupling {
    WaterParticles& particles; ///< phi, dphi, mass, rho; the drag changes vx, vy
    const CellTable& cells;
    RealColumn &vx, &vy;        ///< the velocities the rates see (the drag on the prediction)
    const RealColumn &vol, &p;  ///< m / rho and the pressure at the rates
    const RealColumn& wall_vol; ///< the walls' fixed volume
    const RealColumn& wall_p;   ///< the walls' extrapolated pressure
};

class WaterPhase {
  public:
    WaterPhase(const SimulationParams& params, const CellGrid& grid,
               const WendlandQuintic2D& kernel, WaterParticles& water, const CellTable& cells,
               const WallParticles& walls, const CellTable& wall_cells, StepTimings& timings);
    WaterPhase(const WaterPhase&) = delete;
    WaterPhase& operator=(const WaterPhase&) = delete;

    const TaitEOS& eos() const { return eos_; }
    const WaterScratch& scratch() const { return scratch_; }
    /// Room in the loops' per-thread ranges for `threads` threads.
    void reserve_threads(int threads) { split_.reserve(threads); }

    /// Hydrostatic intrinsic density and pressure at height y (the case's reference surface).
    double hydrostatic_density(double y) const;
    double hydrostatic_pressure(double y) const;

    /// For a state read from a checkpoint: which lagged fields (viscous stress, the delta
    /// term's gradients) it carried; the others are zeroed and derived at the next rates.
    void resumed();
    /// A fresh coupled start, once phi is set: the hydrostatic partial density phi rho~^H(y)
    /// and the mass of the lattice volume dx^2.
    void start_hydrostatic_mixture();

    // The kick, drift and prediction are orphaned loops (`omp for nowait`): the caller
    // opens the parallel region, so that the phases' loops share one region.
    void kick(double half_dt);
    void drift(double dt);
    /// The rates' inputs predicted to n+1 (v*, rho*, phi*).
    void predict(double half_dt);

    /// The rates at the predicted state: the equation of state, the walls, the viscous
    /// stress and the fused rates pass. dphi is left 0 for the coupling to set.
    void rates();

    WaterForCoupling for_coupling();

  private:
    void equation_of_state();
    /// Tait7: the branch-free gamma = 7 EOS; Mirrors: also the float mirrors.
    template <class Tait7, class Mirrors> void equation_of_state_with(Tait7, Mirrors);
    void wall_extrapolation();
    /// The renormalised gradient of rho_dev by a pass of its own, for
    /// water.delta_correction: gradient, when the last rates pass left none (it sums them
    /// alongside for the next step, as the lagged viscous stress).
    void delta_gradient();
    template <class Real> void delta_gradient_with();
    /// The float mirrors of the carried gradients, after the sort moved them.
    void delta_gradient_mirrors();
    /// The viscous stress from this step's velocities by a pass of its own: of the walls
    /// and, unless the rates pass is to compute it (lagged), of the water.
    void viscous_stresses(bool water_targets);
    template <class Real> void viscous_stresses_with(bool water_targets);
    bool lagged_viscous_stress() const;
    void rates_pass();
    template <class Real, bool DeltaGradient> void rates_pass_in();
    template <ViscousForm Viscous, bool NextStress, class Real, bool DeltaGradient>
    void rates_pass_with();

    const SimulationParams& params_;
    const CellGrid& grid_;
    const WendlandQuintic2D kernel_;
    WaterParticles& particles_;
    const CellTable& cells_;
    const WallParticles& walls_;
    const CellTable& wall_cells_;
    StepTimings& timings_;
    const TaitEOS eos_;
    WaterRateConstants rate_constants_;
    const double gravity_;
    const double reference_surface_;
    WaterScratch scratch_;
    WallScratch wall_scratch_; ///< the walls as the water sees them
    /// Every water loop's ranges, timed by the rates pass.
    ThreadSplit split_;
    /// The water's viscous stress (WaterParticles::txx...) holds the previous rates
    /// pass's: false on a fresh start and after a checkpoint without it.
    bool viscous_stress_valid_ = false;
    bool delta_gradient_valid_ = false; ///< water.Gx/Gy hold the last rates pass's gradients
};

} // namespace mixsph
