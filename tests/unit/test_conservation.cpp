// Conservation of the coupled step (issue 4, docs/formulation.md, "Coupling"): the mass of each
// phase is exact, and away from walls the inter-phase drag exchanges momentum in equal and opposite
// pair impulses, so over thousands of pairs the total momentum changes only by round-off.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace mixsph;

namespace {
struct Momentum {
    // long double: the sums over the particles must not add their own rounding
    long double px = 0, py = 0; ///< sum of m v
    long double scale = 0;      ///< sum of m |v|: what round-off is relative to
};

template <class Particles> Momentum momentum(const Particles& p) {
    Momentum m;
    for (std::size_t k = 0; k < p.n; ++k) {
        m.px += p.mass[k] * p.vx[k];
        m.py += p.mass[k] * p.vy[k];
        m.scale += p.mass[k] * std::hypot(p.vx[k], p.vy[k]);
    }
    return m;
}

Momentum total_momentum(const SimulationState& s) {
    const Momentum w = momentum(s.water), g = momentum(s.soil);
    return {w.px + g.px, w.py + g.py, w.scale + g.scale};
}

/// Each particle's mass, in the order of its id (the cell sort permutes the arrays).
template <class Particles> std::vector<double> masses_by_id(const Particles& p) {
    std::vector<double> m(p.n);
    for (std::size_t k = 0; k < p.n; ++k)
        m[static_cast<std::size_t>(p.id[k])] = p.mass[k];
    return m;
}
} // namespace

namespace {
void expect_drag_exchange_conserves_momentum(int substeps) {
    // The loose quick column in its tank with the walls taken away, no water pressure
    // (a vanishing c_f, so B and the pore pressure on the soil vanish) and zero initial
    // stress: what is left between the phases is the drag, within each phase pair
    // forces that are antisymmetric by construction, and gravity (which the drag
    // coefficient needs), whose impulse -g M t is known. Both phases get random
    // velocities, so every pair slips. k = 5e-6 m/s makes the drag stiff (the pairs
    // relax within a step), the largest exchange the step can make. The soil-soil
    // passes run in double here: in float (the default) their own pair forces cancel to
    // float round-off only (6e-12 of the scale below, measured), which would hide the
    // drag's exchange, always double, that this test is about.
    auto p = test::shipped_config("submerged_loose_quick.yaml",
                                  {"coupling.conductivity=5e-6", "soil.initial_stress=zero",
                                   "soil.pair_precision=double"})
                 .sim;
    // the fresh mixture (the paper's Eq. (19), the hydrostatic partial densities and masses) needs
    // B > 0
    Simulation fresh(p, build_case(p), domain_grid(p));
    ASSERT_TRUE(fresh.prepare().ok());
    SimulationState s = fresh.state();
    s.walls.resize(0);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    for (auto* v : {&s.water.vx, &s.water.vy})
        for (std::size_t a = 0; a < s.water.n; ++a)
            (*v)[a] = u(rng);
    for (auto* v : {&s.soil.vx, &s.soil.vy})
        for (std::size_t i = 0; i < s.soil.n; ++i)
            (*v)[i] = u(rng);
    // B = rho0 c_f^2 / gamma = 1.4e-14 Pa: the pore pressure's impulse on the soil (not
    // a pair force: -phi_s grad p has no partner on the water) is then about 1e-17 of
    // the momentum scale; it scales with B and reads 1e-13 at c_f = 1e-6 m/s. c_f = 0
    // would make the hydrostatic density the delta term compares with 0/0.
    p.water.sound_speed = 1e-8;
    p.numerics.substeps = substeps;
    Simulation sim(p, s, domain_grid(p));
    const auto h0 = sim.prepare();
    ASSERT_TRUE(h0.ok()) << h0.non_finite << " " << h0.first_bad_field;
    ASSERT_GT(sim.state().soil.n, 100u);

    const Momentum start = total_momentum(sim.state());
    const long double soil_px_start = momentum(sim.state().soil).px;
    const auto water_mass = masses_by_id(sim.state().water);
    const auto soil_mass = masses_by_id(sim.state().soil);
    long double mass = 0;
    for (const double m : water_mass)
        mass += m;
    for (const double m : soil_mass)
        mass += m;
    const int steps = 200;
    for (int n = 1; n <= steps; ++n) {
        const auto h = sim.step();
        ASSERT_TRUE(h.ok()) << "step " << n;
        const Momentum now = total_momentum(sim.state());
        const long double gravity_impulse = p.numerics.gravity * n * p.numerics.water_dt() * mass;
        // Every velocity is rounded to 1.1e-16 of itself about four times a step (the
        // kicks, the drag's half-steps): if all of that added up over 200 steps it would
        // reach 9e-14 of sum m |v|. Measured: 7e-15 in x, 4e-14 in y (gravity's
        // increments, the same for all, round alike). A 1e-9 imbalance in the water's
        // share of the impulse reads 4e-12 at the first step.
        const long double drift_x = std::abs(now.px - start.px) / now.scale;
        const long double drift_y = std::abs(now.py - start.py + gravity_impulse) / now.scale;
        ASSERT_LT(static_cast<double>(drift_x), 1e-13) << "step " << n;
        ASSERT_LT(static_cast<double>(drift_y), 1e-13) << "step " << n;
    }
    // the drag acted: the soil's own momentum moved by 1e8 times the tolerance (measured
    // 3.6e-3 of the scale), so no exchange conserved by being absent passes
    const long double exchanged = momentum(sim.state().soil).px - soil_px_start;
    EXPECT_GT(static_cast<double>(std::abs(exchanged) / start.scale), 1e-5);

    // no step reassigns a particle's mass, so each phase's total is exact
    EXPECT_EQ(masses_by_id(sim.state().water), water_mass);
    EXPECT_EQ(masses_by_id(sim.state().soil), soil_mass);
}
} // namespace

TEST(Conservation, DragExchangeAmongThousandsOfPairsConservesMomentumToRoundOff) {
    expect_drag_exchange_conserves_momentum(1);
}

// Multi-rate: the water's step holds 4 soil steps and the drag is exchanged at the water's
// step, in the same equal and opposite pair impulses: the soil's own steps exchange
// nothing with the water, so the total still moves by round-off only
TEST(Conservation, MultiRateDragExchangeConservesMomentumToRoundOff) {
    expect_drag_exchange_conserves_momentum(4);
}
