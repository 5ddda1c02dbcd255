// The coupling's building blocks (docs/formulation.md, "Coupling"; docs/coupling.md): the implicit
// drag against the analytic two-body solution, its stability for a tiny conductivity,
// the drag's pair list against a brute-force search, Kozeny-Carman, the critical-state
// dilatancy, the wall correction of the volume fraction, and the pair arrays in float.
#include "../test_support.hpp"

#include "core/coupling/coupling_terms.hpp"
#include "core/coupling/soil_water_pairs.hpp"
#include "core/diagnostics.hpp"
#include "core/soil/drucker_prager.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <omp.h>
#include <random>
#include <string>
#include <tuple>

using namespace mixsph;

namespace {
/// One water and one soil particle at the same point, free of walls: gravity moves
/// both alike and the water's pressure is zero (intrinsic density rho0), so only the
/// drag changes their relative velocity. `substeps` soil steps of dt in each water step.
std::unique_ptr<Simulation> two_body(double k, double dt, double w0, double soil_load,
                                     PairPrecision precision, int substeps) {
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    p.coupling.conductivity = k;
    p.coupling.pair_precision = precision;
    p.coupling.volume_fraction_reinit_every = 0; // keep phi as built
    p.numerics.dt = dt;
    p.numerics.substeps = substeps;
    const double dx = p.resolution.dx;
    SimulationState s;
    s.walls.resize(0);
    s.water.resize(1);
    s.soil.resize(1);
    auto& w = s.water;
    w.x[0] = w.y[0] = 0.05;
    w.phi[0] = 0.45;
    w.rho[0] = w.phi[0] * p.water.density;
    w.mass[0] = w.rho[0] * dx * dx;
    w.vx[0] = w0;
    w.vy[0] = w.ax[0] = w.ay[0] = w.drho[0] = w.dphi[0] = 0;
    w.id[0] = 0;
    auto& g = s.soil;
    g.x[0] = g.y[0] = 0.05;
    g.rho[0] = 0.55 * p.soil.density;
    g.mass[0] = g.rho[0] * dx * dx;
    g.vx[0] = g.vy[0] = 0;
    g.load_ay[0] = soil_load; // an external force on the soil alone, per unit mass
    g.id[0] = 0;
    auto sim = std::make_unique<Simulation>(p, s, CellGrid(0, 0, 0.1, 0.1, p.h()));
    sim->prepare();
    return sim;
}

double pair_stiffness(const Simulation& sim) {
    const auto& w = sim.state().water;
    const auto& s = sim.state().soil;
    const auto& p = sim.params();
    const double C =
        drag_coefficient(w.phi[0], p.water.density, p.numerics.gravity, p.coupling.conductivity);
    const double K = C * (w.mass[0] / w.rho[0]) * (s.mass[0] / s.rho[0]) * sim.kernel().value(0.0);
    return K * (1.0 / w.mass[0] + 1.0 / s.mass[0]);
}

/// What separates a step of the two bodies from the exact solution after n steps, per
/// unit of the solution: round-off in double; in single (coupling.pair_precision) each
/// step's two stored factors are rounded to float, 2^-24 of themselves, and the lead
/// enters as lead - tau, which for a stiff pair is -1/lambda: its rounding weighs
/// lambda dt times more. The errors of n steps add at most.
double two_body_tolerance(PairPrecision precision, double lambda_dt, int n) {
    return precision == PairPrecision::Double ? 1e-9 : n * std::ldexp(2.0 + lambda_dt, -24);
}
} // namespace

