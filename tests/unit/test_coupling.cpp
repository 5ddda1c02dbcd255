// The coupling's building blocks (FORMULATION.md §5, docs/coupling.md): the implicit
// drag against the analytic two-body solution, its stability for a tiny conductivity,
// the pair-by-pair cancellation of the exchange, Kozeny-Carman, the critical-state
// dilatancy, and the wall correction of the volume fraction.
#include "../test_support.hpp"

#include "core/coupling_terms.hpp"
#include "core/diagnostics.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mixsph;

namespace {
/// One water and one soil particle at the same point, free of walls: gravity moves
/// both alike and the water's pressure is zero (intrinsic density rho0), so only the
/// drag changes their relative velocity.
std::unique_ptr<Simulation> two_body(double k, double dt, double w0, double soil_load = 0) {
    SimulationParams p;
    p.kind = CaseKind::ColumnCollapse;
    p.coupling.conductivity = k;
    p.coupling.phi_reinit_every = 0; // keep phi as built
    p.numerics.dt = dt;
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
    s.integrator.dt = dt;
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
} // namespace

TEST(Drag, TwoBodiesRelaxAsTheAnalyticSolution) {
    // k = 5e-3 m/s: lambda dt << 1, the drag is resolved by the step
    for (double k : {5e-3, 5e-6}) {
        // a tiny relative speed, so the pair stays at r = 0 (W(r) would change as (r/h)^2)
        const double dt = 2.5e-6, w0 = 1e-6;
        auto sim = two_body(k, dt, w0);
        const double lambda = pair_stiffness(*sim);
        const auto& w = sim->state().water;
        const auto& s = sim->state().soil;
        const double m_a = w.mass[0], m_i = s.mass[0];
        const double p0 = m_a * w.vx[0] + m_i * s.vx[0];
        const int steps = 40;
        for (int n = 1; n <= steps; ++n) {
            ASSERT_TRUE(sim->step().ok());
            const double rel = w.vx[0] - s.vx[0];
            const double exact = w0 * std::exp(-lambda * n * dt);
            // exact integration of the linear relaxation: only round-off separates them
            ASSERT_NEAR(rel, exact, 1e-12 * w0 + 1e-9 * exact) << "k " << k << " step " << n;
            // the exchange is equal and opposite: horizontal momentum is conserved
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
    // slip in the k = 5e-7 m/s consolidation run, docs/coupling.md).
    for (double k : {5e-3, 5e-6, 5e-8}) {
        const double dt = 2.5e-6, A = 1.0;
        auto sim = two_body(k, dt, 0.0, -A);
        const double lambda = pair_stiffness(*sim);
        const auto& w = sim->state().water;
        const auto& s = sim->state().soil;
        for (int n = 1; n <= 40; ++n) {
            ASSERT_TRUE(sim->step().ok());
            const double rel = w.vy[0] - s.vy[0];
            const double exact = A / lambda * -std::expm1(-lambda * n * dt);
            // exact for a force constant over the step: only round-off separates them
            ASSERT_NEAR(rel, exact, 1e-9 * exact) << "k " << k << " step " << n;
        }
        if (k == 5e-8) {
            EXPECT_GT(lambda * dt, 50.0); // far stiffer than the step
        }
    }
}

TEST(Drag, TinyConductivityStaysStableInAMixture) {
    // k = 5e-6 m/s at the paper's dt: the relaxation time (~1e-6 s) is below dt. The
    // submerged layer must stay at rest (no growth of any velocity).
    const auto cc = test::shipped_config("soil_layer_submerged.yaml",
                                         {"coupling.conductivity=5e-6", "numerics.dt=2.5e-6"});
    auto sim = test::make_simulation(cc.sim);
    for (int n = 0; n < 2000; ++n)
        ASSERT_TRUE(sim->step().ok()) << "step " << n;
    EXPECT_LT(water_diagnostics(sim->state().water).max_speed, 5e-3);
    EXPECT_LT(soil_diagnostics(sim->state().soil).max_speed, 5e-3);
}

TEST(Drag, ExchangeCancelsPairByPair) {
    // A random cloud of water and soil: the impulses both phases receive, summed over
    // all particles, cancel to round-off (the evaluator is the same from either side).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(0.0, 0.01), vel(-0.1, 0.1), frac(0.3, 0.6);
    const WendlandQuintic2D kernel(0.001875);
    const int nw = 60, ns = 50;
    std::vector<double> wx(nw), wy(nw), wvx(nw), wvy(nw), ww(nw), wl(nw), we(nw), wm(nw);
    std::vector<double> sx(ns), sy(ns), svx(ns), svy(ns), sw(ns), sl(ns), se(ns), sm(ns);
    std::vector<double> wax(nw), way(nw), sax(ns), say(ns); // the other forces' accelerations
    std::uniform_real_distribution<double> acc(-20.0, 20.0);
    const double shift = 0.6e-6;
    const double tau = 1.25e-6;
    for (int a = 0; a < nw; ++a) {
        wx[a] = pos(rng), wy[a] = pos(rng), wvx[a] = vel(rng), wvy[a] = vel(rng);
        const double phi = frac(rng);
        wm[a] = 1000 * phi * 1.5625e-6;
        ww[a] = drag_coefficient(phi, 1000, 9.81, 5e-5) * 1.5625e-6;
        wl[a] = 1e5 * frac(rng);
        we[a] = std::exp(-wl[a] * tau);
        wax[a] = acc(rng), way[a] = acc(rng);
    }
    for (int i = 0; i < ns; ++i) {
        sx[i] = pos(rng), sy[i] = pos(rng), svx[i] = vel(rng), svy[i] = vel(rng);
        sm[i] = 2650 * 0.55 * 1.5625e-6;
        sw[i] = 1.5625e-6;
        sl[i] = 1e5 * frac(rng);
        se[i] = std::exp(-sl[i] * tau);
        sax[i] = acc(rng), say[i] = acc(rng);
    }
    const DragPhaseView water{wx.data(),  wy.data(),  ww.data(),  wl.data(), we.data(),
                              wvx.data(), wvy.data(), wax.data(), way.data()};
    const DragPhaseView soil{sx.data(),  sy.data(),  sw.data(),  sl.data(), se.data(),
                             svx.data(), svy.data(), sax.data(), say.data()};
    double px = 0, py = 0, scale = 0;
    for (int a = 0; a < nw; ++a)
        for (int i = 0; i < ns; ++i) {
            double on_water[2][kLanes] = {}, on_soil[2][kLanes] = {};
            DragImpulseEval{kernel, soil, DragParticle::of(water, a), tau, shift}.pair(i, true,
                                                                                       on_water, 0);
            DragImpulseEval{kernel, water, DragParticle::of(soil, i), tau, shift}.pair(a, true,
                                                                                       on_soil, 0);
            px -= on_water[0][0] + on_soil[0][0], py -= on_water[1][0] + on_soil[1][0];
            scale += std::abs(on_water[0][0]);
        }
    ASSERT_GT(scale, 0.0);
    EXPECT_LE(std::abs(px), 1e-14 * scale);
    EXPECT_LE(std::abs(py), 1e-14 * scale);
}

TEST(Coupling, KozenyCarmanMatchesTheFormulationsCheck) {
    // d = 225e-6 m, phi_s = 0.6, mu = 0.012 Pa s gives k = 4.9e-5 m/s (FORMULATION.md §5)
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
