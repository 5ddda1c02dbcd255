// The water passes of Simulation (FORMULATION.md §3, docs/water.md): the equation of
// state and its float mirrors, the walls' extrapolated pressure and velocity, the viscous
// stress, the density gradient of the delta term, the rates, and the water's part of the
// kick-drift-kick.
#include "core/density_gradient.hpp"
#include "core/simulation.hpp"
#include "core/velocity_gradient.hpp"
#include "core/wall_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace mixsph {

namespace {
// Most pair passes are scheduled dynamically: their work is uneven (rows next to walls,
// the mixture), and static halves left one thread waiting. The water rates pass, the
// costliest and even, runs on the water's split (core/thread_split.hpp, below). Results
// do not depend on the schedule, because each particle's sums are computed whole, in
// neighbour order, by whichever thread takes it.
constexpr int kChunk = 256;
} // namespace

void Simulation::water_equation_of_state() {
    const PassTimer pass(timings_, "water_equation_of_state");
    // gamma = 7 with every depth of the grid inside the Newton inverse's range (all the
    // shipped cases): a branch-free body that vectorises; else the general one
    const bool tait7 = eos_.gamma == 7.0 &&
                       tait7_density_covers(eos_, hydrostatic_pressure(grid_.y0)) &&
                       tait7_density_covers(eos_, hydrostatic_pressure(grid_.ymax()));
    const bool mirrors = params_.water.pair_precision == PairPrecision::Single;
    using std::false_type, std::true_type;
    if (tait7 && mirrors)
        water_equation_of_state_with(true_type{}, true_type{});
    else if (tait7)
        water_equation_of_state_with(true_type{}, false_type{});
    else if (mirrors)
        water_equation_of_state_with(false_type{}, true_type{});
    else
        water_equation_of_state_with(false_type{}, false_type{});
}

template <class Tait7, class Mirrors>
void Simulation::water_equation_of_state_with(Tait7, Mirrors) {
    const auto& wp = state_.water;
    const long n = static_cast<long>(wp.n);
#pragma omp parallel
    {
        // raw pointers, private to each thread: with the columns' own, or shared ones, GCC
        // reloads them every iteration and does not vectorise
        const double *rho = wsc_.rho.data(), *phi = wsc_.phi.data(), *y = wp.y.data();
        const double *mass = wp.mass.data(), *x = wp.x.data(), *vx = wsc_.vx.data();
        const double *vy = wsc_.vy.data(), *txx = wp.txx.data(), *txy = wp.txy.data();
        const double* tyy = wp.tyy.data();
        double *rho_t = wsc_.rho_t.data(), *p = wsc_.p.data(), *rho_dev = wsc_.rho_dev.data();
        double *p_rho = wsc_.p_rho.data(), *inv_rho = wsc_.inv_rho.data();
        double *phi_rho2 = wsc_.phi_rho2.data(), *vol = wsc_.vol.data();
        float *xf = wsc_.xf.data(), *yf = wsc_.yf.data(), *mf = wsc_.mf.data();
        float *rhof = wsc_.rhof.data(), *rho_devf = wsc_.rho_devf.data(),
              *p_rhof = wsc_.p_rhof.data();
        float *inv_rhof = wsc_.inv_rhof.data(), *phi_rho2f = wsc_.phi_rho2f.data();
        float *volf = wsc_.volf.data(), *vxf = wsc_.vxf.data(), *vyf = wsc_.vyf.data();
        float *txxf = wsc_.txxf.data(), *txyf = wsc_.txyf.data(), *tyyf = wsc_.tyyf.data();
        float* phif = wsc_.phif.data();
        const TaitEOS eos = eos_;
        const double g_rho0 = eos_.rho0 * gravity_, surface = reference_surface_;
        // simd: the columns are distinct arrays; GCC cannot prove it (too many alias checks)
        const ThreadSplit::Range part = water_split_.range(n);
#pragma omp simd
        for (long a = part.first; a < part.last; ++a) {
            const double rt = rho[a] / phi[a];
            rho_t[a] = rt;
            const double ph = g_rho0 * (surface - y[a]); // hydrostatic_pressure(y)
            double pa, rh;
            if constexpr (Tait7::value) {
                pa = tait7_pressure(eos, rt);
                rh = tait7_density(eos, ph);
            } else {
                pa = tait_pressure_fast(eos, rt);
                rh = tait_density_fast(eos, ph);
            }
            p[a] = pa;
            rho_dev[a] = rt - rh;
            const double inv_r = 1.0 / rho[a];
            p_rho[a] = pa * inv_r;
            inv_rho[a] = inv_r;
            phi_rho2[a] = phi[a] * inv_r * inv_r;
            vol[a] = mass[a] * inv_r;
            if constexpr (Mirrors::value) {
                // the float mirrors, a pure function of the double state (FORMULATION.md §8)
                const auto f = [](double v) { return static_cast<float>(v); };
                xf[a] = f(x[a]), yf[a] = f(y[a]), mf[a] = f(mass[a]), rhof[a] = f(rho[a]);
                rho_devf[a] = f(rt - rh), p_rhof[a] = f(pa * inv_r), inv_rhof[a] = f(inv_r);
                phi_rho2f[a] = f(phi[a] * inv_r * inv_r), volf[a] = f(mass[a] * inv_r);
                vxf[a] = f(vx[a]), vyf[a] = f(vy[a]);
                txxf[a] = f(txx[a]), txyf[a] = f(txy[a]), tyyf[a] = f(tyy[a]), phif[a] = f(phi[a]);
            }
        }
    }
}