// Each with the soil sub-stepped too (4 soil steps in a water step): the drag, Strang-split
// at the water's step, relaxes the pair exactly over the water's step; the soil's own
// steps between its halves only kick the soil.
TEST(Drag, TwoBodiesRelaxAsTheAnalyticSolution) {
    // k = 5e-3 m/s: lambda dt << 1, the drag is resolved by the step
    for (const int substeps : {1, 4})
        for (const PairPrecision precision : {PairPrecision::Double, PairPrecision::Single})
            for (double k : {5e-3, 5e-6}) {
                // a tiny relative speed, so the pair stays at r = 0 (W(r) would change as
                // (r/h)^2)
                const double dt = 2.5e-6, w0 = 1e-6, step = substeps * dt;
                auto sim = two_body(k, dt, w0, 0.0, precision, substeps);
                const double lambda = pair_stiffness(*sim);
                const auto& w = sim->state().water;
                const auto& s = sim->state().soil;
                const double m_a = w.mass[0], m_i = s.mass[0];
                const double p0 = m_a * w.vx[0] + m_i * s.vx[0];
                const int steps = 40;
                for (int n = 1; n <= steps; ++n) {
                    ASSERT_TRUE(sim->step().ok());
                    const double rel = w.vx[0] - s.vx[0];
                    const double exact = w0 * std::exp(-lambda * n * step);
                    // exact integration of the linear relaxation: only rounding separates
                    // them
                    ASSERT_NEAR(rel, exact,
                                1e-12 * w0 +
                                    two_body_tolerance(precision, lambda * step, n) * exact)
                        << "k " << k << " substeps " << substeps << " step " << n;
                    // the exchange is equal and opposite in either precision (the impulses
                    // stay double): horizontal momentum is conserved
                    ASSERT_NEAR(m_a * w.vx[0] + m_i * s.vx[0], p0, 1e-14 * std::abs(p0));
                }
                if (k == 5e-6) {
                    EXPECT_GT(lambda * dt, 0.5); // stiff: an explicit drag would diverge
                }
            }
}

TEST(Drag, ForcedPairSlipsAtItsTerminalVelocity) {
    // A force A on the soil alone: the relative velocity w obeys dw/dt = A - lambda w,
    // whose solution w = (A / lambda)(1 - exp(-lambda t)) the step must follow for any
    // stiffness. A drag split from the kicks without the forcing lead ends each step
    // near 0 for a stiff pair and drifts at A dt / 2 whatever k is (60 times the Darcy
    // slip in the k = 5e-7 m/s consolidation run, docs/coupling.md). Single-rate: in a
    // multi-rate step the water's own kicks sit at the water step's ends, and its slip
    // there is off the terminal one by them (the seepage tests hold the mean slip).
    for (const int substeps : {1})
        for (const PairPrecision precision : {PairPrecision::Double, PairPrecision::Single})
            for (double k : {5e-3, 5e-6, 5e-8}) {
                const double dt = 2.5e-6, A = 1.0, step = substeps * dt;
                auto sim = two_body(k, dt, 0.0, -A, precision, substeps);
                const double lambda = pair_stiffness(*sim);
                const auto& w = sim->state().water;
                const auto& s = sim->state().soil;
                for (int n = 1; n <= 40; ++n) {
                    ASSERT_TRUE(sim->step().ok());
                    const double rel = w.vy[0] - s.vy[0];
                    const double exact = A / lambda * -std::expm1(-lambda * n * step);
                    // exact for a force constant over the step: only rounding separates
                    // them
                    ASSERT_NEAR(rel, exact, two_body_tolerance(precision, lambda * step, n) * exact)
                        << "k " << k << " substeps " << substeps << " step " << n;
                }
                if (k == 5e-8) {
                    EXPECT_GT(lambda * dt, 50.0); // far stiffer than the step
                }
            }
}

TEST(Drag, TinyConductivityStaysStableInAMixture) {
    // k = 5e-6 m/s at the paper's dt: the relaxation time (~1e-6 s) is below dt. The
    // submerged layer must stay at rest (no growth of any velocity), single-rate and
    // with the soil sub-stepped in water steps as long as the water's limits allow
    // (40 soil steps, the drag then implicit over 1e-4 s), for the same 5 ms.
    for (const char* substeps : {"1", "auto"}) {
        const auto cc = test::shipped_config("soil_layer_submerged.yaml",
                                             {"coupling.conductivity=5e-6", "numerics.dt=2.5e-6",
                                              std::string("numerics.substeps=") + substeps});
        auto sim = test::make_simulation(cc.sim);
        const int steps = 2000 / cc.sim.numerics.substeps;
        for (int n = 0; n < steps; ++n)
            ASSERT_TRUE(sim->step().ok()) << "substeps " << substeps << ", step " << n;
        EXPECT_LT(water_diagnostics(sim->state().water).max_speed, 5e-3) << substeps;
        EXPECT_LT(soil_diagnostics(sim->state().soil).max_speed, 5e-3) << substeps;
    }
}

