// A submerged soil layer at rest (issue 4): after 0.5 s simulated the water pressure is
// hydrostatic within 1%, the partial effective stress phi_s sigma~_yy at depth d within
// 3% of -phi_s (rho~_s - rho~_w) g d, and neither phase has drifted more than 0.1 dx.
// Rows are averaged away from the side walls and at depths of at least one kernel
// support (2h), where the SPH sums are complete (as in the dry layer's test); the 1% on
// the pressure is taken against the floor-level scale rho g H_w so that rows near the
// surface, where p -> 0, are held to the same absolute standard.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

using namespace mixsph;

namespace {
void mixture_stays_at_rest(const std::vector<std::string>& sets) {
    const auto cc = test::shipped_config("soil_layer_submerged.yaml", sets);
    ASSERT_DOUBLE_EQ(cc.run.end_time, 0.5);
    auto sim = test::make_simulation(cc.sim);
    std::map<std::int64_t, std::pair<double, double>> soil0, water0;
    const auto record = [](const auto& p, auto& into) {
        for (std::size_t i = 0; i < p.n; ++i)
            into[p.id[i]] = {p.x[i], p.y[i]};
    };
    record(sim->state().soil, soil0);
    record(sim->state().water, water0);
    const auto steps =
        static_cast<long>(std::ceil(cc.run.end_time / cc.sim.numerics.water_dt() - 1e-9));
    for (long k = 0; k < steps; ++k)
        ASSERT_TRUE(sim->step().ok()) << "step " << k;

    const auto& p = cc.sim;
    const double dx = p.resolution.dx, H = p.column.height, Hw = p.tank.water_depth;
    const double L = p.tank.length, margin = 2 * p.h();
    const double g = p.numerics.gravity, rho_s = p.soil.density, rho_w = p.water.density;
    const auto drift = [](const auto& ph, const auto& start) {
        double worst = 0;
        for (std::size_t i = 0; i < ph.n; ++i) {
            const auto [x0, y0] = start.at(ph.id[i]);
            worst = std::max(worst, std::hypot(ph.x[i] - x0, ph.y[i] - y0));
        }
        return worst;
    };
    const auto& s = sim->state().soil;
    const auto& w = sim->state().water;
    EXPECT_LT(drift(s, soil0), 0.1 * dx);
    EXPECT_LT(drift(w, water0), 0.1 * dx);

    std::map<long, std::pair<double, double>> stress_rows, pressure_rows;
    for (std::size_t i = 0; i < s.n; ++i) {
        const double d = H - s.y[i], phi = s.rho[i] / rho_s;
        if (d < margin || s.x[i] < margin || s.x[i] > L - margin) continue;
        const long row = std::lround(d / dx - 0.5);
        stress_rows[row].first += phi * s.syy[i] / (-phi * (rho_s - rho_w) * g * d);
        stress_rows[row].second += 1;
    }
    for (std::size_t a = 0; a < w.n; ++a) {
        if (w.x[a] < margin || w.x[a] > L - margin || Hw - w.y[a] < margin) continue;
        const double pa = sim->eos().pressure(w.rho[a] / w.phi[a]);
        const long row = std::lround((Hw - w.y[a]) / dx - 0.5);
        pressure_rows[row].first += (pa - sim->hydrostatic_pressure(w.y[a])) / (rho_w * g * Hw);
        pressure_rows[row].second += 1;
    }
    ASSERT_GE(stress_rows.size(), 8u);
    ASSERT_GE(pressure_rows.size(), 15u);
    for (const auto& [row, acc] : stress_rows)
        EXPECT_NEAR(acc.first / acc.second, 1.0, 0.03) << "soil row " << row;
    for (const auto& [row, acc] : pressure_rows)
        EXPECT_NEAR(acc.first / acc.second, 0.0, 0.01) << "water row " << row;
}
} // namespace

TEST(SubmergedLayer, MixtureStaysAtRest) {
    mixture_stays_at_rest({});
}

// multi-rate: 20 soil steps in each water step; the soil's held pore-pressure gradient
// balances its weight as the single-rate one does, to the same tolerances
TEST(SubmergedLayer, MultiRateMixtureStaysAtRest) {
    mixture_stays_at_rest({"numerics.substeps=auto"});
}