void Simulation::wall_extrapolation() {
    const PassTimer pass(timings_, "wall_extrapolation");
    const auto& w = state_.walls;
    const auto& wp = state_.water;
    const WallExtrapolationSource src{wp.x.data(),       wp.y.data(),    wsc_.p.data(),
                                      wsc_.rho_t.data(), wsc_.vx.data(), wsc_.vy.data(),
                                      wsc_.phi.data()};
    const double slip = params_.walls.water_slip == WallSlip::NoSlip ? -1.0 : 1.0;
    const long n = static_cast<long>(w.n);
#pragma omp parallel for schedule(dynamic, kChunk)
    for (long k = 0; k < n; ++k) {
        const WallExtrapolationEval ev{kernel_, src, w.x[k], w.y[k], 0.0, -gravity_};
        const auto acc = gather(water_cells_.rows_around(grid_, w.x[k], w.y[k]), ev);
        const double sw = acc.total(0);
        double p = 0, vx = 0, vy = 0, phi = 1;
        if (sw > 1e-12 * kernel_.alpha_d) {
            p = (acc.total(1) + acc.total(2)) / sw;
            vx = slip * acc.total(3) / sw;
            vy = slip * acc.total(4) / sw;
            phi = acc.total(5) / sw;
        }
        wlsc_.phi[k] = phi;
        wlsc_.wet[k] = sw > 0.0;
        // Not clamped at zero: near the free surface the water itself sits at slightly
        // negative pressure, and a clamped wall pushed harder than the water it replaces.
        wlsc_.p[k] = p;
        const double rho = tait_density_fast(eos_, p) * wlsc_.phi[k];
        wlsc_.rho[k] = rho;
        wlsc_.p_rho[k] = p / rho;
        wlsc_.inv_rho[k] = 1.0 / rho;
        wlsc_.phi_rho2[k] = wlsc_.phi[k] / (rho * rho);
        // Fixed volume (the lattice cell), mass from the extrapolated density, as in
        // Adami et al. (2012): a wall particle then pushes exactly as the water it
        // replaces would. (A fixed mass instead made water creep up the side walls.)
        wlsc_.mass[k] = rho * wlsc_.vol[k];
        wlsc_.vx[k] = vx;
        wlsc_.vy[k] = vy;
        // the viscous pass's float mirror (position and volume are fixed: set once)
        wlsc_.vxf[k] = static_cast<float>(vx);
        wlsc_.vyf[k] = static_cast<float>(vy);
    }
}