namespace {
struct Cloud {
    std::vector<double> x, y;
};
/// n points in [0, length) x [0, height), in the order the cell sort gives them.
Cloud sorted_cloud(const CellGrid& grid, std::size_t n, double length, double height, unsigned seed,
                   CellTable& table) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, length), uy(0.0, height);
    Cloud raw, sorted;
    for (std::size_t i = 0; i < n; ++i)
        raw.x.push_back(ux(rng)), raw.y.push_back(uy(rng));
    std::vector<int> order;
    sort_by_cell(grid, raw.x.data(), raw.y.data(), n, table, order);
    for (const int i : order)
        sorted.x.push_back(raw.x[static_cast<std::size_t>(i)]),
            sorted.y.push_back(raw.y[static_cast<std::size_t>(i)]);
    return sorted;
}
} // namespace

TEST(Drag, PairListHoldsExactlyThePairsInsideTheSupport) {
    // The drag's pair list (core/coupling/soil_water_pairs.hpp) against a brute-force search,
    // bounded and periodic (minimum image), built on 1 and 2 threads: every soil-water pair with
    // inside the support once, with its W, in both views, and the same list on any
    // thread count.
    const WendlandQuintic2D kernel(0.002);
    for (const bool periodic : {false, true}) {
        const double length = 0.03, height = 0.02;
        const CellGrid grid =
            periodic ? CellGrid::periodic_in_x(length, 0.0, height, kernel.support / kReach)
                     : CellGrid(0.0, 0.0, length, height, kernel.support / kReach);
        CellTable water_cells, soil_cells;
        const Cloud w = sorted_cloud(grid, 900, length, height, 3, water_cells);
        // the soil in the middle third only: most water has no pair
        const Cloud s = sorted_cloud(grid, 200, length, height / 3, 4, soil_cells);
        const long nw = static_cast<long>(w.x.size()), ns = static_cast<long>(s.x.size());
        SoilWaterPairs one, two;
        omp_set_num_threads(1);
        one.build(kernel, grid, s.x.data(), s.y.data(), soil_cells.keys.data(), ns, w.x.data(),
                  w.y.data(), nw, water_cells);
        omp_set_num_threads(2);
        two.build(kernel, grid, s.x.data(), s.y.data(), soil_cells.keys.data(), ns, w.x.data(),
                  w.y.data(), nw, water_cells);
        omp_set_num_threads(1);
        ASSERT_EQ(one.water, two.water);
        ASSERT_EQ(one.soil, two.soil);
        ASSERT_EQ(one.by_water, two.by_water);
        const SoilWaterGeometry<double>& g = one.geometry<double>();
        const SoilWaterGeometry<double>& g2 = two.geometry<double>();
        ASSERT_TRUE(std::equal(g.W.begin(), g.W.end(), g2.W.begin(), g2.W.end()));
        std::map<std::pair<int, int>, double> expected;
        for (long i = 0; i < ns; ++i)
            for (long a = 0; a < nw; ++a) {
                double rx = s.x[i] - w.x[a];
                if (periodic) rx -= length * std::round(rx / length);
                const double ry = s.y[i] - w.y[a];
                if (rx * rx + ry * ry < kernel.support2)
                    expected[{static_cast<int>(i), static_cast<int>(a)}] =
                        kernel.value(std::hypot(rx, ry));
            }
        ASSERT_GT(expected.size(), 1000u);
        ASSERT_EQ(one.size(), expected.size()) << "periodic " << periodic;
        for (long i = 0; i < ns; ++i)
            for (int p = one.soil_begin[i]; p < one.soil_begin[i + 1]; ++p) {
                ASSERT_EQ(one.soil[p], i);
                const auto it = expected.find({static_cast<int>(i), one.water[p]});
                ASSERT_NE(it, expected.end()) << "periodic " << periodic << ", pair " << p;
                // the loops' W (t^3 t) against value()'s (t^2 t^2): round-off apart
                EXPECT_NEAR(g.W[p], it->second, 1e-12 * kernel.alpha_d);
                // the separation soil minus water, across the edge when periodic, and F
                double rx = s.x[i] - w.x[one.water[p]];
                if (periodic) rx -= length * std::round(rx / length);
                const double ry = s.y[i] - w.y[one.water[p]];
                EXPECT_NEAR(g.rx[p], rx, 1e-15);
                EXPECT_NEAR(g.ry[p], ry, 1e-15);
                EXPECT_NEAR(g.F[p], kernel.gradient_over_r(std::hypot(rx, ry)),
                            1e-12 * std::abs(kernel.gradient_over_r(0.0)));
            }
        // the water-major view: every pair once, grouped by water, soil ascending
        std::vector<int> seen(one.size(), 0);
        std::vector<int> contact;
        for (long a = 0; a < nw; ++a) {
            if (one.water_begin[a + 1] > one.water_begin[a]) contact.push_back(static_cast<int>(a));
            for (int q = one.water_begin[a]; q < one.water_begin[a + 1]; ++q) {
                const int p = one.by_water[q];
                ++seen[p];
                ASSERT_EQ(one.water[p], a);
                if (q > one.water_begin[a]) {
                    ASSERT_LT(one.soil[one.by_water[q - 1]], one.soil[p]);
                }
            }
        }
        EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
        EXPECT_EQ(one.contact, contact);
        EXPECT_LT(contact.size(), static_cast<std::size_t>(nw) * 2 / 3);
        // coupling.pair_precision: single lists the same pairs, its geometry the double
        // one rounded once to float (computed in double, then stored)
        SoilWaterPairs single;
        single.build(kernel, grid, s.x.data(), s.y.data(), soil_cells.keys.data(), ns, w.x.data(),
                     w.y.data(), nw, water_cells, {}, PairPrecision::Single);
        ASSERT_EQ(single.water, one.water);
        ASSERT_EQ(single.by_water, one.by_water);
        const SoilWaterGeometry<float>& f = single.geometry<float>();
        ASSERT_EQ(f.W.size(), one.size());
        EXPECT_TRUE(single.geometry<double>().W.empty()); // only the precision in use
        for (std::size_t p = 0; p < one.size(); ++p) {
            ASSERT_EQ(f.W[p], static_cast<float>(g.W[p]));
            ASSERT_EQ(f.F[p], static_cast<float>(g.F[p]));
            ASSERT_EQ(f.rx[p], static_cast<float>(g.rx[p]));
            ASSERT_EQ(f.ry[p], static_cast<float>(g.ry[p]));
        }
    }
}

