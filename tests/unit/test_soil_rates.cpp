// The soil's rate terms beyond the constitutive model: the hourglass control.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

using namespace mixsph;

// soil.hourglass_viscosity (docs/soil.md): the control acts on the part of a pair's
// relative velocity the particles' velocity gradients do not explain. A row-alternating
// velocity, which the SPH gradient cannot see, is decelerated. A curved shear
// v_x ~ y^2 with the same velocity jump between neighbouring rows at mid-height is left
// nearly alone: 1.7% of the zigzag's deceleration, measured, about a fifth of what a
// plain viscosity of the same mu does to its curvature; the rest is the SPH gradient's
// lattice normalisation error, and 5% bounds it.
TEST(HourglassControl, DampsTheRowAlternatingModeNotACurvedShear) {
    const double u = 1e-3, dx = 0.0025;
    const auto hourglass_acceleration = [&](bool zigzag) {
        std::vector<double> ax[2];
        std::vector<double> vx;
        std::vector<double> y;
        for (int on = 0; on < 2; ++on) {
            SimulationParams p;
            p.kind = CaseKind::SoilLayer;
            p.tank = {0.05, 0.06, 0.0, XBoundary::Periodic, 0.0}; // periodic, dry
            p.column.height = 0.04;
            p.resolution.dx = dx;
            p.numerics.gravity = 0;
            p.numerics.dt = 1e-6;
            p.soil.initial_stress = InitialStress::Zero;
            p.soil.hourglass_viscosity = on ? 0.1 : 0.0;
            SimulationState s = build_case(p);
            for (std::size_t i = 0; i < s.soil.n; ++i) {
                const long row = std::lround(s.soil.y[i] / dx - 0.5);
                // at y = 0.02 the shear's jump between neighbouring rows is the zigzag's 2u
                const double y = s.soil.y[i];
                s.soil.vx[i] = zigzag ? (row % 2 == 0 ? u : -u) : u * y * y / (dx * 0.02);
            }
            Simulation sim(p, std::move(s), domain_grid(p));
            sim.prepare();
            const auto& soil = sim.state().soil;
            ax[on].assign(soil.ax.begin(), soil.ax.begin() + static_cast<long>(soil.n));
            vx.assign(soil.vx.begin(), soil.vx.begin() + static_cast<long>(soil.n));
            y.assign(soil.y.begin(), soil.y.begin() + static_cast<long>(soil.n));
        }
        // interior particles only (two supports from the floor and the top)
        std::vector<std::pair<double, double>> out; // (hourglass part of ax, vx)
        for (std::size_t i = 0; i < y.size(); ++i)
            if (y[i] > 0.0075 && y[i] < 0.0325) out.push_back({ax[1][i] - ax[0][i], vx[i]});
        return out;
    };
    const auto zig = hourglass_acceleration(true);
    const auto shear = hourglass_acceleration(false);
    ASSERT_GT(zig.size(), 50u);
    double zig_min = 1e300, shear_max = 0;
    for (const auto& [a, v] : zig) {
        EXPECT_LT(a * v, 0.0); // against the particle's velocity
        zig_min = std::min(zig_min, std::fabs(a));
    }
    for (const auto& [a, v] : shear)
        shear_max = std::max(shear_max, std::fabs(a));
    EXPECT_LT(shear_max, 0.05 * zig_min) << "shear " << shear_max << ", zigzag " << zig_min;
}

// The soil-soil passes in single precision (soil.pair_precision: single, the default;
// docs/performance.md, "Precision") against the same passes in double, on the shipped
// dry column (dx = 2.5 mm) in its geostatic state plus a random velocity field of
// 0.05 m/s and a random density departure of 0.1%, so that the stress divergence,
// artificial viscosity, continuity, delta term and velocity gradient all act. Asserted for every
// particle: the acceleration within 1e-3 g, thirty times below the 3% of the weight a layer at rest
// is allowed; d(rho)/dt within 1e-4 of rho |v| / h, the size of its terms; the stress rate within
// 1e-4 of 2 G |v| / h, the elastic rate of a strain rate |v| / h (the plastic correction is
// Lipschitz in the strain rate, so it cannot amplify the difference).
TEST(SoilRates, SinglePrecisionAgreesWithDouble) {
    const double v = 0.05;
    const auto rates = [&](PairPrecision precision) {
        auto cc = test::shipped_config("dry_column.yaml", {"resolution.dx=0.0025"});
        cc.sim.soil.pair_precision = precision;
        SimulationState s = build_case(cc.sim);
        unsigned seed = 4242;
        const auto random = [&] {
            seed = seed * 1103515245u + 12345u;
            return static_cast<double>(seed >> 8 & 0xffff) / 65535.0 - 0.5;
        };
        for (std::size_t i = 0; i < s.soil.n; ++i) {
            s.soil.vx[i] = 2 * v * random();
            s.soil.vy[i] = 2 * v * random();
            s.soil.rho[i] *= 1 + 2e-3 * random(); // for the delta term: it differences rho
        }
        auto sim = std::make_unique<Simulation>(cc.sim, std::move(s), domain_grid(cc.sim));
        sim->prepare();
        return std::make_pair(std::move(sim), cc.sim);
    };
    const auto [d, p] = rates(PairPrecision::Double);
    const auto [f, pf] = rates(PairPrecision::Single);
    const auto& sd = d->state().soil;
    const auto& sf = f->state().soil;
    ASSERT_EQ(sd.n, sf.n);
    ASSERT_GT(sd.n, 300u);
    const double g = p.numerics.gravity;
    const double drho_scale = p.soil.volume_fraction * p.soil.density * v / p.h();
    const double G = p.soil.youngs_modulus / (2 * (1 + p.soil.poisson_ratio));
    const double rate_scale = 2 * G * v / p.h();
    double worst_a = 0, worst_drho = 0, worst_rate = 0, largest_rate = 0;
    for (std::size_t i = 0; i < sd.n; ++i) {
        ASSERT_EQ(sd.id[i], sf.id[i]);
        worst_a = std::max({worst_a, std::abs(sd.ax[i] - sf.ax[i]), std::abs(sd.ay[i] - sf.ay[i])});
        worst_drho = std::max(worst_drho, std::abs(sd.drho[i] - sf.drho[i]));
        worst_rate = std::max({worst_rate, std::abs(sd.dsxx[i] - sf.dsxx[i]),
                               std::abs(sd.dsyy[i] - sf.dsyy[i]), std::abs(sd.dsxy[i] - sf.dsxy[i]),
                               std::abs(sd.dszz[i] - sf.dszz[i])});
        largest_rate = std::max(largest_rate, std::abs(sd.dsxy[i]));
    }
    std::printf("largest difference: acceleration %.3g g, d(rho)/dt %.3g of rho |v| / h, "
                "stress rate %.3g of 2 G |v| / h (largest shear rate %.3g of it)\n",
                worst_a / g, worst_drho / drho_scale, worst_rate / rate_scale,
                largest_rate / rate_scale);
    EXPECT_GT(largest_rate, 0.1 * rate_scale); // the field does strain the soil
    EXPECT_LT(worst_a, 1e-3 * g);
    EXPECT_LT(worst_drho, 1e-4 * drho_scale);
    EXPECT_LT(worst_rate, 1e-4 * rate_scale);
}
