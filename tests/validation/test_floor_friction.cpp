// A block on an inclined Coulomb floor (soil.floor_friction_angle_deg, tank.incline_deg;
// docs/formulation.md, "Coulomb floor"). A block of the Bui et al. (2008) aluminium bars
// (nu = 0.3), given a cohesion that keeps it elastic, rests on a floor of friction angle
// delta = 20 deg tilted by beta. At beta = 15 deg (tan beta < tan delta) it stays put; at
// beta = 30 deg it slides, its centre of mass accelerating at
// g (sin beta - cos beta tan delta) = 1.813 m/s^2 along the floor; on a frictionless
// floor (delta = 0) at g sin beta.
// Measured (dx = 2 mm, 800 particles): at 15 deg the centre moves 10 um from 0.1 to 0.3 s;
// at 30 deg the mean acceleration over 0.05-0.3 s is 1.8218 m/s^2 (+0.50%), at delta = 0
// 4.9050 (g sin beta to 5 digits).
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace mixsph;

namespace {

struct Sample {
    double t, x, vx; ///< the centre of mass along the floor
    /// per particle of the row on the floor (by id): its x
    std::map<std::int64_t, double> base;
};

/// A block 0.08 m long and 0.04 m high (dx = 2 mm), moved 0.05 m from the left wall: a
/// wall extrapolates the soil's tension too, so that a cohesive block against it would
/// stay stuck to it. Its state at the times asked.
std::vector<Sample> slide(double incline_deg, double friction_deg,
                          const std::vector<double>& times) {
    const auto cc = test::shipped_config(
        "bui2008_aluminium.yaml",
        {"tank.length=0.3", "tank.height=0.06", "column.length=0.08", "column.height=0.04",
         "soil.cohesion=10000", "soil.friction_angle_deg=30",
         // with the stress regularisation, whose view of the floor's shear this guards
         "soil.stress_smoothing_every=20", "tank.incline_deg=" + std::to_string(incline_deg),
         "soil.floor_friction_angle_deg=" + std::to_string(friction_deg)});
    const SimulationParams& p = cc.sim;
    SimulationState state = build_case(p);
    for (std::size_t i = 0; i < state.soil.n; ++i)
        state.soil.x[i] += 0.05;
    Simulation sim(p, std::move(state), domain_grid(p));
    sim.prepare();
    std::vector<Sample> out;
    for (const double t : times) {
        const auto steps = std::lround(t / p.numerics.dt);
        while (sim.state().integrator.step < steps)
            EXPECT_TRUE(sim.step().ok());
        const auto& s = sim.state().soil;
        Sample c{t, 0, 0, {}};
        double m = 0;
        for (std::size_t i = 0; i < s.n; ++i) {
            c.x += s.mass[i] * s.x[i];
            c.vx += s.mass[i] * s.vx[i];
            m += s.mass[i];
            if (s.y[i] < p.resolution.dx) c.base[s.id[i]] = s.x[i];
        }
        c.x /= m, c.vx /= m;
        std::printf("beta %.0f delta %.0f  t %.3f  x %.6f m  vx %.5f m/s\n", incline_deg,
                    friction_deg, t, c.x, c.vx);
        out.push_back(c);
    }
    return out;
}

/// The mean acceleration between the first and the last sample.
double mean_acceleration(const std::vector<Sample>& c) {
    return (c.back().vx - c.front().vx) / (c.back().t - c.front().t);
}

const double kG = 9.81, kDx = 0.002;

} // namespace

// Static friction: below the friction angle the floor holds the block. After the first
// 0.1 s of elastic settling its centre moves by less than 0.05 dx (measured 0.005 dx, a
// vibration of the block) and no particle of its base row by more than 0.01 dx (measured
// 0.0016 dx: a micro-slip under the rear of the block, where the friction's torque leaves
// the least normal force). A floor that lets the block creep fails both: with the shear
// stress mirrored for the stress regularisation too, the block crept at 1.65 mm/s, its
// centre by 0.17 dx and its base row by 0.11 dx in these 0.2 s.
TEST(FloorFriction, BlockBelowTheFrictionAngleStaysPut) {
    const auto c = slide(15, 20, {0.0, 0.1, 0.2, 0.3});
    EXPECT_LT(std::abs(c.back().x - c[1].x), 0.05 * kDx);
    EXPECT_LT(std::abs(c.back().x - c.front().x), 0.05 * kDx);
    double worst = 0;
    ASSERT_GE(c[1].base.size(), 40u);
    for (const auto& [id, x] : c[1].base)
        worst = std::max(worst, std::abs(c.back().base.at(id) - x));
    std::printf("base row: largest move from 0.1 to 0.3 s %.3g dx\n", worst / kDx);
    EXPECT_LT(worst, 0.01 * kDx);
}

// Kinetic friction: above the friction angle the block slides, and the floor's friction
// is tan(delta) times its normal force on every particle of the base, so that the centre
// of mass accelerates at g (sin beta - cos beta tan delta) (the force balance of a rigid
// block). The floor's normal force oscillates with the block's elastic ringing and the
// slip pulses a sliding elastic body forms (docs/soil.md), by up to 4.4% of the
// acceleration between samples 0.05 s apart; over 0.25 s the mean is within 2%. The
// frictionless floor (delta = 0) gives g sin beta to the same 2%: no lattice drag of the
// floor is left.
TEST(FloorFriction, BlockAboveTheFrictionAngleSlidesWithKineticFriction) {
    const double beta = 30 * M_PI / 180, delta = 20 * M_PI / 180;
    const auto c = slide(30, 20, {0.05, 0.3});
    const double expected = kG * (std::sin(beta) - std::cos(beta) * std::tan(delta));
    std::printf("mean acceleration %.4f m/s^2, expected %.4f\n", mean_acceleration(c), expected);
    EXPECT_NEAR(mean_acceleration(c) / expected, 1.0, 0.02);
    const auto f = slide(30, 0, {0.05, 0.15});
    std::printf("frictionless: %.4f m/s^2, expected %.4f\n", mean_acceleration(f),
                kG * std::sin(beta));
    EXPECT_NEAR(mean_acceleration(f) / (kG * std::sin(beta)), 1.0, 0.02);
}