TEST(Coupling, KozenyCarmanMatchesTheFormulationsCheck) {
    // d = 225e-6 m, phi_s = 0.6, mu = 0.012 Pa s gives k = 4.9e-5 m/s (docs/formulation.md,
    // "Hydraulic conductivity")
    const double d = 225e-6, mu = 0.012, rho = 1000, g = 9.81;
    Conductivity k{true, 0.0, d * d * rho * g / (150.0 * mu)};
    EXPECT_NEAR(k(0.4), 4.9e-5, 0.05e-5);
    EXPECT_GT(k(0.45), k(0.4)); // looser packing, more permeable
}

TEST(Coupling, CriticalStateDilatancy) {
    // tan psi = K3 (phi_s - phi_eq): dense packings dilate, loose ones contract
    EXPECT_DOUBLE_EQ(critical_state_flow_coefficient(0.60, 4.09, 0.60), 0.0);
    const double b = critical_state_flow_coefficient(0.55, 4.09, 0.60);
    EXPECT_NEAR(b, 3.0 * std::sin(std::atan(4.09 * -0.05)), 1e-15);
    EXPECT_LT(b, 0.0);
    EXPECT_GT(critical_state_flow_coefficient(0.62, 4.09, 0.60), 0.0);
}

TEST(Coupling, WallCorrectedVolumeFractionHasNoRiseAtTheFloor) {
    // A soil layer on the floor: the water's phi_f at the lowest row must equal the
    // interior value. Without the correction the truncated soil sum there reads
    // about a quarter less soil: phi_f rises from 0.40 to 0.55 (measured).
    const auto cc = test::shipped_config("soil_layer_submerged.yaml");
    auto sim = test::make_simulation(cc.sim);
    const auto& w = sim->state().water;
    const double dx = cc.sim.resolution.dx, L = cc.sim.tank.length, m = 2 * cc.sim.h();
    double floor_sum = 0, mid_sum = 0;
    int nf = 0, nm = 0;
    for (std::size_t a = 0; a < w.n; ++a) {
        if (w.x[a] < m || w.x[a] > L - m) continue;
        if (w.y[a] < dx) floor_sum += w.phi[a], ++nf;
        if (std::abs(w.y[a] - 0.5 * cc.sim.column.height) < 0.6 * dx) mid_sum += w.phi[a], ++nm;
    }
    ASSERT_GT(nf, 0);
    ASSERT_GT(nm, 0);
    const double phi_floor = floor_sum / nf, phi_mid = mid_sum / nm;
    EXPECT_NEAR(phi_mid, 1.0 - cc.sim.soil.volume_fraction, 0.01);
    EXPECT_NEAR(phi_floor, phi_mid, 2e-3);
}

