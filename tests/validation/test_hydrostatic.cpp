// Hydrostatic tank (issue 2): after 1 s simulated the floor pressure is rho g H within
// 2%, the water is at rest (max speed < 1e-3 m/s) and no particle has left the water.
#include "../test_support.hpp"

#include "core/diagnostics.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

namespace {
struct Settled {
    double floor_pressure, max_speed, max_y, min_x, max_x;
};

Settled settle(const io::CaseConfig& cc) {
    auto sim = test::make_simulation(cc.sim);
    const double dt = cc.sim.numerics.dt;
    const auto steps = static_cast<long>(std::ceil(cc.run.end_time / dt - 1e-9));
    for (long s = 0; s < steps; ++s)
        EXPECT_TRUE(sim->step().ok());
    const auto& w = sim->state().water;
    const double dx = cc.sim.resolution.dx, rho0 = cc.sim.water.density,
                 g = cc.sim.numerics.gravity;
    // floor pressure: the bottom row's pressure carried down to y = 0 hydrostatically
    double sum = 0;
    int n = 0;
    Settled out{0, water_diagnostics(w).max_speed, -1e9, 1e9, -1e9};
    for (std::size_t i = 0; i < w.n; ++i) {
        if (w.y[i] < dx) {
            sum += sim->eos().pressure(w.rho[i] / w.phi[i]) + rho0 * g * w.y[i];
            ++n;
        }
        out.max_y = std::max(out.max_y, w.y[i]);
        out.min_x = std::min(out.min_x, w.x[i]);
        out.max_x = std::max(out.max_x, w.x[i]);
    }
    out.floor_pressure = sum / n;
    return out;
}
} // namespace

TEST(Hydrostatic, TankSettlesWithFloorPressureRhoGH) {
    const auto cc = test::shipped_config("hydrostatic_tank.yaml");
    ASSERT_DOUBLE_EQ(cc.run.end_time, 1.0);
    const Settled s = settle(cc);
    const double H = cc.sim.tank.water_depth, dx = cc.sim.resolution.dx;
    const double expected = cc.sim.water.density * cc.sim.numerics.gravity * H;
    EXPECT_NEAR(s.floor_pressure, expected, 0.02 * expected);
    EXPECT_LT(s.max_speed, 1e-3);
    // no particle left the water: still inside the tank and below the initial surface
    // plus half a spacing (the top row starts dx/2 below it)
    EXPECT_LT(s.max_y, H);
    EXPECT_GT(s.min_x, 0.0);
    EXPECT_LT(s.max_x, cc.sim.tank.length);
    EXPECT_GT(s.max_y, H - dx); // and did not slump either
}

TEST(Hydrostatic, PaperKernelRatioRearrangesOnlySlightly) {
    // At h/dx = 1.5 the square start lattice rearranges (docs/validation.md). The
    // pressure must still be right and the rearrangement must stay a perturbation:
    // below 1% of the gravity-wave speed sqrt(g H) = 0.89 m/s.
    const auto cc = test::shipped_config("hydrostatic_tank.yaml",
                                         {"resolution.h_over_dx=1.5", "numerics.dt=9e-5"});
    const Settled s = settle(cc);
    const double expected =
        cc.sim.water.density * cc.sim.numerics.gravity * cc.sim.tank.water_depth;
    EXPECT_NEAR(s.floor_pressure, expected, 0.02 * expected);
    EXPECT_LT(s.max_speed, 0.01 * std::sqrt(9.81 * cc.sim.tank.water_depth));
    EXPECT_LT(s.max_y, cc.sim.tank.water_depth);
}
