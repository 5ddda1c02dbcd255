// Bit-identical results for 1 and 2 OpenMP threads, and 3 for the coupled step
// (docs/formulation.md, "Determinism"): every array of the field registry is compared byte for
// byte.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <omp.h>
#include <string>
#include <vector>

using namespace mixsph;

namespace {
SimulationState run_steps(int threads, int steps) {
    const auto cc = test::shipped_config("dam_break.yaml", {"resolution.dx=0.0028575"});
    omp_set_num_threads(threads);
    auto sim = test::make_simulation(cc.sim);
    for (int s = 0; s < steps; ++s)
        EXPECT_TRUE(sim->step().ok());
    omp_set_num_threads(omp_get_num_procs());
    return sim->state();
}
} // namespace

namespace {
SoilParticles dry_collapse_steps(int threads, int steps,
                                 const std::vector<std::string>& sets = {}) {
    std::vector<std::string> all = {"resolution.dx=0.003", "numerics.dt=5e-6"};
    all.insert(all.end(), sets.begin(), sets.end());
    const auto cc = test::shipped_config("dry_column.yaml", all);
    omp_set_num_threads(threads);
    auto sim = test::make_simulation(cc.sim);
    for (int s = 0; s < steps; ++s)
        EXPECT_TRUE(sim->step().ok());
    omp_set_num_threads(omp_get_num_procs());
    return sim->state().soil;
}

/// Every soil field byte for byte, and the collapse moving and yielding, so that the
/// comparison is not of two untouched states and the plastic branch is covered too.
void expect_same_collapse(SoilParticles a, SoilParticles b) {
    ASSERT_EQ(a.n, b.n);
    auto ra = a.registry(), rb = b.registry();
    for (std::size_t f = 0; f < ra.real.size(); ++f)
        for (std::size_t c = 0; c < ra.real[f].columns.size(); ++c)
            EXPECT_EQ(0, std::memcmp(ra.real[f].columns[c]->data(), rb.real[f].columns[c]->data(),
                                     a.n * sizeof(double)))
                << "soil field " << ra.real[f].name << " component " << c;
    double vmax = 0, epmax = 0;
    for (std::size_t i = 0; i < a.n; ++i) {
        vmax = std::max(vmax, std::abs(a.vx[i]));
        epmax = std::max(epmax, a.eps_p[i]);
    }
    EXPECT_GT(vmax, 0.01);
    EXPECT_GT(epmax, 0.0);
}
} // namespace

TEST(Determinism, SoilOnOneAndTwoThreadsIsBitIdentical) {
    expect_same_collapse(dry_collapse_steps(1, 400), dry_collapse_steps(2, 400));
}

// the Coulomb floor's friction is each particle's own, from its own sums: no thread order
TEST(Determinism, SoilOnAnInclinedCoulombFloorOnOneAndTwoThreadsIsBitIdentical) {
    const std::vector<std::string> floor = {"soil.floor_friction_angle_deg=15",
                                            "tank.incline_deg=10"};
    expect_same_collapse(dry_collapse_steps(1, 400, floor), dry_collapse_steps(2, 400, floor));
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalState) {
    SimulationState a = run_steps(1, 300);
    SimulationState b = run_steps(2, 300);
    ASSERT_EQ(a.water.n, b.water.n);
    auto ra = a.water.registry(), rb = b.water.registry();
    for (std::size_t f = 0; f < ra.real.size(); ++f)
        for (std::size_t c = 0; c < ra.real[f].columns.size(); ++c)
            EXPECT_EQ(0, std::memcmp(ra.real[f].columns[c]->data(), rb.real[f].columns[c]->data(),
                                     a.water.n * sizeof(double)))
                << "field " << ra.real[f].name << " component " << c;
    EXPECT_EQ(0,
              std::memcmp(a.water.id.data(), b.water.id.data(), a.water.n * sizeof(std::int64_t)));
    EXPECT_EQ(a.integrator.time, b.integrator.time);
    // and the flow actually moved, so the comparison is not of two untouched states
    double vmax = 0;
    for (std::size_t i = 0; i < a.water.n; ++i)
        vmax = std::max(vmax, std::abs(a.water.vx[i]));
    EXPECT_GT(vmax, 0.1);
}