namespace {
/// The viscous stress of targets 0..n-1 from their velocity gradient over the water and
/// the walls. `needed(a)`: whether target a's stress is read at all (a wall with no
/// water in its support is nobody's source); the others get zero, so the scratch stays
/// a pure function of the state.
template <class Real, class Needed, class Targets>
void velocity_gradient_into(const WendlandQuintic2D& kernel, const CellGrid& grid, long n,
                            const double* x, const double* y, const VelocitySourceViewT<Real>& self,
                            const CellTable& water_cells, const VelocitySourceViewT<Real>& water,
                            const CellTable& wall_cells, const VelocitySourceViewT<Real>& walls,
                            double mu, Needed&& needed, Targets&& store) {
    using Eval = VelocityGradientEvalT<Real>;
#pragma omp parallel for schedule(dynamic, kChunk)
    for (long a = 0; a < n; ++a) {
        if (!needed(a)) {
            store(a, ViscousStress{0.0, 0.0, 0.0});
            continue;
        }
        const Real xa = self.x[a], ya = self.y[a], vxa = self.vx[a], vya = self.vy[a];
        const auto ew = gather(water_cells.rows_around(grid, x[a], y[a]),
                               Eval{kernel, water, xa, ya, vxa, vya});
        const auto ek =
            gather(wall_cells.rows_around(grid, x[a], y[a]), Eval{kernel, walls, xa, ya, vxa, vya});
        const auto sum = [&](int k) {
            return static_cast<double>(ew.total(k)) + static_cast<double>(ek.total(k));
        };
        store(a, viscous_stress(mu, sum(0), sum(1), sum(2), sum(3)));
    }
}

/// The water as the sources of a pass of type Real see it: the double state and
/// scratch, or their float mirrors (made with the equation of state).
template <class Real>
WaterSourceViewT<Real> water_source_view(const WaterParticles& wp, const WaterScratch& sc) {
    if constexpr (std::is_same_v<Real, float>)
        return {sc.xf.data(),       sc.yf.data(),     sc.mf.data(),       sc.rhof.data(),
                sc.rho_devf.data(), sc.p_rhof.data(), sc.inv_rhof.data(), sc.phi_rho2f.data(),
                sc.volf.data(),     sc.vxf.data(),    sc.vyf.data(),      sc.txxf.data(),
                sc.txyf.data(),     sc.tyyf.data(),   sc.vxf.data(),      sc.vyf.data(),
                sc.phif.data(),     sc.Gxf.data(),    sc.Gyf.data()};
    else
        return {wp.x.data(),       wp.y.data(),     wp.mass.data(),    sc.rho.data(),
                sc.rho_dev.data(), sc.p_rho.data(), sc.inv_rho.data(), sc.phi_rho2.data(),
                sc.vol.data(),     sc.vx.data(),    sc.vy.data(),      wp.txx.data(),
                wp.txy.data(),     wp.tyy.data(),   sc.vx.data(),      sc.vy.data(),
                sc.phi.data(),     wp.Gx.data(),    wp.Gy.data()};
}

} // namespace

bool Simulation::lagged_viscous_stress() const {
    return params_.water.viscous_form == ViscousForm::VelocityGradient &&
           params_.water.viscous_stress_time == ViscousStressTime::Lagged &&
           params_.water.viscosity > 0;
}

void Simulation::viscous_stresses(bool water_targets) {
    const PassTimer pass(timings_, "viscous_stresses");
    if (params_.water.pair_precision == PairPrecision::Single)
        viscous_stresses_with<float>(water_targets);
    else
        viscous_stresses_with<double>(water_targets);
}

