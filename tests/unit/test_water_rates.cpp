// Signs and balances of the water rate equations (docs/formulation.md, "Water").
#include "../test_support.hpp"
#include "core/sph/velocity_gradient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace mixsph;

namespace {
SimulationParams still_tank(double gravity) {
    SimulationParams p;
    p.kind = CaseKind::HydrostaticTank;
    p.tank = {0.05, 0.06, 0.04};
    p.resolution.dx = 0.0025;
    p.water.viscosity = 0;
    p.water.artificial_viscosity_alpha = 0;
    p.numerics.gravity = gravity;
    p.numerics.dt = 1e-5;
    return p;
}

std::size_t index_of(const WaterParticles& w, std::int64_t id) {
    for (std::size_t i = 0; i < w.n; ++i)
        if (w.id[i] == id) return i;
    return w.n;
}
} // namespace

TEST(DeltaTerm, ADenserParticleLosesDensityAndItsNeighboursGain) {
    const SimulationParams p = still_tank(0.0);
    SimulationState s = build_case(p);
    // the particle nearest the tank centre, 0.5% denser than the rest
    std::int64_t centre = 0;
    double best = 1e9;
    for (std::size_t i = 0; i < s.water.n; ++i) {
        const double d = std::hypot(s.water.x[i] - 0.025, s.water.y[i] - 0.02);
        if (d < best) best = d, centre = s.water.id[i];
    }
    s.water.rho[centre] *= 1.005;
    Simulation sim(p, std::move(s), domain_grid(p));
    sim.prepare();
    const auto& w = sim.state().water;
    const std::size_t c = index_of(w, centre);
    EXPECT_LT(w.drho[c], 0.0);
    double gained = 0;
    for (std::size_t i = 0; i < w.n; ++i)
        if (i != c && std::hypot(w.x[i] - w.x[c], w.y[i] - w.y[c]) < 1.5 * p.resolution.dx) {
            EXPECT_GT(w.drho[i], 0.0);
            gained += w.drho[i];
        }
    EXPECT_GT(gained, 0.0);
}

TEST(DeltaTerm, VanishesInTheHydrostaticState) {
    // Fourtakas et al. subtract the hydrostatic density difference: the term must not
    // drive flow in a still tank. Compare with the size it would have without the
    // subtraction, (rho_H(y) - rho_H(y + dx)) over the same sum: 1e-9 of that is rounding.
    const SimulationParams p = still_tank(9.81);
    auto sim = test::make_simulation(p);
    const auto& w = sim->state().water;
    const double c = p.water.sound_speed, h = p.h(), dx = p.resolution.dx;
    const double row_jump = p.water.density * 9.81 * dx / (c * c);
    const double scale = 2 * p.water.delta * h * c * row_jump / (dx * dx);
    double worst = 0;
    for (std::size_t i = 0; i < w.n; ++i)
        worst = std::max(worst, std::abs(w.drho[i]));
    EXPECT_LT(worst, 1e-9 * scale) << "scale " << scale;
}

namespace {
/// d(rho)/dt of a still, weightless tank whose intrinsic density departs from rho0 by
/// `departure(x, y)`, with the delta term in the given correction. No velocity: the
/// rate is the delta term alone.
SimulationParams weightless_tank() {
    SimulationParams p = still_tank(0.0);
    p.tank = {0.1, 0.1, 0.08};
    return p;
}

template <class Departure>
std::vector<double> delta_rate(DeltaCorrection correction, Departure departure) {
    SimulationParams p = weightless_tank();
    p.water.delta_correction = correction;
    SimulationState s = build_case(p);
    for (std::size_t i = 0; i < s.water.n; ++i)
        s.water.rho[i] = s.water.phi[i] * (p.water.density + departure(s.water.x[i], s.water.y[i]));
    Simulation sim(p, std::move(s), domain_grid(p));
    sim.prepare();
    const auto& w = sim.state().water;
    std::vector<double> rate(w.n);
    for (std::size_t i = 0; i < w.n; ++i)
        rate[w.id[i]] = w.drho[i];
    return rate;
}

/// Ids of the water particles more than two kernel supports from the walls and the
/// surface: their neighbours' gradients are exact too.
std::vector<std::int64_t> interior_ids() {
    const SimulationParams p = weightless_tank();
    const SimulationState s = build_case(p);
    const double margin = 4 * p.h();
    std::vector<std::int64_t> ids;
    for (std::size_t i = 0; i < s.water.n; ++i)
        if (s.water.x[i] > margin && s.water.x[i] < p.tank.length - margin &&
            s.water.y[i] > margin && s.water.y[i] < p.tank.water_depth - margin)
            ids.push_back(s.water.id[i]);
    return ids;
}
} // namespace

