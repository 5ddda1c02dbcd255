// Terzaghi's series as the consolidation test and `mixsph extract consolidation` use it
// (extract/consolidation.hpp), against the textbook values and its own profile.
#include "extract/consolidation.hpp"

#include <gtest/gtest.h>

using namespace mixsph::extract;

namespace {
TerzaghiColumn column() {
    TerzaghiColumn c;
    c.height = 0.05;
    c.surcharge = 1e4;
    c.B = 1;
    c.cv = 4e-3;
    return c;
}
} // namespace

// The tabulated degrees of consolidation (U = 50% at T_v = 0.197, 90% at 0.848) to the
// three digits the tables give.
TEST(TerzaghiSeries, DegreeMatchesTheTabulatedValues) {
    const auto c = column();
    EXPECT_NEAR(c.degree(0.197), 0.50, 0.001);
    EXPECT_NEAR(c.degree(0.848), 0.90, 0.001);
    EXPECT_NEAR(c.excess(c.height, 1e-3), 1.0, 1e-9); // the undrained base at first
    EXPECT_NEAR(c.excess(0.0, 0.3), 0.0, 1e-12);      // the drained top
}

// The degree below a depth is one minus the mean of the excess profile below it: a
// midpoint quadrature of excess() over 2000 slices (error of order 1e-7) agrees.
TEST(TerzaghiSeries, DegreeBelowADepthIsOneMinusTheMeanExcessBelowIt) {
    const auto c = column();
    for (double Tv : {0.02, 0.1, 0.5, 1.0})
        for (double z : {0.0, 0.1 * c.height, 0.5 * c.height}) {
            const int n = 2000;
            double mean = 0;
            for (int i = 0; i < n; ++i)
                mean += c.excess(z + (i + 0.5) * (c.height - z) / n, Tv) / n;
            EXPECT_NEAR(c.degree_below(z, Tv), 1 - mean, 1e-6) << "T_v " << Tv << " z " << z;
        }
}
