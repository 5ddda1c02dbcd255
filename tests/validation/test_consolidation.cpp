// One-dimensional consolidation (Terzaghi; issue 4; configs/terzaghi_consolidation.yaml):
// a loaded saturated column drained at the top only. The excess pore pressure at the
// base follows Terzaghi's series, with the compressible numerical water:
//   u(z, T_v) = B q sum_m (2 / M) sin(M z / H) exp(-M^2 T_v),  M = pi (2m + 1) / 2,
// z measured down from the drained top, B and c_v as in the config's header.
// Asserted from T_v = 0.05 to 0.25 within 0.03 B q. That allows for the load's 10 ms
// rise, which shifts the time origin by about T_v = 0.009 (0.015 B q at most), and for
// the row-to-row pressure ripple of the undamped water, measured 0.02 B q. Measured:
// 0.019 B q above the series at T_v = 0.05, and within 0.012 B q from 0.1 to 0.25. At
// 0.3 the pressure is already 0.030 B q above the series: there it starts to stop
// falling (open finding, docs/coupling.md). The range to T_v = 1 is therefore
// not met, and not asserted.
#include "../test_support.hpp"

#include "tools/extract/consolidation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mixsph;

TEST(Consolidation, BasePressureFollowsTerzaghiToTv0p25) {
    const auto cc = test::shipped_config("terzaghi_consolidation.yaml");
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const double H = p.column.height, dx = p.resolution.dx;
    const auto c = tools::TerzaghiColumn::of(p);
    const double Bq = c.B * c.surcharge;
    const double dt = p.numerics.dt;
    int checked = 0;
    long n = 0;
    for (double Tv : {0.05, 0.1, 0.15, 0.2, 0.25}) {
        const long until = std::lround(Tv * H * H / c.cv / dt);
        for (; n < until; ++n)
            ASSERT_TRUE(sim->step().ok()) << "step " << n;
        // the bottom two rows of water, each against the series at its own depth
        const auto& w = sim->state().water;
        double measured = 0, series = 0;
        int count = 0;
        for (std::size_t a = 0; a < w.n; ++a) {
            if (w.y[a] >= 2 * dx) continue;
            const double u =
                sim->eos().pressure(w.rho[a] / w.phi[a]) - sim->hydrostatic_pressure(w.y[a]);
            measured += u / Bq;
            series += c.excess(H - w.y[a], Tv);
            ++count;
        }
        ASSERT_GT(count, 0);
        measured /= count;
        series /= count;
        std::printf("T_v %.2f: base excess pore pressure %.3f B q, series %.3f\n", Tv, measured,
                    series);
        EXPECT_NEAR(measured, series, 0.03) << "T_v " << Tv;
        ++checked;
    }
    EXPECT_EQ(checked, 5);
}
