// A dry soil layer at rest (issue 3): after 0.5 s the vertical stress at depth d is
// within 3% of -rho g d (rho the bulk density phi_s rho~_s) and no particle has moved
// more than 0.1 dx. The layer is periodic along x (configs/soil_layer_dry.yaml says why);
// checked on horizontal rows at depths of at least one kernel support (2h): nearer the
// free surface the SPH stress divergence is truncated by the missing neighbours and the
// row carries a few % more. Measured: +0.2% to +0.4%, largest move 0.0004 dx.
// The lateral stress keeps its K0 ratio too: sigma_xx / sigma_yy within 2% of K0 in
// every row (measured 0.7%: the elastic settling toward the discrete equilibrium
// changes the two normal stresses in a ratio nu / (1 - nu) = 0.43 not K0 = 0.58). The
// Shepard regularisation took it from 0.58 to 1.73 in these 0.5 s (docs/soil.md).
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace mixsph;

TEST(SoilLayer, DryLayerStaysGeostatic) {
    const auto cc = test::shipped_config("soil_layer_dry.yaml");
    ASSERT_DOUBLE_EQ(cc.run.end_time, 0.5);
    auto sim = test::make_simulation(cc.sim);
    const SoilParticles start = sim->state().soil;
    std::map<std::int64_t, std::pair<double, double>> x0;
    for (std::size_t i = 0; i < start.n; ++i)
        x0[start.id[i]] = {start.x[i], start.y[i]};
    const auto steps = static_cast<long>(std::ceil(cc.run.end_time / cc.sim.numerics.dt - 1e-9));
    for (long k = 0; k < steps; ++k)
        ASSERT_TRUE(sim->step().ok());
    const auto& s = sim->state().soil;
    const double dx = cc.sim.resolution.dx, H = cc.sim.column.height, L = cc.sim.tank.length;
    const double rho_s = cc.sim.soil.density, g = cc.sim.numerics.gravity;
    std::map<long, std::pair<double, double>> rows; // row -> (sum of ratios, count)
    std::map<long, double> lateral;                 // row -> sum of sigma_xx / sigma_yy
    double worst_move = 0;
    for (std::size_t i = 0; i < s.n; ++i) {
        const auto [xa, ya] = x0.at(s.id[i]);
        worst_move = std::max(worst_move, std::hypot(s.x[i] - xa, s.y[i] - ya));
        const double d = H - s.y[i], phi = s.rho[i] / rho_s;
        if (d < 2 * cc.sim.h() || s.x[i] < 2 * cc.sim.h() || s.x[i] > L - 2 * cc.sim.h()) continue;
        const long row = std::lround(d / dx - 0.5);
        rows[row].first += phi * s.syy[i] / (-phi * rho_s * g * d);
        rows[row].second += 1;
        lateral[row] += s.sxx[i] / s.syy[i];
    }
    EXPECT_LT(worst_move, 0.1 * dx);
    ASSERT_GE(rows.size(), 10u);
    for (const auto& [row, acc] : rows) {
        const double ratio = acc.first / acc.second;
        EXPECT_NEAR(ratio, 1.0, 0.03) << "row " << row << " (depth " << (row + 0.5) * dx << " m)";
        const double k0 = cc.sim.soil.lateral_coefficient();
        EXPECT_NEAR(lateral.at(row) / acc.second / k0, 1.0, 0.02) << "K0, row " << row;
    }
}