namespace {
/// The two-fluid step: volume fraction, pore pressure, implicit drag, the Eq. (19)
/// re-initialisation schedule; `steps` steps with `sets` on 1, 2 and 3 threads, every
/// array of the registries compared byte for byte.
void expect_coupled_steps_bit_identical(const std::vector<std::string>& sets, int steps) {
    const auto run = [&](int threads) {
        std::vector<std::string> all = {"resolution.dx=0.005", "numerics.dt=1e-5"};
        all.insert(all.end(), sets.begin(), sets.end());
        const auto cc = test::shipped_config("submerged_loose.yaml", all);
        omp_set_num_threads(threads);
        auto sim = test::make_simulation(cc.sim);
        for (int s = 0; s < steps; ++s)
            EXPECT_TRUE(sim->step().ok());
        omp_set_num_threads(omp_get_num_procs());
        return sim->state();
    };
    // 3 threads on 2 cores: other range boundaries (core/sph/thread_split.hpp), moved by
    // other timings
    SimulationState a = run(1), b = run(2), c = run(3);
    for (auto [pa, pb] : {std::pair{a.water.registry(), b.water.registry()},
                          std::pair{a.soil.registry(), b.soil.registry()},
                          std::pair{a.water.registry(), c.water.registry()},
                          std::pair{a.soil.registry(), c.soil.registry()}}) {
        const std::size_t n = pa.index.front().column->size() - kLanes;
        for (std::size_t f = 0; f < pa.real.size(); ++f)
            for (std::size_t c = 0; c < pa.real[f].columns.size(); ++c)
                EXPECT_EQ(0, std::memcmp(pa.real[f].columns[c]->data(),
                                         pb.real[f].columns[c]->data(), n * sizeof(double)))
                    << pa.real[f].name << " component " << c;
    }
    double vmax = 0;
    for (std::size_t i = 0; i < a.soil.n; ++i)
        vmax = std::max(vmax, std::abs(a.soil.vx[i]));
    EXPECT_GT(vmax, 1e-3); // the column has started to move
}
} // namespace

TEST(Determinism, CoupledStepOnOneTwoAndThreeThreadsIsBitIdentical) {
    expect_coupled_steps_bit_identical({}, 300);
}

// multi-rate: 19 soil steps in each water step (the soil's sort, its held pore-pressure
// gradient, the drag at the water's step): 16 water steps, about the time of the 300 above
TEST(Determinism, MultiRateCoupledStepOnOneTwoAndThreeThreadsIsBitIdentical) {
    expect_coupled_steps_bit_identical({"numerics.substeps=19"}, 16);
}

// Across a periodic edge (tank.x_boundary: periodic): water driven along a periodic
// open channel wraps from x = L to 0 within the run, and the state is still
// bit-identical on 1 and 2 threads.
TEST(Determinism, PeriodicChannelOnOneAndTwoThreadsIsBitIdentical) {
    const auto steps = [](int threads) {
        const auto cc = test::shipped_config("hydrostatic_tank.yaml",
                                             {"tank.x_boundary=periodic", "tank.length=0.05",
                                              "tank.water_depth=0.03", "resolution.dx=0.0025",
                                              "numerics.dt=5e-5", "tank.hydraulic_gradient=0.5"});
        omp_set_num_threads(threads);
        auto sim = test::make_simulation(cc.sim);
        const WaterParticles start = sim->state().water;
        for (int s = 0; s < 800; ++s)
            EXPECT_TRUE(sim->step().ok());
        omp_set_num_threads(omp_get_num_procs());
        // particles that wrapped: their x fell by more than half the period
        std::vector<double> x0(start.n);
        for (std::size_t a = 0; a < start.n; ++a)
            x0[static_cast<std::size_t>(start.id[a])] = start.x[a];
        const auto& w = sim->state().water;
        std::size_t wrapped = 0;
        for (std::size_t a = 0; a < w.n; ++a)
            wrapped += w.x[a] < x0[static_cast<std::size_t>(w.id[a])] - 0.025;
        EXPECT_GT(wrapped, 10u) << "the flow must carry particles across the edge";
        return sim->state();
    };
    SimulationState a = steps(1), b = steps(2);
    auto pa = a.water.registry(), pb = b.water.registry();
    for (std::size_t f = 0; f < pa.real.size(); ++f)
        for (std::size_t c = 0; c < pa.real[f].columns.size(); ++c)
            EXPECT_EQ(0, std::memcmp(pa.real[f].columns[c]->data(), pb.real[f].columns[c]->data(),
                                     a.water.n * sizeof(double)))
                << pa.real[f].name << " component " << c;
}
