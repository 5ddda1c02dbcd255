// Seepage through a soil layer (issue 4; configs/settling_layer.yaml): a layer suspended
// in a closed tank settles at the Darcy flux k i its submerged weight drives through it,
// i = phi_s (rho~_s - rho~_w) / rho~_w. The settling speed is averaged over every step
// from t = 0.08 s, after the tank's acoustic ringing from the release (period 4 H_w /
// c_f = 0.04 s) has decayed, to 0.16 s. Tolerance 5%: the layer's top and bottom rows,
// 4 of its 12, sit where the water's volume fraction is smoothed over a kernel support,
// and their drag differs from the bulk's by up to a third.
// Caveat (docs/coupling.md, open findings): the window is not yet steady, because
// the compressible water under the layer is still taking up its weight. At this k
// the measured speed moves from 0.64 to 1.51 k i as delta goes from 0 to 0.5, so
// this agreement is not yet evidence of Darcy's law.
#include "../test_support.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

TEST(Seepage, LayerSettlesAtTheDarcyFlux) {
    const auto cc = test::shipped_config("settling_layer.yaml");
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const double phi_s = p.soil.volume_fraction;
    const double i = phi_s * (p.soil.density - p.water.density) / p.water.density;
    const double darcy = p.coupling.conductivity * i;
    const double dt = p.numerics.dt;
    double sum = 0;
    long samples = 0;
    const auto begin = std::lround(0.08 / dt), end = std::lround(0.16 / dt);
    for (long n = 0; n < end; ++n) {
        ASSERT_TRUE(sim->step().ok()) << "step " << n;
        if (n + 1 < begin) continue;
        const auto& s = sim->state().soil;
        double v = 0;
        for (std::size_t k = 0; k < s.n; ++k)
            v += s.vy[k];
        sum += v / static_cast<double>(s.n);
        ++samples;
    }
    const double settling = -sum / static_cast<double>(samples);
    std::printf("settling speed %.4e m/s, Darcy k i = %.4e m/s\n", settling, darcy);
    EXPECT_NEAR(settling, darcy, 0.05 * darcy);
}