namespace {
/// phi_f after the summation (the paper's Eq. (19)) at a water particle in the middle of a uniform
/// soil lattice (24 x 24, no walls) when the water's lattice sits `offset` spacings above the
/// soil's.
double interior_phi(VolumeFractionForm form, double offset) {
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    p.coupling.volume_fraction_form = form;
    const double dx = p.resolution.dx;
    const int n = 24;
    SimulationState s;
    s.walls.resize(0);
    s.soil.resize(n * n);
    s.water.resize(n * n);
    for (int k = 0; k < n * n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        auto& g = s.soil;
        g.x[i] = (k % n + 0.5) * dx, g.y[i] = (k / n + 0.5) * dx;
        g.rho[i] = p.soil.volume_fraction * p.soil.density;
        g.mass[i] = g.rho[i] * dx * dx;
        g.id[i] = k;
        auto& w = s.water;
        w.x[i] = g.x[i], w.y[i] = g.y[i] + offset * dx;
        w.id[i] = k;
    }
    const double L = n * dx;
    auto sim = std::make_unique<Simulation>(p, s, CellGrid(0, 0, L, L + dx, p.h()));
    sim->prepare();
    const auto& w = sim->state().water;
    for (std::size_t a = 0; a < w.n; ++a)
        if (std::abs(w.x[a] - 12.5 * dx) < 1e-9 && std::abs(w.y[a] - (12.5 + offset) * dx) < 1e-9)
            return w.phi[a];
    ADD_FAILURE() << "no water particle at the centre";
    return 0;
}
} // namespace

// The normalised summation (coupling.volume_fraction_form: normalised) reads a uniform soil's
// own phi_s wherever the water sits against the soil's lattice; the plain summation reads
// the kernel's lattice sum, which at h = 1.5 dx moves by 0.5% of phi_s between an offset
// of 0 and half a spacing (docs/coupling.md: the water sliding past the soil in a
// consolidating column made that a drainage).
TEST(Coupling, NormalisedVolumeFractionIsFreeOfTheLatticeOffset) {
    const double phi_f = 1.0 - SimulationParams{}.soil.volume_fraction;
    double lo = 1, hi = 0;
    for (double offset : {0.0, 0.2, 0.5}) {
        const double plain = interior_phi(VolumeFractionForm::Summation, offset);
        lo = std::min(lo, plain), hi = std::max(hi, plain);
        // exact up to round-off: numerator and divisor are the same lattice sum
        EXPECT_NEAR(interior_phi(VolumeFractionForm::Normalised, offset), phi_f, 1e-12)
            << "offset " << offset;
    }
    std::printf("summation: phi_f from %.5f to %.5f over the offsets\n", lo, hi);
    EXPECT_GT(hi - lo, 1e-3); // the error the normalised form removes is there to remove
}

