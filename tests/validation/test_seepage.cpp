// Seepage through a settling soil layer (issue 4; configs/settling_layer.yaml): a layer
// suspended in a closed tank sinks, and the water it displaces passes up through it.
// Relative to the layer, the water's superficial velocity phi_f (v_f - v_s) in the
// layer's interior is the Darcy flux k i that the layer's submerged weight drives,
// i = phi_s (rho~_s - rho~_w) / rho~_w. Sampled every 0.01 s from 0.1 to 0.2 s, in the
// band 2.5 dx clear of the layer's top and bottom, and averaged.
// The layer's own speed is not Darcy's: the compressible water under it is still taking
// up its weight, so the plug rings (+-4 k i at 0.1 s) and then sinks at 1.3 k i while
// the water below compresses; averaged over 0.08-0.16 s the plug's speed is no measure
// (a wall friction the soil walls no longer have, docs/soil.md, "Choice: walls confine",
// once damped it to 0.98 k i). Measured: 0.944 k i (samples 0.92-0.97). Tolerance 10%: the band is
// 7 of the layer's 12 rows, all within a kernel support of its smoothed edges; in the thick
// periodic layer below the same flux is 0.997 k i.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace mixsph;

namespace {
void settling_layer_passes_water_at_the_darcy_flux(const std::vector<std::string>& sets) {
    const auto cc = test::shipped_config("settling_layer.yaml", sets);
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const double phi_s = p.soil.volume_fraction, dx = p.resolution.dx;
    const double i = phi_s * (p.soil.density - p.water.density) / p.water.density;
    const double darcy = p.coupling.conductivity * i;
    const double dt = p.numerics.water_dt(); // the step Simulation::step() takes
    double sum = 0;
    int samples = 0;
    long n = 0;
    for (int k = 10; k <= 20; ++k) {
        for (const long until = std::lround(0.01 * k / dt); n < until; ++n)
            ASSERT_TRUE(sim->step().ok()) << "step " << n;
        const auto& s = sim->state().soil;
        const auto& w = sim->state().water;
        double lo = 1e300, hi = -1e300;
        for (std::size_t j = 0; j < s.n; ++j)
            lo = std::min(lo, s.y[j]), hi = std::max(hi, s.y[j]);
        lo += 2.5 * dx, hi -= 2.5 * dx;
        double qw = 0, vs = 0;
        long nw = 0, ns = 0;
        for (std::size_t a = 0; a < w.n; ++a)
            if (w.y[a] > lo && w.y[a] < hi) qw += w.phi[a] * w.vy[a], ++nw;
        for (std::size_t j = 0; j < s.n; ++j)
            if (s.y[j] > lo && s.y[j] < hi) vs += s.vy[j], ++ns;
        ASSERT_GT(nw, 0);
        ASSERT_GT(ns, 0);
        // upward flux relative to the layer: phi_f v_f - phi_f v_s
        const double q =
            qw / static_cast<double>(nw) - (1.0 - phi_s) * vs / static_cast<double>(ns);
        std::printf("t = %.2f s: phi_f (v_f - v_s) = %.3f k i\n", 0.01 * k, q / darcy);
        sum += q;
        ++samples;
    }
    const double flux = sum / samples;
    std::printf("mean %.4e m/s, Darcy k i = %.4e m/s\n", flux, darcy);
    EXPECT_NEAR(flux, darcy, 0.1 * darcy);
}
} // namespace

TEST(Seepage, WaterPassesASettlingLayerAtTheDarcyFlux) {
    settling_layer_passes_water_at_the_darcy_flux({});
}

// multi-rate: 19 soil steps in each water step, the same flux to the same 10%
TEST(Seepage, MultiRateWaterPassesASettlingLayerAtTheDarcyFlux) {
    settling_layer_passes_water_at_the_darcy_flux({"numerics.substeps=auto"});
}