// A departure quadratic in x and y is what a draining pore pressure looks like at the
// particle scale. The hydrostatic form diffuses it (its Laplacian, times delta h c_f);
// the gradient form takes the pair's difference less its linear part, (G_a + G_b) . r / 2,
// which for a quadratic field is the whole difference. So the gradient form's rate must
// vanish in the interior, where the renormalised gradient is exact but for the particles'
// volumes m / rho varying with the density (departure / rho0 up to 2e-5 here) and the
// float mirrors' rounding: asserted at 1e-4 of the hydrostatic form's rate (measured
// 2.7e-5; without the correction the ratio is 1).
TEST(DeltaTerm, GradientFormLeavesAQuadraticDepartureAlone) {
    const auto quadratic = [](double x, double y) {
        return 0.02 * ((x - 0.05) * (x - 0.05) + 0.5 * (y - 0.04) * (y - 0.04)) / (0.04 * 0.04);
    };
    const auto hydro = delta_rate(DeltaCorrection::Hydrostatic, quadratic);
    const auto grad = delta_rate(DeltaCorrection::Gradient, quadratic);
    const auto ids = interior_ids();
    ASSERT_GT(ids.size(), 100u);
    for (const auto id : ids) {
        ASSERT_GT(hydro[id], 0.0) << id; // a convex field: every particle gains
        EXPECT_LT(std::fabs(grad[id]), 1e-4 * hydro[id]) << id;
    }
}

// A density alternating from one row to the next (the water's zero-energy mode) has no
// renormalised gradient in the interior, so the gradient form diffuses it as the
// hydrostatic form does: denser rows lose density at the same rate, but for float
// rounding and the volumes' variation (5e-6): asserted within 1e-5 (measured 3.4e-7).
TEST(DeltaTerm, GradientFormDiffusesARowAlternatingRippleAsTheHydrostaticForm) {
    const double dx = weightless_tank().resolution.dx;
    const auto ripple = [dx](double, double y) {
        return (static_cast<long>(std::floor(y / dx)) % 2 == 0) ? 0.005 : -0.005;
    };
    const auto hydro = delta_rate(DeltaCorrection::Hydrostatic, ripple);
    const auto grad = delta_rate(DeltaCorrection::Gradient, ripple);
    const auto ids = interior_ids();
    ASSERT_GT(ids.size(), 100u);
    for (const auto id : ids) {
        EXPECT_GT(std::fabs(hydro[id]), 0.0) << id;
        EXPECT_NEAR(grad[id], hydro[id], 1e-5 * std::fabs(hydro[id])) << id;
    }
}

