// The soil's rate terms beyond the constitutive model: the hourglass control.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
            p.tank = {0.05, 0.06, 0.0, true, 0.0}; // periodic, dry
            p.column.height = 0.04;
            p.resolution.dx = dx;
            p.numerics.gravity = 0;
            p.numerics.dt = 1e-6;
            p.soil.geostatic_start = false;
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