/// In single precision by default (docs/performance.md): a viscous stress good to about
/// 1e-5 of itself, for less arithmetic.
template <class Real> void Simulation::viscous_stresses_with(bool water_targets) {
    const double mu = params_.water.viscosity;
    auto& wp = state_.water;
    const auto& w = state_.walls;
    if (mu == 0.0) return; // the stresses stay zero
    VelocitySourceViewT<Real> water, walls;
    if constexpr (std::is_same_v<Real, float>) {
        // the water's mirrors were made with its equation of state, the walls' with
        // their extrapolation
        water = {wsc_.xf.data(), wsc_.yf.data(), wsc_.volf.data(), wsc_.vxf.data(),
                 wsc_.vyf.data()};
        walls = {wlsc_.xf.data(), wlsc_.yf.data(), wlsc_.volf.data(), wlsc_.vxf.data(),
                 wlsc_.vyf.data()};
    } else {
        water = {wp.x.data(), wp.y.data(), wsc_.vol.data(), wsc_.vx.data(), wsc_.vy.data()};
        walls = {w.x.data(), w.y.data(), wlsc_.vol.data(), wlsc_.vx.data(), wlsc_.vy.data()};
    }
    if (water_targets)
        velocity_gradient_into(
            kernel_, grid_, static_cast<long>(wp.n), wp.x.data(), wp.y.data(), water, water_cells_,
            water, wall_cells_, walls, mu, [](long) { return true; },
            [&](long a, const ViscousStress& t) {
                wp.txx[a] = t.xx;
                wp.txy[a] = t.xy;
                wp.tyy[a] = t.yy;
                // the mirrors the single-precision rates pass reads
                wsc_.txxf[a] = static_cast<float>(t.xx);
                wsc_.txyf[a] = static_cast<float>(t.xy);
                wsc_.tyyf[a] = static_cast<float>(t.yy);
            });
    // the dry walls (most of a dam break's floor, early) are skipped: no water reads them
    velocity_gradient_into(
        kernel_, grid_, static_cast<long>(w.n), w.x.data(), w.y.data(), walls, water_cells_, water,
        wall_cells_, walls, mu, [&](long k) { return wlsc_.wet[k] != 0; },
        [&](long k, const ViscousStress& t) {
            wlsc_.txx[k] = t.xx;
            wlsc_.txy[k] = t.xy;
            wlsc_.tyy[k] = t.yy;
        });
}

void Simulation::water_rates() {
    const PassTimer pass(timings_, "water_rates");
    const bool single = params_.water.pair_precision == PairPrecision::Single;
    if (params_.water.delta_correction == DeltaCorrection::Gradient) {
        if (single)
            water_rates_in<float, true>();
        else
            water_rates_in<double, true>();
    } else if (single) {
        water_rates_in<float, false>();
    } else {
        water_rates_in<double, false>();
    }
}

template <class Real, bool DeltaGradient> void Simulation::water_rates_in() {
    if (params_.water.viscous_form == ViscousForm::Morris)
        water_rates_with<ViscousForm::Morris, false, Real, DeltaGradient>();
    else if (lagged_viscous_stress())
        water_rates_with<ViscousForm::VelocityGradient, true, Real, DeltaGradient>();
    else
        water_rates_with<ViscousForm::VelocityGradient, false, Real, DeltaGradient>();
}

void Simulation::delta_gradient_mirrors() {
    const PassTimer pass(timings_, "delta_gradient_mirrors");
    if (params_.water.pair_precision != PairPrecision::Single) return;
    const auto& wp = state_.water;
    const long n = static_cast<long>(wp.n);
    const double *Gx = wp.Gx.data(), *Gy = wp.Gy.data();
    float *Gxf = wsc_.Gxf.data(), *Gyf = wsc_.Gyf.data();
#pragma omp parallel
    {
        const ThreadSplit::Range part = water_split_.range(n);
#pragma omp simd
        for (long a = part.first; a < part.last; ++a) {
            Gxf[a] = static_cast<float>(Gx[a]);
            Gyf[a] = static_cast<float>(Gy[a]);
        }
    }
}

void Simulation::delta_gradient() {
    const PassTimer pass(timings_, "delta_gradient");
    if (params_.water.pair_precision == PairPrecision::Single)
        delta_gradient_with<float>();
    else
        delta_gradient_with<double>();
}