// The gradients the next step's term uses are summed in the rates pass itself: for a
// linear departure they must be its gradient at every particle, walls and surface
// included (the renormalisation makes them exact for a linear field whatever the support
// holds and whatever the volumes), to the float passes' rounding: asserted 1e-4 of the
// gradient (measured 2e-6).
TEST(DeltaTerm, RatesPassLeavesTheGradientOfALinearDepartureForTheNextStep) {
    SimulationParams p = weightless_tank();
    p.water.delta_correction = DeltaCorrection::Gradient;
    SimulationState s = build_case(p);
    const double ax = 40.0, ay = -25.0; // kg/m^4: 0.4 and 0.25 kg/m^3 across 1 cm
    for (std::size_t i = 0; i < s.water.n; ++i)
        s.water.rho[i] = s.water.phi[i] * (p.water.density + ax * s.water.x[i] + ay * s.water.y[i]);
    Simulation sim(p, std::move(s), domain_grid(p));
    sim.prepare();
    const auto& w = sim.state().water;
    int checked = 0;
    for (std::size_t i = 0; i < w.n; ++i) {
        EXPECT_NEAR(w.Gx[i], ax, 1e-4 * ax) << "x " << w.x[i] << " y " << w.y[i];
        EXPECT_NEAR(w.Gy[i], ay, 1e-4 * std::fabs(ay)) << "x " << w.x[i] << " y " << w.y[i];
        ++checked;
    }
    EXPECT_GT(checked, 1000);
}

