#pragma once
// One case advancing in time. Owns the state, the derived constants and the per-step
// scratch; step() is the only place that knows the order of the passes.
#include "core/coupling/coupling_terms.hpp"
#include "core/coupling/soil_water_pairs.hpp"
#include "core/params.hpp"
#include "core/scratch.hpp"
#include "core/simulation_state.hpp"
#include "core/soil/drucker_prager.hpp"
#include "core/soil/soil_rates.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/cell_sort.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/thread_split.hpp"
#include "core/step_timings.hpp"
#include "core/water/equation_of_state.hpp"
#include "core/water/water_rates.hpp"

#include <cstddef>
#include <string>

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
    // it keeps pointers into its own state (water_columns_ ...)
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Advances one time step (kick-drift-kick, see integrator.md in docs/).
    StepHealth step();

    const SimulationState& state() const { return state_; }
    SimulationState& state() { return state_; }
    const SimulationParams& params() const { return params_; }
    const CellGrid& grid() const { return grid_; }
    const TaitEOS& eos() const { return eos_; }
    const WendlandQuintic2D& kernel() const { return kernel_; }
    const WaterScratch& water_scratch() const { return wsc_; }
    const DruckerPrager& soil_model() const { return soil_model_; }
    /// Per-part wall time of the steps taken since timings were enabled (benchmarks).
    StepTimings& timings() { return timings_; }

    /// Hydrostatic intrinsic density at height y (reference surface of the case).
    double hydrostatic_density(double y) const;
    double hydrostatic_pressure(double y) const;

    /// Sorts by cell and evaluates the rates at the current state, without advancing:
    /// what a fresh start or a restart does before its first step.
    StepHealth prepare();

    /// For a state read from a checkpoint: rebuilds the derived structures (cell sort,
    /// tables) without re-evaluating the rates, which the checkpoint carries.
    StepHealth resume();

  private:
    StepHealth sort_particles();
    std::string describe_first_escape() const;
    void evaluate_rates();
    void water_equation_of_state();
    /// Tait7: the branch-free gamma = 7 EOS; Mirrors: also the float mirrors.
    template <class Tait7, class Mirrors> void water_equation_of_state_with(Tait7, Mirrors);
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
    void water_rates();
    template <class Real, bool DeltaGradient> void water_rates_in();
    template <ViscousForm Viscous, bool NextStress, class Real, bool DeltaGradient>
    void water_rates_with();
    // soil passes (simulation_soil.cpp)
    /// The Shepard extrapolation of the (predicted) soil onto a point: walls, platen.
    WallSoilExtrapolationEval soil_extrapolation_at(double x, double y) const;
    void soil_wall_extrapolation();
    void soil_velocity_gradient();
    void soil_stress_rates();
    void soil_rates();
    template <bool Hourglass, class Real> void soil_rates_with();
    bool soil_pairs_single() const; ///< the soil-soil passes run in float
    /// The float mirrors of the soil sources, after the prediction (and its drag).
    void soil_mirrors();
    // The kicks and predictions are orphaned loops (`omp for nowait`): the caller opens
    // the parallel region, so that a phase's loops share one region.
    void water_kick(double half_dt);
    void water_predict(double half_dt);
    void soil_kick(double half_dt);
    void soil_predict(double half_dt);
    /// The rates' inputs predicted to n+1 (v*, rho*, stress*), every phase.
    void predict(double half_dt);
    void soil_smooth_stress();
    // the loading platen (simulation_platen.cpp)
    bool has_platen() const { return state_.platen.n > 0; }
    /// The surcharge's rise f(t_{n+1}) at the time the rates are evaluated, and q f.
    double surcharge_factor_at_rates() const;
    double surcharge_at_rates() const;
    void platen_kick(double half_dt);
    void platen_predict(double half_dt);
    void platen_sources();
    void platen_acceleration();
    // coupling passes (simulation_coupling.cpp)
    /// The soil-water pair arrays are stored in float (coupling.pair_precision).
    bool coupling_pairs_single() const;
    void volume_fraction_rate();
    template <class Real> void volume_fraction_rate_with();
    void reinitialise_volume_fraction();
    /// 1 - the part of the kernel support at (x, y) the walls take (docs/coupling.md).
    double support_inside_tank(double x, double y) const;
    void initial_mixture();
    void pore_pressure_gradient();
    template <class Real> void pore_pressure_gradient_with();
    /// Lists the soil-water pairs and the walls' share of their supports (after a drift).
    void soil_water_pair_list();
    void drag_stiffness(double tau);
    template <class Real> void drag_stiffness_with(double tau);
    /// Where the half-step of drag sits against the kick by the other forces; on the
    /// prediction it acts on the predicted velocities the rates are evaluated with.
    enum class DragPlacement { BeforeKick, AfterKick, OnPrediction };
    void drag_step(double tau, DragPlacement placement);
    template <class Real> void drag_step_with(double tau, DragPlacement placement);
    StepHealth health() const;

    SimulationParams params_;
    SimulationState state_;
    CellGrid grid_;
    WendlandQuintic2D kernel_;
    TaitEOS eos_;
    WaterRateConstants rate_constants_;
    double gravity_ = 9.81;
    double reference_surface_ = 0;

    CellTable water_cells_, soil_cells_, wall_cells_, platen_cells_;
    /// Each moving phase's arrays, which the sort permutes together and health() scans
    /// (gathered once: building the registries every step was 20 us of heap work).
    RegistryColumns water_columns_, soil_columns_, platen_columns_;
    /// Per cell: no wall particle within the row ranges of a point in it (the walls
    /// never move), so support_inside_tank need not search.
    std::vector<char> wall_free_cell_;
    CellSorter sorter_;
    std::vector<RealColumn> permute_scratch_; ///< one per thread
    IndexColumn permute_index_scratch_;
    WaterScratch wsc_;
    WallScratch wlsc_;
    SoilScratch ssc_;
    WallSoilScratch wssc_;
    WallSoilScratch psc_;    ///< what the soil sees of the platen's particles
    RealColumn platen_fy_;   ///< per soil particle: m a_y from its platen neighbours
    RealColumn soil_volume_; ///< m / rho per soil particle, for the normalised P-19
    SoilRateConstants soil_constants_;
    SoilRateConstantsT<float> soil_constants_f_;
    DruckerPrager soil_model_;
    DragScratch water_drag_, soil_drag_;
    SoilWaterPairs soil_water_pairs_;
    PairScratch pair_scratch_;
    /// The pair list holds for the positions since the last drift (and sort).
    bool soil_water_pairs_current_ = false;
    Conductivity conductivity_;
    /// The drag stiffness depends on positions, phi and rho only, which do not change
    /// between the drag that closes a step and the one that opens the next: the second
    /// reuses it (bit-identical to recomputing, so a restart, which recomputes, agrees).
    bool drag_stiffness_current_ = false;
    /// The water's viscous stress (WaterParticles::txx...) holds the previous rates
    /// pass's: false on a fresh start and after a checkpoint without it.
    bool viscous_stress_valid_ = false;
    bool delta_gradient_valid_ = false; ///< water.Gx/Gy hold the last rates pass's gradients
    /// The loops' per-thread ranges (core/thread_split.hpp), one split per index space,
    /// each timed by its largest loop: water (the rates pass), soil (the soil rates),
    /// soil-major pair loops (the drag impulses) and the water in contact with soil (the
    /// drag's water sums).
    ThreadSplit water_split_, soil_split_, pair_split_, contact_split_;
    StepTimings timings_;
    double soil_delta_coeff_ = 0;
};

} // namespace mixsph
