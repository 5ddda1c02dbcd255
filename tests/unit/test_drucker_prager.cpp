// Drucker-Prager constitutive update (docs/formulation.md, "Soil"; issue 3).
#include "core/soil/drucker_prager.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

namespace {
DruckerPrager table1(FlowRule rule, double theta, double psi = 0) {
    return DruckerPrager::from_material(150e6, 0.3, theta, 0.0, rule, psi);
}

/// Integrates a constant velocity gradient from a stress on the yield surface, with
/// the return mapping after each update: the solver's constitutive path.
Stress shear(const DruckerPrager& m, Stress s, const VelocityGradient& L, int steps, double dt,
             double& volumetric_plastic) {
    volumetric_plastic = 0;
    for (int k = 0; k < steps; ++k) {
        const StressRate r = stress_rate(m, s, L);
        s.xx += dt * r.rate.xx;
        s.yy += dt * r.rate.yy;
        s.xy += dt * r.rate.xy;
        s.zz += dt * r.rate.zz;
        return_map(m, s);
        volumetric_plastic +=
            dt * r.plastic_multiplier_rate * 3.0 * m.b; // trace of lambda dH/dsigma
    }
    return s;
}
} // namespace

TEST(DruckerPrager, AlphaThetaOfTheFrictionAngle) {
    const auto m = table1(FlowRule::Associated, 25);
    const double t = std::tan(25 * M_PI / 180);
    EXPECT_DOUBLE_EQ(m.alpha, t / std::sqrt(9 + 12 * t * t));
    EXPECT_EQ(m.kc, 0.0);
    EXPECT_NEAR(m.K, 125e6, 1);
    EXPECT_NEAR(m.G, 150e6 / 2.6, 1);
}

TEST(DruckerPrager, AssociatedAt25DegreesEqualsNonAssociatedAt2p61) {
    // The paper's Eq. (16): alpha_theta(25 deg) = 3 sin(psi) gives psi = 2.61 deg, and the plastic
    // responses coincide. 2.61 is the paper's rounding of 2.6096..., so the rates agree
    // to the relative size of that rounding (1e-3), not to machine precision.
    const auto a = table1(FlowRule::Associated, 25);
    const double psi = std::asin(a.alpha / 3.0) * 180 / M_PI;
    EXPECT_NEAR(psi, 2.61, 0.005);
    const auto exact = table1(FlowRule::NonAssociated, 25, psi);
    const auto paper = table1(FlowRule::NonAssociated, 25, 2.61);
    Stress s{-2e4, -5e4, 0, -3e4};
    return_map(a, s);
    s.xy = 0.99 * std::sqrt(std::max(0.0, std::pow(-a.alpha * s.I1(), 2) - (s.J2() - s.xy * s.xy)));
    return_map(a, s);
    ASSERT_NEAR(a.yield(s), 0.0, 1e-6 * std::abs(a.alpha * s.I1()));
    const VelocityGradient L{0.3, 1.0, 0.2, -0.1};
    const StressRate ra = stress_rate(a, s, L), re = stress_rate(exact, s, L),
                     rp = stress_rate(paper, s, L);
    ASSERT_GT(ra.plastic_multiplier_rate, 0.0);
    EXPECT_NEAR(re.plastic_multiplier_rate, ra.plastic_multiplier_rate,
                1e-9 * ra.plastic_multiplier_rate);
    EXPECT_NEAR(re.rate.xx, ra.rate.xx, 1e-9 * std::abs(ra.rate.xx));
    EXPECT_NEAR(rp.plastic_multiplier_rate, ra.plastic_multiplier_rate,
                1e-3 * ra.plastic_multiplier_rate);
    // and along a whole shearing path the dilatancy is the same
    double va = 0, vp = 0;
    shear(a, s, L, 2000, 1e-6, va);
    shear(paper, s, L, 2000, 1e-6, vp);
    EXPECT_NEAR(vp, va, 2e-3 * std::abs(va));
}