TEST(Momentum, StillWaterIsInBalanceAwayFromTheSurface) {
    // In the analytic hydrostatic state the SPH pressure gradient must carry gravity
    // to within the lattice normalisation error of the kernel (0.5%, see test_kernel).
    const SimulationParams p = still_tank(9.81);
    auto sim = test::make_simulation(p);
    const auto& w = sim->state().water;
    const double support = 2 * p.h();
    int checked = 0;
    for (std::size_t i = 0; i < w.n; ++i) {
        if (w.y[i] > p.tank.water_depth - support) continue; // kernel truncated at the surface
        EXPECT_NEAR(w.ay[i], 0.0, 0.01 * 9.81) << "particle at " << w.x[i] << ", " << w.y[i];
        EXPECT_NEAR(w.ax[i], 0.0, 0.01 * 9.81);
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(ViscousPass, SinglePrecisionAgreesWithDoubleToTheFloatResolution) {
    // A jittered lattice at the far end of the paper's tank (x near 0.3 m, where a float
    // resolves positions to 3e-8 m, 2.4e-5 of the spacing) in a shear plus a random
    // velocity field. The float pass must give the velocity gradient to 1e-4 of its
    // largest component: the position resolution (2.4e-5 dx) with a factor 4 of room.
    const double dx = 0.00125;
    const WendlandQuintic2D kernel(1.5 * dx);
    const CellGrid grid(0.25, 0.0, 0.31, 0.06, kernel.support / kReach);
    std::vector<double> x, y, vx, vy, vol;
    unsigned seed = 12345;
    const auto jitter = [&] {
        seed = seed * 1103515245u + 12345u;
        return (static_cast<double>(seed >> 8 & 0xffff) / 65535.0 - 0.5);
    };
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            x.push_back(0.255 + (i + 0.5) * dx + 0.1 * dx * jitter());
            y.push_back(0.005 + (j + 0.5) * dx + 0.1 * dx * jitter());
            vx.push_back(2.0 * y.back() + 0.01 * jitter());
            vy.push_back(-0.5 * x.back() + 0.01 * jitter());
            vol.push_back(dx * dx);
        }
    CellTable table;
    std::vector<int> order;
    ASSERT_EQ(sort_by_cell(grid, x.data(), y.data(), x.size(), table, order), 0u);
    const std::size_t n = x.size();
    std::vector<double> xs(n + kLanes), ys(n + kLanes), us(n + kLanes), ws(n + kLanes),
        vs(n + kLanes);
    std::vector<float> xf(n + kLanes), yf(n + kLanes), uf(n + kLanes), wf(n + kLanes),
        vf(n + kLanes);
    for (std::size_t k = 0; k < n; ++k) {
        xs[k] = x[order[k]], ys[k] = y[order[k]], us[k] = vx[order[k]], ws[k] = vy[order[k]];
        vs[k] = vol[order[k]];
        xf[k] = static_cast<float>(xs[k]), yf[k] = static_cast<float>(ys[k]);
        uf[k] = static_cast<float>(us[k]), wf[k] = static_cast<float>(ws[k]);
        vf[k] = static_cast<float>(vs[k]);
    }
    const VelocitySourceView dsrc{xs.data(), ys.data(), vs.data(), us.data(), ws.data()};
    const VelocitySourceViewF fsrc{xf.data(), yf.data(), vf.data(), uf.data(), wf.data()};
    double max_l = 0, max_err = 0;
    for (std::size_t a = 0; a < n; ++a) {
        const RowRanges rr = table.rows_around(grid, xs[a], ys[a]);
        const auto d = gather(rr, VelocityGradientEval{kernel, dsrc, xs[a], ys[a], us[a], ws[a]});
        const auto f = gather(rr, VelocityGradientEvalF{kernel, fsrc, xf[a], yf[a], uf[a], wf[a]});
        for (int k = 0; k < 4; ++k) {
            max_l = std::max(max_l, std::abs(d.total(k)));
            max_err = std::max(max_err, std::abs(d.total(k) - static_cast<double>(f.total(k))));
        }
    }
    EXPECT_GT(max_l, 1.0); // the shear is there (2 1/s)
    EXPECT_LT(max_err, 1e-4 * max_l) << "max error " << max_err << " of " << max_l;
}

// Why the Morris form exists (docs/water.md): a velocity that alternates from one
// particle row to the next has a vanishing SPH velocity gradient at every interior
// particle, so the velocity-gradient form's stress vanishes and it hardly resists the
// mode (measured: 3e-4 of the Morris form's deceleration, from the float pass's
// rounding); the Morris form decelerates every particle against it (measured: 2.7
// nu u / dx^2 at h = 1.5 dx).
TEST(ViscousForm, OnlyMorrisSeesARowAlternatingVelocity) {
    const double u = 1e-3;
    const auto run = [&](ViscousForm form) {
        SimulationParams p = still_tank(0.0);
        p.water.viscosity = 1.0;
        p.water.viscous_form = form;
        p.tank.x_boundary = XBoundary::Periodic;
        SimulationState s = build_case(p);
        for (std::size_t i = 0; i < s.water.n; ++i) {
            const long row = std::lround(s.water.y[i] / p.resolution.dx - 0.5);
            s.water.vx[i] = row % 2 == 0 ? u : -u;
        }
        auto sim = std::make_unique<Simulation>(p, std::move(s), domain_grid(p));
        sim->prepare();
        return sim;
    };
    const auto grad = run(ViscousForm::VelocityGradient);
    const auto morris = run(ViscousForm::Morris);
    const double dx = grad->params().resolution.dx, mu = 1.0, nu = mu / 1000.0;
    const double support = 2 * grad->params().h();
    const auto& wg = grad->state().water;
    const auto& wm = morris->state().water;
    ASSERT_EQ(wg.n, wm.n); // same build, same sort: index i is one particle in both
    int checked = 0;
    for (std::size_t i = 0; i < wg.n; ++i) {
        if (wg.y[i] < support || wg.y[i] > 0.04 - support) continue; // interior only
        ASSERT_EQ(wg.id[i], wm.id[i]);
        // the mode's stress is zero (to the float pass's resolution, 1e-5, that the
        // rates of prepare() used; the stress carried to the next step is the double
        // sum of the rates pass)
        EXPECT_LT(std::fabs(wg.txy[i]), 1e-5 * mu * u / dx);
        EXPECT_LT(wm.ax[i] * wm.vx[i], 0.0); // Morris: against the particle's velocity
        EXPECT_GT(std::fabs(wm.ax[i]), nu * u / (dx * dx));
        EXPECT_LT(std::fabs(wg.ax[i]), 1e-3 * std::fabs(wm.ax[i]));
        ++checked;
    }
    EXPECT_GT(checked, 50);
}

// The water-water rates pass in single precision (water.pair_precision: single, the
// default; docs/performance.md, "Precision") against the same pass in double, on the
// paper's 0.30 m tank, where a float resolves positions near its far wall to 3e-8 m
// (1.2e-5 of this 2.5 mm spacing), in the hydrostatic state plus a random velocity
// field of 0.1 m/s (so that the artificial viscosity, continuity and viscous terms all
// act). Asserted for every particle: the acceleration within 1e-3 g, ten times below the
// lattice error the hydrostatic balance is allowed (1% g, above), and d(rho)/dt within
// 1e-4 of rho |v| / h, the size of its terms.
TEST(WaterRates, SinglePrecisionAgreesWithDouble) {
    SimulationParams p = still_tank(9.81);
    p.tank = {0.30, 0.06, 0.04};
    p.water.viscosity = 0.012;
    p.water.artificial_viscosity_alpha = 0.1;
    const auto rates = [&](PairPrecision precision) {
        p.water.pair_precision = precision;
        SimulationState s = build_case(p);
        unsigned seed = 777;
        const auto random = [&] {
            seed = seed * 1103515245u + 12345u;
            return static_cast<double>(seed >> 8 & 0xffff) / 65535.0 - 0.5;
        };
        for (std::size_t i = 0; i < s.water.n; ++i) {
            s.water.vx[i] = 0.2 * random();
            s.water.vy[i] = 0.2 * random();
        }
        auto sim = std::make_unique<Simulation>(p, std::move(s), domain_grid(p));
        sim->prepare();
        return sim;
    };
    const auto d = rates(PairPrecision::Double);
    const auto f = rates(PairPrecision::Single);
    const auto& wd = d->state().water;
    const auto& wf = f->state().water;
    ASSERT_EQ(wd.n, wf.n);
    const double g = 9.81, drho_scale = p.water.density * 0.1 / p.h();
    double worst_a = 0, worst_drho = 0;
    for (std::size_t i = 0; i < wd.n; ++i) {
        ASSERT_EQ(wd.id[i], wf.id[i]);
        worst_a = std::max({worst_a, std::abs(wd.ax[i] - wf.ax[i]), std::abs(wd.ay[i] - wf.ay[i])});
        worst_drho = std::max(worst_drho, std::abs(wd.drho[i] - wf.drho[i]));
    }
    std::printf("largest difference: acceleration %.3g g, d(rho)/dt %.3g of rho |v| / h\n",
                worst_a / g, worst_drho / drho_scale);
    EXPECT_LT(worst_a, 1e-3 * g);
    EXPECT_LT(worst_drho, 1e-4 * drho_scale);
}

// The step's health check (exit code 4 in the runner): one particle's NaN velocity and
// another's infinite density, far apart in the tank, are found, named by phase and
// field; the rates pass spreads a NaN to the neighbours it touches, so at least the
// two are counted, and the first by index is reported.
TEST(Health, NonFiniteStateIsFoundAndNamed) {
    SimulationParams p = still_tank(9.81);
    SimulationState s = build_case(p);
    ASSERT_GT(s.water.n, 100u);
    s.water.vx[3] = std::numeric_limits<double>::quiet_NaN();
    s.water.rho[s.water.n - 4] = std::numeric_limits<double>::infinity();
    Simulation sim(p, std::move(s), domain_grid(p));
    const StepHealth h = sim.prepare();
    EXPECT_FALSE(h.ok());
    EXPECT_GE(h.non_finite, 2u);
    EXPECT_LT(h.non_finite, sim.state().water.n / 2);
    EXPECT_EQ(h.first_bad_field.rfind("water ", 0), 0u) << h.first_bad_field;
    // a clean state is clean
    auto clean = test::make_simulation(p);
    EXPECT_TRUE(clean->step().ok());
}