TEST(Surcharge, RampRisesSmoothlyFromZeroToTheFullLoad) {
    // (1 - cos(pi t / t_r)) / 2: zero load and zero loading rate at t = 0 (no pressure
    // wave from a jump), half the load at t_r / 2, all of it from t_r on.
    SoilParams sp;
    sp.surcharge_ramp = 0.01;
    EXPECT_DOUBLE_EQ(sp.surcharge_factor(0.0), 0.0);
    EXPECT_NEAR(sp.surcharge_factor(0.005), 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(sp.surcharge_factor(0.01), 1.0);
    EXPECT_DOUBLE_EQ(sp.surcharge_factor(0.5), 1.0);
    // the rate starts from zero: (pi t / t_r)^2 / 4 to leading order
    const double t = 1e-5, lead = 0.25 * std::pow(M_PI * t / 0.01, 2);
    EXPECT_NEAR(sp.surcharge_factor(t), lead, 1e-3 * lead);
    sp.surcharge_ramp = 0.0; // no ramp: the whole load from the first step
    EXPECT_DOUBLE_EQ(sp.surcharge_factor(0.0), 1.0);
}

// The soil-water pair arrays in float (coupling.pair_precision: single, the default;
// docs/performance.md, "Precision") against double, with every other pass in double, on
// the shipped loose column at dx = 2.5 mm with a random velocity field of 0.05 m/s in
// both phases, so that the drag, Eq. (20) and the pore-pressure gradient all act; for the
// paper's k and for a drag 10^4 times stiffer than the step. What float changes is each
// pair's stored factors, by 2^-24 of themselves; the sums and the impulses stay double.
// Asserted for every particle: the soil's acceleration (the pore-pressure gradient)
// within 1e-4 g, three hundred times below the 3% of the weight a layer at rest is
// allowed; d(phi)/dt within 1e-5 of phi_s0 v / h, the size of its terms; the velocities
// after a step (the drag) within 1e-6 v: each pair's impulse carries two roundings,
// 2^-23 of it, and a particle's impulses sum to at most its relative velocity, 2 sqrt(2) v.
TEST(Coupling, SinglePrecisionPairsAgreeWithDouble) {
    const double v = 0.05;
    for (const char* k : {"0.005", "5e-8"}) {
        const auto run = [&](const char* precision) {
            auto cc = test::shipped_config(
                "submerged_loose.yaml",
                {"resolution.dx=0.0025", std::string("coupling.conductivity=") + k,
                 "water.pair_precision=double", "soil.pair_precision=double",
                 std::string("coupling.pair_precision=") + precision});
            SimulationState s = build_case(cc.sim);
            unsigned seed = 2024;
            const auto random = [&] {
                seed = seed * 1103515245u + 12345u;
                return static_cast<double>(seed >> 8 & 0xffff) / 65535.0 - 0.5;
            };
            for (std::size_t i = 0; i < s.soil.n; ++i)
                s.soil.vx[i] = 2 * v * random(), s.soil.vy[i] = 2 * v * random();
            for (std::size_t a = 0; a < s.water.n; ++a)
                s.water.vx[a] = 2 * v * random(), s.water.vy[a] = 2 * v * random();
            auto sim = std::make_unique<Simulation>(cc.sim, std::move(s), domain_grid(cc.sim));
            sim->prepare();
            SimulationState rates = sim->state(); // the rates at the start
            EXPECT_TRUE(sim->step().ok());
            return std::make_tuple(std::move(rates), std::move(sim), cc.sim);
        };
        const auto [rd, d, p] = run("double");
        const auto [rf, f, pf] = run("single");
        ASSERT_EQ(rd.soil.n, rf.soil.n);
        ASSERT_GT(rd.soil.n, 400u);
        const double g = p.numerics.gravity;
        const double dphi_scale = p.soil.volume_fraction * v / p.h();
        double worst_a = 0, worst_dphi = 0, largest_dphi = 0, worst_v = 0;
        for (std::size_t i = 0; i < rd.soil.n; ++i)
            worst_a = std::max({worst_a, std::abs(rd.soil.ax[i] - rf.soil.ax[i]),
                                std::abs(rd.soil.ay[i] - rf.soil.ay[i])});
        for (std::size_t a = 0; a < rd.water.n; ++a) {
            worst_dphi = std::max(worst_dphi, std::abs(rd.water.dphi[a] - rf.water.dphi[a]));
            largest_dphi = std::max(largest_dphi, std::abs(rd.water.dphi[a]));
        }
        const SimulationState& sd = d->state();
        const SimulationState& sf = f->state();
        for (std::size_t i = 0; i < sd.soil.n; ++i)
            worst_v = std::max({worst_v, std::abs(sd.soil.vx[i] - sf.soil.vx[i]),
                                std::abs(sd.soil.vy[i] - sf.soil.vy[i])});
        for (std::size_t a = 0; a < sd.water.n; ++a)
            worst_v = std::max({worst_v, std::abs(sd.water.vx[a] - sf.water.vx[a]),
                                std::abs(sd.water.vy[a] - sf.water.vy[a])});
        std::printf("k %s: largest difference: soil acceleration %.3g g, d(phi)/dt %.3g of "
                    "phi_s0 v / h (largest rate %.3g of it), velocity after a step %.3g v\n",
                    k, worst_a / g, worst_dphi / dphi_scale, largest_dphi / dphi_scale,
                    worst_v / v);
        EXPECT_GT(largest_dphi, 0.1 * dphi_scale); // the field does move the soil's fraction
        EXPECT_LT(worst_a, 1e-4 * g);
        EXPECT_LT(worst_dphi, 1e-5 * dphi_scale);
        EXPECT_LT(worst_v, 1e-6 * v);
    }
}