TEST(DruckerPrager, StressOutsideTheSurfaceIsReturnedExactlyOntoIt) {
    const auto m = table1(FlowRule::NonAssociated, 25, 0);
    Stress s{-1e4, -8e4, 3e4, -2e4};
    ASSERT_GT(m.yield(s), 0.0);
    const double I1 = s.I1();
    EXPECT_TRUE(return_map(m, s));
    EXPECT_NEAR(m.yield(s), 0.0, 1e-10 * std::abs(I1));
    EXPECT_DOUBLE_EQ(s.I1(), I1); // scaling keeps the mean stress
    Stress inside{-5e4, -5e4, 1e3, -5e4};
    const Stress before = inside;
    EXPECT_FALSE(return_map(m, inside));
    EXPECT_EQ(inside.xx, before.xx);
    EXPECT_EQ(inside.xy, before.xy);
}

TEST(DruckerPrager, TensionCutOff) {
    // cohesionless: no tension at all; a tensile state returns to the apex I1 = 0
    const auto m = table1(FlowRule::NonAssociated, 25, 0);
    Stress s{2e3, -1e3, 5e2, 1e3};
    ASSERT_GT(s.I1(), 0);
    EXPECT_TRUE(return_map(m, s));
    EXPECT_NEAR(s.I1(), 0.0, 1e-9);
    EXPECT_NEAR(s.J2(), 0.0, 1e-9);
    // with cohesion the apex sits at I1 = kc / alpha
    const auto c = DruckerPrager::from_material(150e6, 0.3, 25, 1e3, FlowRule::Associated, 0);
    Stress t{1e5, 1e5, 0, 1e5};
    return_map(c, t);
    EXPECT_NEAR(t.I1(), c.kc / c.alpha, 1e-6 * c.kc / c.alpha);
}

TEST(DruckerPrager, JaumannRotationUnderPureSpinConservesInvariants) {
    const auto m = table1(FlowRule::NonAssociated, 25, 0);
    Stress s{-3e4, -7e4, 1.2e4, -4e4};
    const double I1 = s.I1(), J2 = s.J2();
    const VelocityGradient spin{0, 2.0, -2.0, 0}; // rigid rotation, omega = 2 rad/s
    const double dt = 1e-5;
    for (int k = 0; k < 100000; ++k) { // a full second: 2 rad of rotation
        // midpoint (RK2) so the test measures the rate, not a first-order integration error
        const StressRate r1 = stress_rate(m, s, spin);
        Stress mid{s.xx + 0.5 * dt * r1.rate.xx, s.yy + 0.5 * dt * r1.rate.yy,
                   s.xy + 0.5 * dt * r1.rate.xy, s.zz + 0.5 * dt * r1.rate.zz};
        const StressRate r2 = stress_rate(m, mid, spin);
        EXPECT_EQ(r2.plastic_multiplier_rate, 0.0);
        s.xx += dt * r2.rate.xx;
        s.yy += dt * r2.rate.yy;
        s.xy += dt * r2.rate.xy;
        s.zz += dt * r2.rate.zz;
    }
    EXPECT_NEAR(s.I1(), I1, 1e-9 * std::abs(I1));
    EXPECT_NEAR(s.J2(), J2, 1e-6 * J2); // RK2 over 1e5 steps: ~(omega dt)^2 drift
}

TEST(DruckerPrager, ElasticResponseBelowYield) {
    const auto m = table1(FlowRule::Associated, 25);
    const Stress s{-5e4, -5e4, 0, -5e4}; // isotropic compression: far inside
    const StressRate r = stress_rate(m, s, {1e-3, 0, 0, 0});
    EXPECT_EQ(r.plastic_multiplier_rate, 0.0);
    EXPECT_NEAR(r.rate.xx, (m.K + 4.0 / 3.0 * m.G) * 1e-3, 1e-6 * m.K); // constrained modulus
    EXPECT_NEAR(r.rate.yy, (m.K - 2.0 / 3.0 * m.G) * 1e-3, 1e-6 * m.K);
}