namespace {
/// Superficial velocity phi_f (v_f - v_s) along x, averaged over the water of the layer's
/// interior: clear of the floor's kernel support (3 dx) and of the free top (4 dx).
struct InteriorFlux {
    double q = 0;      ///< mean phi_f v_f - mean v_s, m/s
    double soil_v = 0; ///< mean soil velocity along x in the same band, m/s
};

InteriorFlux interior_flux(const Simulation& sim) {
    const auto& p = sim.params();
    const double dx = p.resolution.dx, top = p.column.height;
    const auto in_band = [&](double y) { return y > 3 * dx && y < top - 4 * dx; };
    const auto& w = sim.state().water;
    const auto& s = sim.state().soil;
    double qw = 0, vs = 0;
    long nw = 0, ns = 0;
    for (std::size_t a = 0; a < w.n; ++a)
        if (in_band(w.y[a])) qw += w.phi[a] * w.vx[a], ++nw;
    for (std::size_t i = 0; i < s.n; ++i)
        if (in_band(s.y[i])) vs += s.vx[i], ++ns;
    InteriorFlux f;
    f.soil_v = vs / static_cast<double>(ns);
    f.q = qw / static_cast<double>(nw) - (1.0 - p.soil.volume_fraction) * f.soil_v;
    return f;
}
} // namespace

// Darcy's law in the steady state (issue 4; configs/seepage_channel.yaml): water driven
// by a hydraulic gradient i through a layer that fills a periodic tank flows, once
// steady, at the superficial velocity q = k i, for k over two decades. The drag relaxes
// the slip in k / (phi_f g) <= 2.5 ms, but the layer takes longer to take up the drag
// the lower k is (measured at k = 1e-4: 0.84 k i at 0.01 s, 0.976 at 0.02, steady from
// 0.03), so the flux is sampled at 0.04 and 0.05 s. Tolerance 2% of k i:
// the drag's kernel sum over the soil lattice and the summed phi_f (0.397 against
// 1 - phi_s0 = 0.40) each differ from their continuum values by under 1%.
namespace {
void steady_flux_is_k_times_i(const std::vector<std::string>& sets) {
    for (const double k : {1e-2, 1e-3, 1e-4}) {
        auto all = sets;
        all.push_back("coupling.conductivity=" + std::to_string(k));
        const auto cc = test::shipped_config("seepage_channel.yaml", all);
        const auto& p = cc.sim;
        ASSERT_TRUE(p.tank.x_boundary == XBoundary::Periodic);
        const double darcy = k * p.tank.hydraulic_gradient;
        auto sim = test::make_simulation(p);
        InteriorFlux at[2];
        const double dt = p.numerics.water_dt(); // the step Simulation::step() takes
        const long n1 = std::lround(0.04 / dt), n2 = std::lround(0.05 / dt);
        for (long n = 0; n < n2; ++n) {
            ASSERT_TRUE(sim->step().ok()) << "k = " << k << ", step " << n;
            if (n + 1 == n1) at[0] = interior_flux(*sim);
        }
        at[1] = interior_flux(*sim);
        std::printf("k = %.0e m/s: q = %.5e m/s at 0.04 s, %.5e at 0.05 s; k i = %.5e; "
                    "soil %.2e m/s\n",
                    k, at[0].q, at[1].q, darcy, at[1].soil_v);
        EXPECT_NEAR(at[1].q, darcy, 0.02 * darcy) << "k = " << k;
        // steady: the flux no longer changes (to 0.1%)
        EXPECT_NEAR(at[1].q, at[0].q, 1e-3 * darcy) << "k = " << k;
        // the layer holds: its interior moves at under 1% of the water's slip q / phi_f
        // (measured 0.03-0.4%: the slow row-alternating creep of docs/coupling.md)
        const double slip = darcy / (1.0 - p.soil.volume_fraction);
        EXPECT_LT(std::fabs(at[1].soil_v), 0.01 * slip) << "k = " << k;
    }
}
} // namespace

TEST(Seepage, SteadyFluxThroughALayerIsKTimesI) {
    steady_flux_is_k_times_i({});
}

// The same with the soil sub-stepped inside the water's step: the water's held force is
// applied at every soil step, where the drag balances it, so the steady flux is the
// single-rate one.
TEST(Seepage, MultiRateSteadyFluxThroughALayerIsKTimesI) {
    steady_flux_is_k_times_i({"numerics.substeps=auto"});
}
