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
        // mean velocity and height of each particle row
        std::map<long, std::pair<double, double>> rows; // row -> (sum u, sum y)
        std::map<long, int> count;
        const auto& w = sim->state().water;
        for (std::size_t a = 0; a < w.n; ++a) {
            const long r = std::lround(w.y[a] / dx - 0.5);
            rows[r].first += w.vx[a];
            rows[r].second += w.y[a];
            ++count[r];
        }
        const double surface = channel_series(H, t, H, nu, drive);
        double worst = 0;
        for (const auto& [r, sums] : rows) {
            const double u = sums.first / count[r], y = sums.second / count[r];
            worst = std::max(worst, std::fabs(u - channel_series(y, t, H, nu, drive)));
        }
        std::printf("t = %.2f s: u(H) = %.5f m/s, worst row off by %.2f%% of it\n", t, surface,
                    100 * worst / surface);
        EXPECT_EQ(rows.size(), static_cast<std::size_t>(std::lround(H / dx)));
        EXPECT_LT(worst, 0.03 * surface) << "t = " << t;
    }
}
