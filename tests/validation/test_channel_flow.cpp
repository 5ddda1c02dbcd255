// Laminar open-channel flow started from rest (configs/open_channel.yaml): viscous water
// H deep on a no-slip floor, periodic along x, driven from t = 0 by a hydraulic gradient
// i. The velocity of every particle row follows the series solution of
// du/dt = g i + nu d2u/dy2 with u(0) = 0 and du/dy(H) = 0,
//   u(y, t) = (g i / nu) [H y - y^2 / 2 - sum_n 2 / (H l_n^3) sin(l_n y) exp(-nu l_n^2 t)],
// l_n = (2n + 1) pi / (2H). This checks the viscous term (Morris form), the no-slip
// wall's mirrored velocity, the free surface (no shear) and the periodic edge together.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace mixsph;

namespace {
double channel_series(double y, double t, double H, double nu, double drive) {
    double s = H * y - 0.5 * y * y;
    for (int n = 0; n < 400; ++n) {
        const double l = (2 * n + 1) * M_PI / (2 * H);
        s -= 2.0 / (H * l * l * l) * std::sin(l * y) * std::exp(-nu * l * l * t);
    }
    return drive / nu * s;
}

/// Mean velocity and height of each particle row, by row index.
std::map<long, std::pair<double, double>> row_means(const WaterParticles& w, double dx) {
    std::map<long, std::pair<double, double>> rows;
    std::map<long, int> count;
    for (std::size_t a = 0; a < w.n; ++a) {
        const long r = std::lround(w.y[a] / dx - 0.5);
        rows[r].first += w.vx[a];
        rows[r].second += w.y[a];
        ++count[r];
    }
    for (auto& [r, m] : rows)
        m = {m.first / count[r], m.second / count[r]};
    return rows;
}
} // namespace

// Tolerance 3% of the surface speed u(H, t): the no-slip plane of a mirrored-velocity
// wall is at y = 0 only to a fraction of a spacing, and a plane off by delta shifts
// the profile by about delta / H of u(H); 3% allows delta = 0.6 dx (dx / H = 5%).
// Measured: at most 0.7%, 1.0% and 1.5% at t = 0.1, 0.25 and 0.5 s.
TEST(ChannelFlow, StartupFollowsTheSeriesSolution) {
    const auto cc = test::shipped_config("open_channel.yaml");
    const auto& p = cc.sim;
    ASSERT_EQ(p.water.viscous_form, ViscousForm::Morris);
    const double H = p.tank.water_depth, dx = p.resolution.dx;
    const double nu = p.water.viscosity / p.water.density;
    const double drive = p.tank.hydraulic_gradient * p.numerics.gravity;
    auto sim = test::make_simulation(p);
    long step = 0;
    for (const double t : {0.1, 0.25, 0.5}) {
        for (const long n = std::lround(t / p.numerics.dt); step < n; ++step)
            ASSERT_TRUE(sim->step().ok()) << "step " << step;
        const auto rows = row_means(sim->state().water, dx);
        const double surface = channel_series(H, t, H, nu, drive);
        double worst = 0;
        for (const auto& [r, m] : rows) {
            const auto [u, y] = m;
            worst = std::max(worst, std::fabs(u - channel_series(y, t, H, nu, drive)));
        }
        std::printf("t = %.2f s: u(H) = %.5f m/s, worst row off by %.2f%% of it\n", t, surface,
                    100 * worst / surface);
        EXPECT_EQ(rows.size(), static_cast<std::size_t>(std::lround(H / dx)));
        EXPECT_LT(worst, 0.03 * surface) << "t = " << t;
    }
}

// The velocity-gradient form with its stress one step behind (water.viscous_stress_time:
// lagged, the default: the rates pass sums the gradient for the next step) against the
// same form with this step's stress (current, a pass of its own). Here the viscous term
// is the whole physics (nu = 1e-3 m^2/s, dt at 0.1 of its viscous limit, no artificial
// viscosity), the case where a lag shows most. Lagging a term by dt moves the solution by
// about dt du/dt ~ u dt / t = 5e-4 u at t = 0.1 s; every row's lagged speed must agree
// with the current one within twice that, 1e-3 of u(H). (Neither follows the series:
// the gradient form's blind row mode, docs/water.md; the Morris test above does.)
// Measured: 2.4e-4 and 1.4e-4 of u(H) at 0.1 and 0.25 s.
TEST(ChannelFlow, TheLaggedViscousStressFollowsTheCurrentOne) {
    auto cc = test::shipped_config("open_channel.yaml");
    auto& p = cc.sim;
    p.water.viscous_form = ViscousForm::VelocityGradient;
    const double H = p.tank.water_depth, dx = p.resolution.dx;
    const double nu = p.water.viscosity / p.water.density;
    const double drive = p.tank.hydraulic_gradient * p.numerics.gravity;
    p.water.viscous_stress_time = ViscousStressTime::Lagged;
    auto lagged = test::make_simulation(p);
    p.water.viscous_stress_time = ViscousStressTime::Current;
    auto current = test::make_simulation(p);
    long step = 0;
    for (const double t : {0.1, 0.25}) {
        for (const long n = std::lround(t / p.numerics.dt); step < n; ++step) {
            ASSERT_TRUE(lagged->step().ok()) << "step " << step;
            ASSERT_TRUE(current->step().ok()) << "step " << step;
        }
        const auto rl = row_means(lagged->state().water, dx);
        const auto rc = row_means(current->state().water, dx);
        ASSERT_EQ(rl.size(), rc.size());
        const double surface = channel_series(H, t, H, nu, drive);
        double apart = 0;
        for (const auto& [r, m] : rl)
            apart = std::max(apart, std::fabs(m.first - rc.at(r).first));
        std::printf("t = %.2f s: lagged and current rows at most %.2e of u(H) apart\n", t,
                    apart / surface);
        EXPECT_LT(apart, 1e-3 * surface) << "t = " << t;
    }
}
