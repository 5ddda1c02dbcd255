// Signs and balances of the water rate equations (FORMULATION.md §3).
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mixsph;

namespace {
SimulationParams still_tank(double gravity) {
    SimulationParams p;
    p.kind = CaseKind::HydrostaticTank;
    p.tank = {0.05, 0.06, 0.04};
    p.resolution.dx = 0.0025;
    p.water.viscosity = 0;
    p.water.av_alpha = 0;
    p.numerics.gravity = gravity;
    p.numerics.dt = 1e-5;
    return p;
}

std::size_t index_of(const WaterParticles& w, std::int64_t id) {
    for (std::size_t i = 0; i < w.n; ++i)
        if (w.id[i] == id) return i;
    return w.n;
}
} // namespace

TEST(DeltaTerm, ADenserParticleLosesDensityAndItsNeighboursGain) {
    const SimulationParams p = still_tank(0.0);
    SimulationState s = build_case(p);
    // the particle nearest the tank centre, 0.5% denser than the rest
    std::int64_t centre = 0;
    double best = 1e9;
    for (std::size_t i = 0; i < s.water.n; ++i) {
        const double d = std::hypot(s.water.x[i] - 0.025, s.water.y[i] - 0.02);
        if (d < best) best = d, centre = s.water.id[i];
    }
    s.water.rho[centre] *= 1.005;
    Simulation sim(p, std::move(s), domain_grid(p));
    sim.prepare();
    const auto& w = sim.state().water;
    const std::size_t c = index_of(w, centre);
    EXPECT_LT(w.drho[c], 0.0);
    double gained = 0;
    for (std::size_t i = 0; i < w.n; ++i)
        if (i != c && std::hypot(w.x[i] - w.x[c], w.y[i] - w.y[c]) < 1.5 * p.resolution.dx) {
            EXPECT_GT(w.drho[i], 0.0);
            gained += w.drho[i];
        }
    EXPECT_GT(gained, 0.0);
}

TEST(DeltaTerm, VanishesInTheHydrostaticState) {
    // Fourtakas et al. subtract the hydrostatic density difference: the term must not
    // drive flow in a still tank. Compare with the size it would have without the
    // subtraction, (rho_H(y) - rho_H(y + dx)) over the same sum: 1e-9 of that is rounding.
    const SimulationParams p = still_tank(9.81);
    auto sim = test::make_simulation(p);
    const auto& w = sim->state().water;
    const double c = p.water.sound_speed, h = p.h(), dx = p.resolution.dx;
    const double row_jump = p.water.density * 9.81 * dx / (c * c);
    const double scale = 2 * p.water.delta * h * c * row_jump / (dx * dx);
    double worst = 0;
    for (std::size_t i = 0; i < w.n; ++i)
        worst = std::max(worst, std::abs(w.drho[i]));
    EXPECT_LT(worst, 1e-9 * scale) << "scale " << scale;
}

TEST(Momentum, StillWaterIsInBalanceAwayFromTheSurface) {
    // In the analytic hydrostatic state the SPH pressure gradient must carry gravity
    // to within the lattice normalisation error of the kernel (0.5%, see test_kernel).
    const SimulationParams p = still_tank(9.81);
    auto sim = test::make_simulation(p);
    const auto& w = sim->state().water;
    const double support = 2 * p.h();
    int checked = 0;
    for (std::size_t i = 0; i < w.n; ++i) {
        if (w.y[i] > p.tank.water_depth - support) continue; // kernel truncated at the surface
        EXPECT_NEAR(w.ay[i], 0.0, 0.01 * 9.81) << "particle at " << w.x[i] << ", " << w.y[i];
        EXPECT_NEAR(w.ax[i], 0.0, 0.01 * 9.81);
        ++checked;
    }
    EXPECT_GT(checked, 100);
}
