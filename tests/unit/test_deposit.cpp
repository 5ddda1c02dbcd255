// The deposit surface, front and slope on synthetic deposits with a known answer
// (issue 7): a rectangle and a right triangle of grains on the lattice of a run.
#include "extract/deposit.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mixsph::extract;

namespace {
constexpr double kDx = 0.0025;

DepositGrid grid() {
    return {kDx, 1.5 * kDx, 0.30, 0.55 * kDx * kDx, 0.55};
}

/// Lattice sites ((i + 1/2) dx, (j + 1/2) dx) under the surface top(x).
template <class Top> void fill(Top top, std::vector<double>& xs, std::vector<double>& ys) {
    for (int i = 0; i < 120; ++i)
        for (int j = 0; j < 40; ++j) {
            const double x = (i + 0.5) * kDx, y = (j + 0.5) * kDx;
            if (y < top(x)) xs.push_back(x), ys.push_back(y);
        }
}
} // namespace

TEST(Deposit, RectangleReadsBackItsHeightAndLength) {
    std::vector<double> xs, ys;
    const double L = 0.06, H = 0.04; // 24 x 16 grains
    fill([&](double x) { return x < L ? H : 0.0; }, xs, ys);
    const auto profile = surface_profile(grid(), xs, ys);
    for (const auto& p : profile) {
        if (p.x < L - 3 * kDx) {
            EXPECT_NEAR(p.height, H, kDx / 8) << "x " << p.x;
        } else if (p.x > L + 3 * kDx) {
            EXPECT_EQ(p.height, 0.0) << "x " << p.x;
        }
    }
    const auto d = deposit_shape(grid(), profile, grid().dx);
    EXPECT_NEAR(d.front, L, kDx);
    EXPECT_NEAR(d.height, H, kDx / 8);
}

TEST(Deposit, TriangleGivesItsSlope) {
    std::vector<double> xs, ys;
    const double L = 0.2, H = 0.05; // surface y = H (1 - x / L)
    fill([&](double x) { return H * (1 - x / L); }, xs, ys);
    const auto profile = surface_profile(grid(), xs, ys);
    const auto d = deposit_shape(grid(), profile, grid().dx);
    // the deposit is at least dx deep up to x = L (1 - dx / H), within one cell
    EXPECT_NEAR(d.front, L * (1 - kDx / H), 2 * kDx);
    // and at least H/2 deep up to x = L/2: the front at a chosen depth
    EXPECT_NEAR(deposit_shape(grid(), profile, 0.5 * H).front, 0.5 * L, 2 * kDx);
    EXPECT_NEAR(d.height, H, kDx);
    // the surface's slope over its middle half, by least squares
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const auto& p : profile)
        if (p.x > 0.25 * L && p.x < 0.75 * L) {
            sx += p.x, sy += p.height, sxx += p.x * p.x, sxy += p.x * p.height;
            ++n;
        }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    EXPECT_NEAR(slope, -H / L, 0.05 * H / L);
}

TEST(Deposit, AStrayGrainIsNotADeposit) {
    std::vector<double> xs{0.25}, ys{0.01};
    const auto d = deposit_shape(grid(), surface_profile(grid(), xs, ys), grid().dx);
    EXPECT_EQ(d.front, 0.0);
}

TEST(Deposit, AnUnmovedFrontIsTheColumnLengthExactly) {
    // the front is a column's right edge, (c + 1) dx; as x_c + dx / 2 it rounded off
    // it and an unmoved column read as a runout of 1e-16 instead of 0
    for (const double dx : {0.004, 0.0025, 0.00125}) {
        const DepositGrid g{dx, 1.5 * dx, 0.30, 0.55 * dx * dx, 0.55};
        for (int columns = 10; columns <= 60; ++columns) {
            const double length = columns * dx; // how a config's column of whole dx reads
            std::vector<SurfacePoint> profile;
            for (int c = 0; c < 80; ++c)
                profile.push_back({(c + 0.5) * dx, c < columns ? 2 * dx : 0.0});
            ASSERT_EQ(deposit_shape(g, profile, g.dx).front, length) << columns << " x " << dx;
        }
    }
}
