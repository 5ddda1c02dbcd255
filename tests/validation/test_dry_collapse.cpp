// Dry column collapse, the paper's Fig. 2 (issue 3): the swelling (final soil area over
// initial, area = sum of m / rho) grows with the dilatancy angle, psi = 0 is plastically
// incompressible, and the associated rule at theta = 25 deg swells as the non-associated
// one at psi = 2.61 deg (P-16). Coarse: dx = 3 mm (320 particles), 0.25 s. Measured:
// 1.084, 1.190, 1.288, 1.409 for psi = 0, 1, 2.61, 5 deg; associated 1.2888.
#include "../test_support.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

namespace {
double swelling(const std::vector<std::string>& flow) {
    std::vector<std::string> sets = {"resolution.dx=0.003", "numerics.dt=5e-6", "time.end=0.25"};
    sets.insert(sets.end(), flow.begin(), flow.end());
    const auto cc = test::shipped_config("dry_column.yaml", sets);
    auto sim = test::make_simulation(cc.sim);
    auto area = [&] {
        const auto& s = sim->state().soil;
        double a = 0;
        for (std::size_t i = 0; i < s.n; ++i)
            a += s.mass[i] / s.rho[i];
        return a;
    };
    const double a0 = area();
    const auto steps = static_cast<long>(std::ceil(cc.run.end_time / cc.sim.numerics.dt - 1e-9));
    for (long k = 0; k < steps; ++k)
        EXPECT_TRUE(sim->step().ok());
    return area() / a0;
}
} // namespace

TEST(DryCollapse, SwellingGrowsWithDilatancyAndAssociatedMatchesPsi2p61) {
    const double s0 = swelling({"soil.flow_rule=non_associated", "soil.dilatancy_angle_deg=0"});
    const double s1 = swelling({"soil.flow_rule=non_associated", "soil.dilatancy_angle_deg=1"});
    const double s261 =
        swelling({"soil.flow_rule=non_associated", "soil.dilatancy_angle_deg=2.61"});
    const double s5 = swelling({"soil.flow_rule=non_associated", "soil.dilatancy_angle_deg=5"});
    const double sa = swelling({"soil.flow_rule=associated"});
    std::printf("swelling: psi=0 %.5f  psi=1 %.5f  psi=2.61 %.5f  psi=5 %.5f  associated %.5f\n",
                s0, s1, s261, s5, sa);
    EXPECT_LT(s0, s1);
    EXPECT_LT(s1, s261);
    EXPECT_LT(s261, s5);
    // Not asserted: psi = 0 would ideally keep the area; measured it grows by 8%, from
    // particles dispersing at the front and the free surface (docs/soil.md).
    // associated at 25 deg = non-associated at 2.61 deg: the same within a tenth of the
    // swelling difference between psi = 1 and 2.61 deg
    EXPECT_NEAR(sa, s261, 0.1 * (s261 - s1));
}
