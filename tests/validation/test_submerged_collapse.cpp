// The paper's central finding at coarse resolution (issue 4): a loose submerged column
// (phi_s0 = 0.55, theta = 5 deg, k = 5e-3 m/s) collapses quickly and far, a dense one
// (phi_s0 = 0.60, theta = 25 deg, k = 5e-5 m/s) creeps; at t = 2 s the pore water inside
// the dense column is below hydrostatic (it dilates) and inside the loose one above
// (it contracts); and lower k slows the dense collapse (Fig. 7). dx = 5 mm, 12 particles
// across the column: the shipped configs at 4x the paper's spacing. Full-resolution
// results are in docs/coupling.md.
#include "../test_support.hpp"

#include "core/diagnostics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace mixsph;

namespace {
const std::vector<std::string> kCoarse = {"resolution.dx=0.005", "numerics.dt=1e-5"};

struct Snapshot {
    double front;          ///< furthest soil particle, m
    double height;         ///< highest soil particle (H_f), m
    double mixture_excess; ///< mean excess pore pressure of the water in the column, Pa
    /// the pore water in the column's core (x < 0.04 m, y < 0.02 m) relative to the free
    /// water at the same depths (0.2 < x < 0.28 m): the paper's sense of "negative", Pa
    double core_relative;
};

/// Runs a shipped config at the coarse resolution, sampling at the given times.
std::map<double, Snapshot> run(const std::string& config, std::vector<std::string> overrides,
                               const std::vector<double>& times) {
    overrides.insert(overrides.end(), kCoarse.begin(), kCoarse.end());
    const auto cc = test::shipped_config(config, overrides);
    auto sim = test::make_simulation(cc.sim);
    std::map<double, Snapshot> out;
    for (double t : times) {
        const auto steps = std::lround(t / cc.sim.numerics.water_dt());
        while (sim->state().integrator.step < steps)
            EXPECT_TRUE(sim->step().ok());
        const auto& w = sim->state().water;
        double sum = 0, core = 0, free = 0;
        int n = 0, n_core = 0, n_free = 0;
        for (std::size_t a = 0; a < w.n; ++a) {
            const double excess =
                sim->eos().pressure(w.rho[a] / w.phi[a]) - sim->hydrostatic_pressure(w.y[a]);
            if (w.phi[a] < 0.6) { // in the pores of the column (ambient water has phi = 1)
                sum += excess;
                ++n;
            }
            if (w.y[a] >= 0.02) continue;
            if (w.x[a] < 0.04) {
                core += excess;
                ++n_core;
            } else if (w.x[a] > 0.2 && w.x[a] < 0.28) {
                free += excess;
                ++n_free;
            }
        }
        const auto soil = soil_diagnostics(sim->state().soil);
        out[t] = {soil.front, soil.max_height, n ? sum / n : 0.0,
                  n_core && n_free ? core / n_core - free / n_free : 0.0};
    }
    return out;
}
} // namespace

TEST(SubmergedCollapse, LooseRunsOutFarDenseCreepsWithOppositePorePressures) {
    const auto loose = run("submerged_loose.yaml", {}, {1.0, 2.0});
    const auto dense = run("submerged_dense.yaml", {}, {0.5, 1.0, 2.0});
    const double front0 = 0.06 - 0.0025; // the column's last particle at t = 0
    const double loose_runout = loose.at(1.0).front - front0;
    const double dense_runout = dense.at(1.0).front - front0;
    std::printf("front advance at t = 1 s: loose %.4f m, dense %.4f m\n", loose_runout,
                dense_runout);
    std::printf("excess pore pressure in the column at t = 2 s: loose %.2f Pa, dense %.2f Pa\n",
                loose.at(2.0).mixture_excess, dense.at(2.0).mixture_excess);
    // "much further": at least 5x (measured 30x); the loose front has passed half L_i
    EXPECT_GT(loose_runout, 0.5 * 0.06);
    EXPECT_GT(loose_runout, 5 * dense_runout);
    // signs, each beyond 2 Pa: the resting layer's row means stay within 0.8 Pa of
    // hydrostatic, so 2 Pa is above the noise floor
    EXPECT_LT(dense.at(2.0).mixture_excess, -2.0);
    EXPECT_GT(loose.at(2.0).mixture_excess, 2.0);
    // During the flow the dense core is below the free water at the same depths, the
    // paper's Fig. 9 "negative" (measured -23.5 and -28.4 Pa at 0.5 and 1 s; -22.6 Pa at
    // 0.5 s at the paper's spacing). The same 2 Pa noise floor. The loose core is below
    // the free water too during the flow, the paper's opposite, and is not asserted
    // (docs/validation.md, "The loose column dilates").
    std::printf("dense core relative to the free water: %.2f Pa at 0.5 s, %.2f Pa at 1 s\n",
                dense.at(0.5).core_relative, dense.at(1.0).core_relative);
    EXPECT_LT(dense.at(0.5).core_relative, -2.0);
    EXPECT_LT(dense.at(1.0).core_relative, -2.0);
}

TEST(SubmergedCollapse, DenseSlowsAsConductivityFalls) {
    double previous = 1e9;
    for (const char* k : {"5e-3", "5e-4", "5e-5"}) {
        const auto r =
            run("submerged_dense.yaml", {std::string("coupling.conductivity=") + k}, {0.5});
        const double advance = r.at(0.5).front - (0.06 - 0.0025);
        std::printf("k = %s m/s: front advance at t = 0.5 s %.4f m\n", k, advance);
        EXPECT_LT(advance, 0.8 * previous) << "k = " << k; // each decade at least 20% slower
        EXPECT_GT(advance, 0.0);
        previous = advance;
    }
}

// Multi-rate against single-rate: the loose and the dense column at the coarse spacing
// with auto sub-steps (19 soil steps in each water step of 1.9e-4 s, the water's acoustic
// limit) agree at 0.25 and 0.5 s (50,000 single-rate steps each, what CI affords) to the
// issue's tolerances: the front within one spacing, the column's height H_f within 2%,
// and the column's mean excess pore pressure within 10% or 2 Pa (the resting layer's
// noise floor, above), whichever is larger. Measured to 1 s (docs/validation.md): fronts
// and H_f the same to 0.1 mm, the pore pressure within 0.25 Pa.
TEST(SubmergedCollapse, MultiRateAgreesWithSingleRate) {
    const std::vector<double> times = {0.25, 0.5};
    for (const char* config : {"submerged_loose.yaml", "submerged_dense.yaml"}) {
        const auto single = run(config, {}, times);
        const auto multi = run(config, {"numerics.substeps=auto"}, times);
        for (const double t : times) {
            const Snapshot &a = single.at(t), &b = multi.at(t);
            std::printf("%s t = %.2f s: front %.4f / %.4f m, H_f %.4f / %.4f m, excess %.2f / "
                        "%.2f Pa (single / multi-rate)\n",
                        config, t, a.front, b.front, a.height, b.height, a.mixture_excess,
                        b.mixture_excess);
            EXPECT_NEAR(b.front, a.front, 0.005) << config << " t " << t;
            EXPECT_NEAR(b.height, a.height, 0.02 * a.height) << config << " t " << t;
            EXPECT_NEAR(b.mixture_excess, a.mixture_excess,
                        std::max(2.0, 0.1 * std::abs(a.mixture_excess)))
                << config << " t " << t;
        }
    }
}
