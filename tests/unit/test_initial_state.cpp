// The built initial state of a soil (docs/formulation.md, "Initial state"): geostatic, so that a
// layer is in equilibrium before it has moved. A layer that stands partly out of the water carries
// its full weight above the still water level and its submerged weight below it.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace mixsph;

TEST(InitialState, ALayerOutOfTheWaterIsGeostaticAboveAndBelowTheWaterLevel) {
    // the layer's top is at 0.04 m; at dx = 1.25 mm each part has ten rows a kernel
    // support from its edges
    const double level = 0.02;
    const auto cc = test::shipped_config(
        "soil_layer_submerged.yaml",
        {"tank.water_depth=0.02", "resolution.dx=0.00125", "numerics.dt=2.5e-6"});
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const auto& s = sim->state().soil;
    const double H = p.column.height, g = p.numerics.gravity;
    const double rho_s = p.soil.density, rho_w = p.water.density;
    const double K0 = 1.0 - std::sin(p.soil.friction_angle_deg * M_PI / 180.0);
    const double dx = p.resolution.dx, margin = 2 * p.h();
    int dry_interior = 0, wet_interior = 0;
    for (std::size_t i = 0; i < s.n; ++i) {
        const double y = s.y[i];
        // the weight of what lies above y, integrated by hand
        const double dry_part = H - std::max(y, level), wet_part = std::max(level - y, 0.0);
        const double expected = -(rho_s * g * dry_part + (rho_s - rho_w) * g * wet_part);
        // the same sum in another order: only rounding separates them
        ASSERT_NEAR(s.syy[i], expected, 1e-12 * rho_s * g * H) << "y " << y;
        ASSERT_NEAR(s.sxx[i], K0 * s.syy[i], 1e-12 * rho_s * g * H);
        // in equilibrium: the first rates leave an interior particle (a kernel support
        // from the top, the floor, the side walls and the water level) without a net
        // acceleration. 2% of g bounds the SPH gradient of the lattice's stress (the
        // dry layer at rest holds its stress to 3% of rho g d, docs/soil.md)
        const bool interior = H - y > margin && y > margin && s.x[i] > margin &&
                              s.x[i] < p.tank.length - margin && std::abs(y - level) > margin;
        if (!interior) continue;
        (y > level ? dry_interior : wet_interior) += 1;
        EXPECT_LT(std::abs(s.ay[i]), 0.02 * g) << "y " << y << (y > level ? " (dry)" : " (wet)");
    }
    // both parts are there to be tested
    EXPECT_GE(dry_interior, 20) << "dx " << dx;
    EXPECT_GE(wet_interior, 20);
}

// On an incline (tank.incline_deg) the layer starts as an infinite slope at rest: sigma~_yy
// from the weight's part normal to the floor, g cos beta, and sigma~_xy = -tan(beta)
// sigma~_yy carrying its part along the floor down to it. The first rates leave every
// particle a kernel support from the top without a net acceleration, along the floor or
// normal to it: 2% of g, as above, bounds the SPH gradient of the lattice's stress. The
// rows next to the floor see the walls' geostatic term, which continues the shear stress
// as well as the normal one (measured: 0.26% of g everywhere, as on a level floor; without
// the shear's continuation the row on the floor starts at 14% of g).
TEST(InitialState, ALayerOnAnInclineIsAnInfiniteSlopeAtRest) {
    const double beta = 15 * M_PI / 180;
    // a cohesion keeps the slope's stress (sigma~_xy / sigma~_yy = tan 15 deg with K0 =
    // 0.58) inside the Drucker-Prager cone of theta = 25 deg, which it leaves past 9.4 deg
    const auto cc =
        test::shipped_config("soil_layer_dry.yaml", {"tank.incline_deg=15", "soil.cohesion=5000"});
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const auto& s = sim->state().soil;
    const double H = p.column.height, g = p.numerics.gravity, rho_s = p.soil.density;
    int checked = 0, near_floor = 0;
    double worst = 0, worst_floor = 0;
    for (std::size_t i = 0; i < s.n; ++i) {
        const double y = s.y[i];
        const double expected = -rho_s * g * std::cos(beta) * (H - y);
        ASSERT_NEAR(s.syy[i], expected, 1e-12 * rho_s * g * H) << "y " << y;
        ASSERT_NEAR(s.sxy[i], -std::tan(beta) * expected, 1e-12 * rho_s * g * H) << "y " << y;
        if (H - y < 2 * p.h()) continue;
        const double a = std::hypot(s.ax[i], s.ay[i]);
        const bool floor_rows = y < 2 * p.h();
        double& w = floor_rows ? worst_floor : worst;
        w = std::max(w, a);
        ++(floor_rows ? near_floor : checked);
        EXPECT_LT(a, 0.02 * g) << "x " << s.x[i] << " y " << y;
    }
    std::printf("largest |a| / g: interior %.3g, next to the floor %.3g\n", worst / g,
                worst_floor / g);
    EXPECT_GE(checked, 100);
    EXPECT_GE(near_floor, 40);
}
