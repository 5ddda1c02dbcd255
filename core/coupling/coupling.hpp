#pragma once
// The coupling of the water and the soil (docs/coupling.md): the soil-water pair list,
// the water's volume fraction and its rate, the pore-pressure gradient on the soil, and
// the implicit inter-phase drag. It owns the pairs and everything derived from them; it
// reads and changes the two phases through what each offers it (WaterForCoupling,
// SoilForCoupling), and gives the soil its pore-pressure gradient.
#include "core/coupling/coupling_scratch.hpp"
#include "core/coupling/coupling_terms.hpp"
#include "core/coupling/soil_water_pairs.hpp"
#include "core/params.hpp"
#include "core/particles.hpp"
#include "core/soil/soil_phase.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/thread_split.hpp"
#include "core/step_timings.hpp"
#include "core/water/water_phase.hpp"

#include <vector>

namespace mixsph {

class Coupling {
  public:
    Coupling(const SimulationParams& params, const CellGrid& grid, const WendlandQuintic2D& kernel,
             std::size_t water_count, std::size_t soil_count, const WallParticles& walls,
             const CellTable& wall_cells, StepTimings& timings);
    Coupling(const Coupling&) = delete;
    Coupling& operator=(const Coupling&) = delete;

    void reserve_threads(int threads);
    /// After a sort: the pairs hold indices, which the sort permutes, and the drag
    /// stiffness positions.
    void particles_sorted();

    /// Where the half-step of drag sits against the kick by the other forces; on the
    /// prediction it acts on the predicted velocities the rates are evaluated with.
    enum class DragPlacement { BeforeKick, AfterKick, OnPrediction };
    /// Half a step (tau) of implicit drag on both phases' velocities. `soil_step`: a
    /// soil step's drag inside a multi-rate water step, where the pairs stay listed
    /// until the soil's order changes (the stiffness of this tau is kept meanwhile).
    void drag_step(double tau, DragPlacement placement, const WaterForCoupling& water,
                   const SoilForCoupling& soil, bool soil_step = false);
    /// The water's dphi/dt from the soil's motion relative to it.
    void volume_fraction_rate(const WaterForCoupling& water, const SoilForCoupling& soil);
    /// The water's phi from the soil around it, with the walls' share of the support.
    void reinitialise_volume_fraction(const WaterForCoupling& water, const SoilForCoupling& soil);
    /// The gradient of the water's pressure at each soil particle, for the soil's rates:
    /// into its between-step columns SoilParticles::gpx, gpy.
    void pore_pressure_gradient(const WaterForCoupling& water, const SoilForCoupling& soil);

  private:
    /// The soil-water pair arrays are stored in float (coupling.pair_precision).
    bool pairs_single() const;
    template <class Real>
    void volume_fraction_rate_with(const WaterForCoupling& water, const SoilForCoupling& soil);
    /// 1 - the part of the kernel support at (x, y) the walls take (docs/coupling.md).
    double support_inside_tank(double x, double y, const RealColumn& wall_vol) const;
    template <class Real>
    void pore_pressure_gradient_with(const WaterForCoupling& water, const SoilForCoupling& soil);
    /// Lists the soil-water pairs and the walls' share of their supports (after a drift).
    void pair_list(const WaterForCoupling& water, const SoilForCoupling& soil);
    void drag_stiffness(double tau, const WaterForCoupling& water, const SoilForCoupling& soil);
    template <class Real>
    void drag_stiffness_with(double tau, const WaterForCoupling& water,
                             const SoilForCoupling& soil);
    template <class Real>
    void drag_step_with(double tau, DragPlacement placement, const WaterForCoupling& water,
                        const SoilForCoupling& soil);

    const SimulationParams& params_;
    const CellGrid& grid_;
    const WendlandQuintic2D kernel_;
    const WallParticles& walls_;
    const CellTable& wall_cells_;
    StepTimings& timings_;
    const double gravity_;
    /// Per cell: no wall particle within the row ranges of a point in it (the walls
    /// never move), so support_inside_tank need not search.
    std::vector<char> wall_free_cell_;
    Conductivity conductivity_;
    SoilWaterPairs pairs_;
    PairScratch pair_scratch_;
    DragScratch water_drag_, soil_drag_;
    RealColumn soil_volume_; ///< m / rho per soil particle, for the normalised phi
    /// The pair list holds for the positions since the last drift (and sort).
    bool pairs_current_ = false;
    /// The drag stiffness depends on positions, phi and rho only, which do not change
    /// between the drag that closes a step and the one that opens the next: the second
    /// reuses it (bit-identical to recomputing, so a restart, which recomputes, agrees).
    bool stiffness_current_ = false;
    double stiffness_tau_ = 0; ///< the tau the stiffness's factors are for
    /// The per-thread ranges of the soil-major pair loops (the drag impulses) and of the
    /// water in contact with soil (the drag's water sums), each timed by the drag step.
    ThreadSplit pair_split_, contact_split_;
};

} // namespace mixsph