template <class Real> void Simulation::delta_gradient_with() {
    auto& wp = state_.water;
    const long n = static_cast<long>(wp.n);
    const WaterSourceViewT<Real> w = water_source_view<Real>(wp, wsc_);
    const DensitySourceViewT<Real> src{w.x, w.y, w.vol, w.rho_dev};
    const KernelFor<Real> kernel(kernel_);
#pragma omp parallel
    for (const long a : water_split_.range(n)) {
        const auto e =
            gather(water_cells_.rows_around(grid_, wp.x[a], wp.y[a]),
                   DensityGradientEvalT<Real>{kernel, src, w.x[a], w.y[a], w.rho_dev[a]});
        const auto t = [&](int k) { return static_cast<double>(e.total(k)); };
        const DensityGradient G = renormalised_density_gradient(t(0), t(1), t(2), t(3), t(4));
        wp.Gx[a] = G.x;
        wp.Gy[a] = G.y;
        wsc_.Gxf[a] = static_cast<float>(G.x);
        wsc_.Gyf[a] = static_cast<float>(G.y);
    }
    delta_gradient_valid_ = true;
}

/// NextStress: the pass also sums each target's velocity gradient and leaves the viscous
/// stress it gives for the next step's pass (docs/water.md, "one step behind").
template <ViscousForm Viscous, bool NextStress, class Real, bool DeltaGradient>
void Simulation::water_rates_with() {
    auto& wp = state_.water;
    const auto& w = state_.walls;
    // Water sources in the pass's precision (docs/performance.md, "Precision"), walls in
    // double
    const WaterSourceViewT<Real> water = water_source_view<Real>(wp, wsc_);
    // Walls: their own (zero) velocity for continuity and AV, the extrapolated one (no or
    // free slip) for the viscous term; the delta term is water-water.
    const WaterSourceView walls{
        w.x.data(),       w.y.data(),         wlsc_.mass.data(),    wlsc_.rho.data(),
        wlsc_.rho.data(), wlsc_.p_rho.data(), wlsc_.inv_rho.data(), wlsc_.phi_rho2.data(),
        wlsc_.vol.data(), wlsc_.zero.data(),  wlsc_.zero.data(),    wlsc_.txx.data(),
        wlsc_.txy.data(), wlsc_.tyy.data(),   wlsc_.vx.data(),      wlsc_.vy.data(),
        wlsc_.phi.data()};
    const auto& c = rate_constants_;
    const auto cr = rate_constants_.as<Real>();
    const double mu = params_.water.viscosity;
    const long n = static_cast<long>(wp.n);
    const double g = gravity_;
    const double gx = params_.tank.hydraulic_gradient * gravity_;
    // The split's contiguous ranges, as the kicks, the drift and the equation of state
    // use: each thread then reads and writes the particles its own core's cache holds;
    // dynamic chunks handed the lines to and fro between the cores (docs/performance.md,
    // session 8). This pass, the step's largest, times the split for all of them.
#pragma omp parallel
    {
        const ThreadSplit::Busy busy(water_split_);
        RowRangesByCell water_rows(water_cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = water_cells_.keys.data();
        using FromWater = WaterRateEval<true, false, Viscous, NextStress, Real, DeltaGradient>;
        using FromWalls = WaterRateEval<false, true, Viscous, NextStress>;
        // one evaluator of each kind per thread, moved from target to target
        FromWater from_water{};
        from_water.c = cr;
        from_water.s = water;
        FromWalls from_walls{};
        from_walls.c = c;
        from_walls.s = walls;
        for (const long a : water_split_.range(n)) {
            const double ra = wsc_.rho[a];
            const double fa = wsc_.phi_rho2[a];
            const double xa = wp.x[a], ya = wp.y[a];
            const double phi_a = wsc_.phi[a];
            const auto R = [](double v) { return static_cast<Real>(v); };
            // the target as the water sources hold it (element a of the same view)
            from_water.set_target(water.x[a], water.y[a], water.vx[a], water.vy[a], water.rho[a],
                                  water.rho_dev[a], water.p_rho[a], water.inv_rho[a],
                                  R(fa * wp.txx[a]), R(fa * wp.txy[a]), R(fa * wp.tyy[a]),
                                  water.phi[a], DeltaGradient ? water.Gx[a] : Real(0),
                                  DeltaGradient ? water.Gy[a] : Real(0));
            const auto ew = gather(water_rows.around(cell_of[a], xa, ya), from_water);
            from_walls.set_target(xa, ya, wsc_.vx[a], wsc_.vy[a], ra, wsc_.rho_dev[a],
                                  wsc_.p_rho[a], wsc_.inv_rho[a], fa * wp.txx[a], fa * wp.txy[a],
                                  fa * wp.tyy[a], phi_a, 0.0, 0.0);
            const auto ek = gather(wall_rows.around(cell_of[a], xa, ya), from_walls);
            const auto tot = [&](int k) { return ew.total(k) + ek.total(k); };
            if constexpr (NextStress) {
                const auto L = [&](int k) {
                    return ew.total(FromWater::kGradient + k) + ek.total(FromWalls::kGradient + k);
                };
                const ViscousStress t = viscous_stress(mu, L(0), L(1), L(2), L(3));
                wsc_.txx_next[a] = t.xx;
                wsc_.txy_next[a] = t.xy;
                wsc_.tyy_next[a] = t.yy;
            }
            wp.ax[a] = -phi_a * tot(0) + tot(2) + ek.total(6) + gx;
            wp.ay[a] = -phi_a * tot(1) + tot(3) + ek.total(7) - g;
            wp.drho[a] = tot(4) + c.delta_coeff * phi_a * ew.total(5);
            wp.dphi[a] = 0.0; // volume_fraction_rate() sets it when there is soil
            if constexpr (DeltaGradient) {
                const auto S = [&](int k) {
                    return static_cast<double>(ew.total(FromWater::kDensityGradient + k));
                };
                const DensityGradient G =
                    renormalised_density_gradient(S(0), S(1), S(2), S(3), S(4));
                wsc_.Gx_next[a] = G.x;
                wsc_.Gy_next[a] = G.y;
            }
        }
    }
    water_split_.rebalance();
    if constexpr (DeltaGradient) {
        // as the viscous stress below: every target read the previous pass's gradients
        wp.Gx.swap(wsc_.Gx_next);
        wp.Gy.swap(wsc_.Gy_next);
        delta_gradient_valid_ = true;
    }
    if constexpr (NextStress) {
        // only now: every target above read the sources' stress of the previous pass.
        // A swap of the buffers, not a copy (same size and zero padding; the registry
        // holds the columns, not their data); the next pass rewrites all of txx_next.
        wp.txx.swap(wsc_.txx_next);
        wp.txy.swap(wsc_.txy_next);
        wp.tyy.swap(wsc_.tyy_next);
        viscous_stress_valid_ = true;
    }
}

void Simulation::water_kick(double half_dt) {
    auto& wp = state_.water;
    const double volume_fraction_min = params_.coupling.volume_fraction_min;
    const ThreadSplit::Range part = water_split_.range(static_cast<long>(wp.n));
    double *vx = wp.vx.data(), *vy = wp.vy.data(), *rho = wp.rho.data(), *phi = wp.phi.data();
    const double *ax = wp.ax.data(), *ay = wp.ay.data(), *drho = wp.drho.data(),
                 *dphi = wp.dphi.data();
#pragma omp simd
    for (long a = part.first; a < part.last; ++a) {
        vx[a] += half_dt * ax[a];
        vy[a] += half_dt * ay[a];
        rho[a] += half_dt * drho[a];
        phi[a] = std::clamp(phi[a] + half_dt * dphi[a], volume_fraction_min, 1.0);
    }
}

void Simulation::water_predict(double half_dt) {
    const auto& wp = state_.water;
    const ThreadSplit::Range part = water_split_.range(static_cast<long>(wp.n));
    const double *vx = wp.vx.data(), *vy = wp.vy.data(), *rho = wp.rho.data(), *phi = wp.phi.data();
    const double *ax = wp.ax.data(), *ay = wp.ay.data(), *drho = wp.drho.data(),
                 *dphi = wp.dphi.data();
    double *pvx = wsc_.vx.data(), *pvy = wsc_.vy.data(), *prho = wsc_.rho.data(),
           *pphi = wsc_.phi.data();
#pragma omp simd
    for (long a = part.first; a < part.last; ++a) {
        pvx[a] = vx[a] + half_dt * ax[a];
        pvy[a] = vy[a] + half_dt * ay[a];
        prho[a] = rho[a] + half_dt * drho[a];
        pphi[a] = phi[a] + half_dt * dphi[a];
    }
}

} // namespace mixsph
