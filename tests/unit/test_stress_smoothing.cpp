// The soil stress regularisation's interpolation (core/soil/stress_smoothing.hpp): the
// linear (moving least squares) form reproduces a linear stress field exactly wherever
// its neighbours span the plane, at a free surface and with uneven volumes too; the
// Shepard form does not there, and that bias ratchets the lateral stress of a layer at
// rest (docs/soil.md). Exactness is asserted to 1e-9 of the stress scale: round-off of
// sums of a few dozen terms.
#include "core/soil/stress_smoothing.hpp"
#include "core/sph/pair_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mixsph;

namespace {

struct Sources {
    std::vector<double> x, y, vol, sxx, syy, sxy, szz;
};

// A lattice of spacing dx below y = top (a free surface there), volumes varying by row
// as a density zigzag would make them, carrying sigma = a + b x + c y per component.
Sources linear_field_below(double dx, double top) {
    Sources s;
    for (int i = -6; i <= 6; ++i)
        for (int j = 0; j < 8; ++j) {
            const double x = i * dx, y = top - (j + 0.5) * dx;
            s.x.push_back(x);
            s.y.push_back(y);
            s.vol.push_back(dx * dx * (j % 2 == 0 ? 1.01 : 0.99));
            s.sxx.push_back(-300.0 - 40e3 * x + 8e3 * (y - top));
            s.syy.push_back(-500.0 + 1e3 * x + 14e3 * (y - top));
            s.sxy.push_back(20.0 + 3e3 * x - 2e3 * y);
            s.szz.push_back(-290.0 + 8e3 * (y - top));
        }
    return s;
}

// Through the neighbour loop every pass uses (gather): one row range over all sources,
// the arrays padded by a lane block as the particle arrays are.
Stress smooth_at(Sources s, double xa, double ya, double dx, SmoothingForm form,
                 double max_correction = 1e300) {
    const int n = static_cast<int>(s.x.size());
    for (auto* v : {&s.x, &s.y, &s.vol, &s.sxx, &s.syy, &s.sxy, &s.szz})
        v->resize(static_cast<std::size_t>(n + kLanes), 0.0);
    const WendlandQuintic2D kernel(1.5 * dx);
    RowRanges rows{};
    rows.end[0] = n;
    const auto sums =
        gather(rows, StressSmoothingEval{kernel, s.x.data(), s.y.data(), s.vol.data(), s.sxx.data(),
                                         s.syy.data(), s.sxy.data(), s.szz.data(), xa, ya});
    double m[StressSmoothingEval::kSums];
    for (int k = 0; k < StressSmoothingEval::kSums; ++k)
        m[k] = sums.total(k);
    return smoothed_stress(m, form, max_correction);
}

} // namespace

TEST(StressSmoothing, LinearFormReproducesALinearFieldAtAFreeSurface) {
    const double dx = 0.0025, top = 0.04;
    const Sources s = linear_field_below(dx, top);
    // the top row (neighbours on one side only) and a row inside
    for (const int row : {0, 4}) {
        const std::size_t k = 6 * 8 + row; // column x = 0
        const Stress t = smooth_at(s, s.x[k], s.y[k], dx, SmoothingForm::Linear);
        EXPECT_NEAR(t.xx, s.sxx[k], 1e-9 * 500) << "row " << row;
        EXPECT_NEAR(t.yy, s.syy[k], 1e-9 * 500) << "row " << row;
        EXPECT_NEAR(t.xy, s.sxy[k], 1e-9 * 500) << "row " << row;
        EXPECT_NEAR(t.zz, s.szz[k], 1e-9 * 500) << "row " << row;
    }
}

TEST(StressSmoothing, ShepardFormIsBiasedAtAFreeSurface) {
    // The fault the linear form mends: at the top row Shepard averages only deeper,
    // more compressed rows. Its bias is about half a row's stress step (14e3 * dx = 35 Pa).
    const double dx = 0.0025, top = 0.04;
    const Sources s = linear_field_below(dx, top);
    const std::size_t k = 6 * 8; // top row, x = 0
    const Stress t = smooth_at(s, s.x[k], s.y[k], dx, SmoothingForm::Shepard);
    EXPECT_LT(t.yy, s.syy[k] - 0.25 * 14e3 * dx);
}

TEST(StressSmoothing, TheLinearCorrectionIsLimited) {
    // at the top row the correction of sigma_yy is about half a row's stress step
    // (14e3 Pa/m * dx / 2 = 17.5 Pa): a limit of 5 Pa leaves Shepard + 5 Pa exactly
    const double dx = 0.0025, top = 0.04;
    const Sources s = linear_field_below(dx, top);
    const std::size_t k = 6 * 8;
    const Stress shep = smooth_at(s, s.x[k], s.y[k], dx, SmoothingForm::Shepard);
    const Stress lim = smooth_at(s, s.x[k], s.y[k], dx, SmoothingForm::Linear, 5.0);
    EXPECT_NEAR(lim.yy - shep.yy, 5.0, 1e-9);
    const Stress free = smooth_at(s, s.x[k], s.y[k], dx, SmoothingForm::Linear, 100.0);
    EXPECT_NEAR(free.yy, s.syy[k], 1e-9 * 500); // within the limit: exact
}

TEST(StressSmoothing, NeighboursOnALineFallBackToShepard) {
    // A chain of particles (a detached grain stream): the moment matrix is singular
    // across the chain, and the linear form must not divide by it.
    const double dx = 0.0025;
    Sources s;
    for (int i = -3; i <= 3; ++i) {
        s.x.push_back(i * dx);
        s.y.push_back(0.0);
        s.vol.push_back(dx * dx);
        s.sxx.push_back(-100.0 - i * 10.0);
        s.syy.push_back(-200.0);
        s.sxy.push_back(0.0);
        s.szz.push_back(-100.0);
    }
    const Stress lin = smooth_at(s, 0.0, 0.0, dx, SmoothingForm::Linear);
    const Stress shep = smooth_at(s, 0.0, 0.0, dx, SmoothingForm::Shepard);
    EXPECT_TRUE(std::isfinite(lin.xx));
    EXPECT_DOUBLE_EQ(lin.xx, shep.xx);
    EXPECT_DOUBLE_EQ(lin.yy, shep.yy);
}
