#pragma once
// The soil phase and its loading platen (docs/soil.md): the walls' extrapolated stress
// and velocity, the velocity gradient, the Drucker-Prager stress rate, the rates, the
// stress regularisation, and the soil's part of the kick-drift-kick. It operates on the
// soil and platen of the SimulationState and owns everything derived from them.
//
// One soil step, of the soil and its platen, is the call sequence
//   kick(dt/2)  drift(dt)  [the sort]  predict(dt/2)  rates({grad p, t_{n+1}})  kick(dt/2)
//   smooth_stress() on its schedule
// with what it takes of the water as the inputs of rates() (and the drag, which changes
// the velocities for_coupling() offers): Simulation::step runs it once per step,
// interleaved with the water's and the coupling's passes.
#include "core/params.hpp"
#include "core/particles.hpp"
#include "core/soil/drucker_prager.hpp"
#include "core/soil/soil_rates.hpp"
#include "core/soil/soil_scratch.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/thread_split.hpp"
#include "core/step_timings.hpp"

namespace mixsph {

/// What the coupling reads of the soil, and what its drag changes.
struct SoilForCoupling {
    SoilParticles& particles; ///< positions, mass, rho; the drag changes vx, vy
    const CellTable& cells;
    RealColumn &vx, &vy; ///< the velocities the rates see (the drag on the prediction)
};

/// What the soil's rates take from outside the soil.
struct SoilRateInputs {
    PorePressureGradient pore_pressure_gradient; ///< of the water; zero without it
    double time;                                 ///< t_{n+1}, for the surcharge's rise
};

class SoilPhase {
  public:
    SoilPhase(const SimulationParams& params, const CellGrid& grid, const WendlandQuintic2D& kernel,
              SoilParticles& soil, const CellTable& cells, PlatenParticles& platen,
              const CellTable& platen_cells, const WallParticles& walls,
              const CellTable& wall_cells, StepTimings& timings);
    SoilPhase(const SoilPhase&) = delete;
    SoilPhase& operator=(const SoilPhase&) = delete;

    const DruckerPrager& model() const { return model_; }
    bool has_platen() const { return platen_.n > 0; }
    void reserve_threads(int threads) { split_.reserve(threads); }

    // The kick, drift and prediction are orphaned loops (`omp for nowait`): the caller
    // opens the parallel region, so that the phases' loops share one region. The
    // platen's part (a few particles) runs on the region's master thread.
    void kick(double half_dt);
    void drift(double dt);
    /// The rates' inputs predicted to n+1 (v*, rho*, the stress* after its return mapping).
    void predict(double half_dt);

    /// The rates of the soil and the platen at the predicted state.
    void rates(const SoilRateInputs& in);
    /// The stress regularisation (soil.stress_smoothing_every).
    void smooth_stress();

    SoilForCoupling for_coupling();

  private:
    /// The Shepard extrapolation of the (predicted) soil onto a point: walls, platen.
    WallSoilExtrapolationEval extrapolation_at(double x, double y) const;
    void wall_extrapolation();
    void velocity_gradient();
    void stress_rates();
    void rates_pass(const PorePressureGradient& gp, double time);
    template <bool Hourglass, class Real>
    void rates_pass_on_floor(const PorePressureGradient& gp, double time);
    template <bool Hourglass, class Real, bool CoulombFloor>
    void rates_pass_with(const PorePressureGradient& gp, double time);
    bool pairs_single() const; ///< the soil-soil passes run in float
    /// The float mirrors of the soil sources, after the prediction (and its drag).
    void mirrors();
    // the loading platen (core/soil/platen.cpp); serial
    void platen_kick(double half_dt);
    void platen_drift(double dt);
    void platen_predict(double half_dt);
    /// The surcharge's rise f(t) and q f at the time t the rates are evaluated.
    double surcharge_factor(double time) const;
    double surcharge(double time) const;
    void platen_sources(double time);
    void platen_acceleration(double time);

    const SimulationParams& params_;
    const CellGrid& grid_;
    const WendlandQuintic2D kernel_;
    SoilParticles& particles_;
    const CellTable& cells_;
    PlatenParticles& platen_;
    const CellTable& platen_cells_;
    const WallParticles& walls_;
    const CellTable& wall_cells_;
    StepTimings& timings_;
    const double gravity_;               ///< its magnitude
    const double gravity_x_, gravity_y_; ///< in the tank's frame (tank.incline_deg)
    const double floor_mu_;              ///< tan(delta) of a Coulomb floor
    SoilRateConstants constants_;
    SoilRateConstantsT<float> constants_f_;
    double delta_coeff_ = 0; ///< 2 delta h c_s
    DruckerPrager model_;
    SoilScratch scratch_;
    WallSoilScratch wall_scratch_;   ///< the walls as the soil sees them
    WallSoilScratch platen_scratch_; ///< what the soil sees of the platen's particles
    RealColumn platen_force_y_;      ///< per soil particle: m a_y from its platen neighbours
    /// Every soil loop's ranges, timed by the rates pass.
    ThreadSplit split_;
};

} // namespace mixsph
