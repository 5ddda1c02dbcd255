// 2D dam break against Martin & Moyce (1952): surge front Z = x/a against
// T = t sqrt(2g/a) for the shipped configs/dam_break.yaml (a = 2.25 in, dx = a/40).
//
// Tolerance 15%: models that release the column instantly lead the experiment early
// on, because the real gate takes a finite time to open (Colagrossi & Landrini 2003
// and Koshizuka & Oka 1996 both run ahead by ~10% for T < 2.5), and at dx = a/40 the
// front is defined to one particle spacing, 2.5% of a.
#include "../test_support.hpp"

#include "core/diagnostics.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace mixsph;

namespace {
std::vector<std::pair<double, double>> experiment() {
    std::ifstream in(test::source_path("tests/data/martin_moyce_1952.csv"));
    std::vector<std::pair<double, double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::istringstream ss(line);
        double T, Z;
        char comma;
        ss >> T >> comma >> Z;
        rows.emplace_back(T, Z);
    }
    return rows;
}
} // namespace

TEST(DamBreak, SurgeFrontFollowsMartinMoyce1952) {
    const auto cc = test::shipped_config("dam_break.yaml", {"time.end=0.245"});
    const double a = cc.sim.column.length, dx = cc.sim.resolution.dx, g = cc.sim.numerics.gravity;
    ASSERT_NEAR(cc.sim.column.height, 2 * a, 1e-12);
    auto sim = test::make_simulation(cc.sim);
    std::vector<double> T{0}, Z{(water_diagnostics(sim->state().water).front + 0.5 * dx) / a};
    const double scale = std::sqrt(2 * g / a);
    while (sim->state().integrator.time < cc.run.end_time) {
        ASSERT_TRUE(sim->step().ok());
        if (sim->state().integrator.step % 20 == 0) {
            T.push_back(sim->state().integrator.time * scale);
            Z.push_back((water_diagnostics(sim->state().water).front + 0.5 * dx) / a);
        }
    }
    const auto data = experiment();
    ASSERT_GE(data.size(), 7u);
    for (const auto& [Te, Ze] : data) {
        ASSERT_LE(Te, T.back());
        std::size_t k = 1;
        while (T[k] < Te)
            ++k;
        const double Zs = Z[k - 1] + (Z[k] - Z[k - 1]) * (Te - T[k - 1]) / (T[k] - T[k - 1]);
        EXPECT_NEAR(Zs, Ze, 0.15 * Ze) << "T = " << Te;
        std::printf("T = %.3f  Z experiment %.3f  Z mixsph %.3f  (%+.1f%%)\n", Te, Ze, Zs,
                    100 * (Zs - Ze) / Ze);
    }
}
