// Wendland quintic kernel: normalisation, gradient, support (docs/formulation.md, "Kernel and
// neighbour search").
#include "core/sph/kernel.hpp"
#include "core/sph/pair_loop.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

TEST(Kernel, IntegratesToOneOverTheSupport) {
    // Midpoint quadrature in polar coordinates; the kernel is C2, so 4000 rings give
    // ~1e-7 accuracy: the 1e-6 tolerance is quadrature error, not model error.
    const WendlandQuintic2D k(0.01);
    const int n = 4000;
    const double dr = k.support / n;
    double integral = 0;
    for (int i = 0; i < n; ++i) {
        const double r = (i + 0.5) * dr;
        integral += k.value(r) * 2 * M_PI * r * dr;
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
}

TEST(Kernel, LatticeSumIsNearOneAtTheDefaultResolution) {
    // Sum of W over a square lattice with h = 1.5 dx: the discrete normalisation the
    // solver sees (1.0051 for Wendland C2 at this h/dx). The momentum balance test
    // relies on it being within 1%.
    const double dx = 1.0;
    const WendlandQuintic2D k(1.5 * dx);
    double sum = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            sum += k.value(std::hypot(i * dx, j * dx)) * dx * dx;
    EXPECT_NEAR(sum, 1.0, 1e-2);
}

TEST(Kernel, VanishesAtAndBeyondTheSupport) {
    const WendlandQuintic2D k(0.02);
    EXPECT_EQ(k.value(k.support), 0.0);
    EXPECT_EQ(k.value(1.5 * k.support), 0.0);
    EXPECT_EQ(k.derivative(k.support), 0.0);
    EXPECT_GT(k.value(0.999 * k.support), 0.0);
    // the masked pair geometry must agree
    const PairGeometry out = pair_geometry(k, 0.0, 0.0, 1.0001 * k.support, 0.0, true);
    EXPECT_EQ(out.W, 0.0);
    EXPECT_EQ(out.F, 0.0);
}

TEST(Kernel, GradientMatchesFiniteDifferences) {
    const WendlandQuintic2D k(0.01);
    for (double q : {0.1, 0.5, 1.0, 1.5, 1.9}) {
        const double r = q * k.h, e = 1e-7 * k.h;
        const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
        // central differences of a smooth function: relative error ~ (e/h)^2, far below 1e-6
        EXPECT_NEAR(k.derivative(r), fd, 1e-6 * std::abs(fd)) << "q = " << q;
        const PairGeometry g = pair_geometry(k, r, 0.0, 0.0, 0.0, true);
        EXPECT_NEAR(g.F * g.rx, fd, 1e-6 * std::abs(fd)) << "q = " << q;
        EXPECT_NEAR(g.W, k.value(r), 1e-12 * k.value(0));
    }
}

TEST(Kernel, PeakValueIsTheAnalyticOne) {
    const double h = 0.003;
    const WendlandQuintic2D k(h);
    EXPECT_DOUBLE_EQ(k.value(0), 7.0 / (4.0 * M_PI * h * h));
}
