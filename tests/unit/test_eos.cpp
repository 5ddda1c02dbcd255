// Tait equation of state and its inverse (docs/formulation.md, "Equation of state").
#include "core/water/equation_of_state.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

TEST(EquationOfState, PaperConstants) {
    const TaitEOS eos(1000, 10, 7);
    EXPECT_NEAR(eos.B, 1.4285e4, 1.0); // the paper quotes B = 1.4285e4 Pa (5 figures)
    EXPECT_EQ(eos.pressure(1000), 0.0);
}

TEST(EquationOfState, InverseRoundTrips) {
    const TaitEOS eos(1000, 10, 7);
    for (double p : {-5000.0, -100.0, 0.0, 1.0, 784.8, 1.0e4}) {
        const double rho = eos.density(p);
        EXPECT_NEAR(eos.pressure(rho), p, 1e-9 * (1 + std::abs(p)));
    }
}

TEST(EquationOfState, FastPathEqualsPow) {
    const TaitEOS eos(1000, 25, 7);
    for (double rho : {990.0, 1000.0, 1003.7, 1012.0})
        EXPECT_NEAR(tait_pressure_fast(eos, rho), eos.pressure(rho), 1e-10 * eos.B);
}

TEST(EquationOfState, IncreasesWithDensity) {
    const TaitEOS eos(1000, 10, 7);
    EXPECT_LT(eos.pressure(999), eos.pressure(1000));
    EXPECT_LT(eos.pressure(1000), eos.pressure(1001));
}

TEST(EquationOfState, FastInverseEqualsPow) {
    const TaitEOS eos(1000, 10, 7);
    for (double p : {-4000.0, -10.0, 0.0, 5.0, 784.8, 3000.0, 7000.0, 2.0e4})
        EXPECT_NEAR(tait_density_fast(eos, p), eos.density(p), 1e-12 * eos.rho0) << p;
}
