// The built initial state of a soil (docs/formulation.md, "Initial state"): geostatic, so that a
// layer is in equilibrium before it has moved. A layer that stands partly out of the water carries
// its full weight above the still water level and its submerged weight below it.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
