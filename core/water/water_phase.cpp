// The water phase's passes (docs/water.md).
#include "core/water/water_phase.hpp"

#include "core/case_builder.hpp"
#include "core/sph/drift.hpp"
#include "core/sph/velocity_gradient.hpp"
#include "core/water/density_gradient.hpp"
#include "core/water/wall_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <type_traits>

namespace mixsph {

namespace {
// Most pair passes are scheduled dynamically: their work is uneven (rows next to walls,
// the mixture), and static halves left one thread waiting. The water rates pass, the
// costliest and even, runs on the water's split (core/sph/thread_split.hpp, below). Results
// do not depend on the schedule, because each particle's sums are computed whole, in
// neighbour order, by whichever thread takes it.
constexpr int kChunk = 256;
} // namespace

WaterPhase::WaterPhase(const SimulationParams& params, const CellGrid& grid,
                       const WendlandQuintic2D& kernel, WaterParticles& water,
                       const CellTable& cells, const WallParticles& walls,
                       const CellTable& wall_cells, StepTimings& timings)
    : params_(params), grid_(grid), kernel_(kernel), particles_(water), cells_(cells),
      walls_(walls), wall_cells_(wall_cells), timings_(timings),
      eos_(params.water.density, params.water.sound_speed, params.water.gamma),
      gravity_(params.numerics.gravity), reference_surface_(reference_water_surface(params)) {
    auto& rc = rate_constants_;
    rc.kernel = kernel_;
    rc.h = kernel_.h;
    rc.eta2 = 0.01 * kernel_.h * kernel_.h;
    rc.artificial_viscosity_alpha = params.water.artificial_viscosity_alpha;
    rc.artificial_viscosity_beta = params.water.artificial_viscosity_beta;
    rc.sound_speed = params.water.sound_speed;
    rc.delta_coeff = 2.0 * params.water.delta * kernel_.h * params.water.sound_speed;
    rc.repulsion_D = params.walls.repulsion_strength;
    rc.repulsion_r0 = params.repulsion_radius();
    rc.viscosity = params.water.viscosity;
    scratch_.resize(particles_.n);
    wall_scratch_.resize(walls_.n);
    // a wall particle's volume is fixed (Adami et al. 2012); set here, not by the wall
    // passes, because the drag that opens a step reads it before any pass of the step
    std::fill(wall_scratch_.vol.begin(), wall_scratch_.vol.begin() + static_cast<long>(walls_.n),
              params.wall_particle_volume());
    for (std::size_t k = 0; k < walls_.n; ++k) { // the fixed part of the walls' float mirrors
        wall_scratch_.xf[k] = static_cast<float>(walls_.x[k]);
        wall_scratch_.yf[k] = static_cast<float>(walls_.y[k]);
        wall_scratch_.volf[k] = static_cast<float>(wall_scratch_.vol[k]);
    }
}

double WaterPhase::hydrostatic_pressure(double y) const {
    return eos_.rho0 * gravity_ * (reference_surface_ - y);
}

double WaterPhase::hydrostatic_density(double y) const {
    return tait_density_fast(eos_, hydrostatic_pressure(y));
}

void WaterPhase::resumed() {
    // A checkpoint written before a lagged field (the viscous stress, the gradient form's
    // gradients) was carried reads it as NaN: the next rates evaluation derives it from
    // the state instead.
    auto& wp = particles_;
    const auto carried = [&](std::initializer_list<RealColumn*> columns) {
        if (wp.n == 0 || !std::isnan((*columns.begin())->front())) return true;
        for (auto* c : columns)
            std::fill(c->begin(), c->end(), 0.0);
        return false;
    };
    viscous_stress_valid_ = carried({&wp.txx, &wp.txy, &wp.tyy});
    delta_gradient_valid_ = carried({&wp.Gx, &wp.Gy});
}

void WaterPhase::start_hydrostatic_mixture() {
    auto& wp = particles_;
    const double v0 = params_.resolution.dx * params_.resolution.dx;
    for (std::size_t a = 0; a < wp.n; ++a) {
        wp.rho[a] = wp.phi[a] * hydrostatic_density(wp.y[a]);
        wp.mass[a] = wp.rho[a] * v0;
        wp.dphi[a] = 0.0;
    }
}

void WaterPhase::rates() {
    equation_of_state();
    // the gradient form's gradients: from the previous rates pass, or (the first step, an
    // older checkpoint) from a pass of their own
    if (params_.water.delta_correction == DeltaCorrection::Gradient) {
        if (delta_gradient_valid_)
            delta_gradient_mirrors();
        else
            delta_gradient();
    }
    wall_extrapolation();
    // the Morris form sums its viscous term in the rates pass itself; lagged, the water's
    // stress is the one the previous rates pass computed
    if (params_.water.viscous_form == ViscousForm::VelocityGradient)
        viscous_stresses(!lagged_viscous_stress() || !viscous_stress_valid_);
    rates_pass();
}

WaterForCoupling WaterPhase::for_coupling() {
    return {particles_,   cells_,     scratch_.vx,       scratch_.vy,
            scratch_.vol, scratch_.p, wall_scratch_.vol, wall_scratch_.p};
}

void WaterPhase::drift(double dt) {
    mixsph::drift(particles_, dt, grid_.period_x, split_);
}

void WaterPhase::equation_of_state() {
    const PassTimer pass(timings_, "water_equation_of_state");
    // gamma = 7 with every depth of the grid inside the Newton inverse's range (all the
    // shipped cases): a branch-free body that vectorises; else the general one
    const bool tait7 = eos_.gamma == 7.0 &&
                       tait7_density_covers(eos_, hydrostatic_pressure(grid_.y0)) &&
                       tait7_density_covers(eos_, hydrostatic_pressure(grid_.ymax()));
    const bool mirrors = params_.water.pair_precision == PairPrecision::Single;
    using std::false_type, std::true_type;
    if (tait7 && mirrors)
        equation_of_state_with(true_type{}, true_type{});
    else if (tait7)
        equation_of_state_with(true_type{}, false_type{});
    else if (mirrors)
        equation_of_state_with(false_type{}, true_type{});
    else
        equation_of_state_with(false_type{}, false_type{});
}

template <class Tait7, class Mirrors> void WaterPhase::equation_of_state_with(Tait7, Mirrors) {
    const auto& wp = particles_;
    const long n = static_cast<long>(wp.n);
#pragma omp parallel
    {
        // raw pointers, private to each thread: with the columns' own, or shared ones, GCC
        // reloads them every iteration and does not vectorise
        const double *rho = scratch_.rho.data(), *phi = scratch_.phi.data(), *y = wp.y.data();
        const double *mass = wp.mass.data(), *x = wp.x.data(), *vx = scratch_.vx.data();
        const double *vy = scratch_.vy.data(), *txx = wp.txx.data(), *txy = wp.txy.data();
        const double* tyy = wp.tyy.data();
        double *rho_t = scratch_.rho_t.data(), *p = scratch_.p.data(),
               *rho_dev = scratch_.rho_dev.data();
        double *p_rho = scratch_.p_rho.data(), *inv_rho = scratch_.inv_rho.data();
        double *phi_rho2 = scratch_.phi_rho2.data(), *vol = scratch_.vol.data();
        float *xf = scratch_.xf.data(), *yf = scratch_.yf.data(), *mf = scratch_.mf.data();
        float *rhof = scratch_.rhof.data(), *rho_devf = scratch_.rho_devf.data(),
              *p_rhof = scratch_.p_rhof.data();
        float *inv_rhof = scratch_.inv_rhof.data(), *phi_rho2f = scratch_.phi_rho2f.data();
        float *volf = scratch_.volf.data(), *vxf = scratch_.vxf.data(), *vyf = scratch_.vyf.data();
        float *txxf = scratch_.txxf.data(), *txyf = scratch_.txyf.data(),
              *tyyf = scratch_.tyyf.data();
        float* phif = scratch_.phif.data();
        const TaitEOS eos = eos_;
        const double g_rho0 = eos_.rho0 * gravity_, surface = reference_surface_;
        // simd: the columns are distinct arrays; GCC cannot prove it (too many alias checks)
        const ThreadSplit::Range part = split_.range(n);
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
                // the float mirrors, a pure function of the double state (docs/formulation.md
                // "Determinism")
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

void WaterPhase::wall_extrapolation() {
    const PassTimer pass(timings_, "wall_extrapolation");
    const auto& w = walls_;
    const auto& wp = particles_;
    WallExtrapolationSource src;
    src.x = wp.x.data(), src.y = wp.y.data(), src.p = scratch_.p.data();
    src.rho_t = scratch_.rho_t.data(), src.phi = scratch_.phi.data();
    src.vx = scratch_.vx.data(), src.vy = scratch_.vy.data();
    const double slip = params_.walls.water_slip == WallSlip::NoSlip ? -1.0 : 1.0;
    const long n = static_cast<long>(w.n);
#pragma omp parallel for schedule(dynamic, kChunk)
    for (long k = 0; k < n; ++k) {
        const WallExtrapolationEval ev{kernel_, src, w.x[k], w.y[k], 0.0, -gravity_};
        const auto acc = gather(cells_.rows_around(grid_, w.x[k], w.y[k]), ev);
        using Sum = WallExtrapolationSum;
        const double sw = acc.total(Sum::Weight);
        double p = 0, vx = 0, vy = 0, phi = 1;
        if (sw > 1e-12 * kernel_.alpha_d) {
            p = (acc.total(Sum::Pressure) + acc.total(Sum::Hydrostatic)) / sw;
            vx = slip * acc.total(Sum::VelocityX) / sw;
            vy = slip * acc.total(Sum::VelocityY) / sw;
            phi = acc.total(Sum::VolumeFraction) / sw;
        }
        wall_scratch_.phi[k] = phi;
        wall_scratch_.wet[k] = sw > 0.0;
        // Not clamped at zero: near the free surface the water itself sits at slightly
        // negative pressure, and a clamped wall pushed harder than the water it replaces.
        wall_scratch_.p[k] = p;
        const double rho = tait_density_fast(eos_, p) * wall_scratch_.phi[k];
        wall_scratch_.rho[k] = rho;
        wall_scratch_.p_rho[k] = p / rho;
        wall_scratch_.inv_rho[k] = 1.0 / rho;
        wall_scratch_.phi_rho2[k] = wall_scratch_.phi[k] / (rho * rho);
        // Fixed volume (the lattice cell), mass from the extrapolated density, as in
        // Adami et al. (2012): a wall particle then pushes exactly as the water it
        // replaces would. (A fixed mass instead made water creep up the side walls.)
        wall_scratch_.mass[k] = rho * wall_scratch_.vol[k];
        wall_scratch_.vx[k] = vx;
        wall_scratch_.vy[k] = vy;
        // the viscous pass's float mirror (position and volume are fixed: set once)
        wall_scratch_.vxf[k] = static_cast<float>(vx);
        wall_scratch_.vyf[k] = static_cast<float>(vy);
    }
}

namespace {
/// The sources of the viscous stress pass: the water and the walls, and their cells.
template <class Real> struct ViscousSources {
    const WendlandQuintic2D& kernel;
    const CellGrid& grid;
    const CellTable& water_cells;
    VelocitySourceViewT<Real> water;
    const CellTable& wall_cells;
    VelocitySourceViewT<Real> walls;
};

/// The viscous stress of targets 0..n-1 from their velocity gradient over the water and
/// the walls. `needed(a)`: whether target a's stress is read at all (a wall with no
/// water in its support is nobody's source); the others get zero, so the scratch stays
/// a pure function of the state.
template <class Real, class Needed, class Targets>
void velocity_gradient_into(const ViscousSources<Real>& from, long n, const double* x,
                            const double* y, const VelocitySourceViewT<Real>& self, double mu,
                            Needed&& needed, Targets&& store) {
    const WendlandQuintic2D& kernel = from.kernel;
    const CellGrid& grid = from.grid;
    const CellTable &water_cells = from.water_cells, &wall_cells = from.wall_cells;
    const VelocitySourceViewT<Real>&water = from.water, &walls = from.walls;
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
        using L = VelocityGradientSum;
        store(a, viscous_stress(mu, sum(L::Lxx), sum(L::Lxy), sum(L::Lyx), sum(L::Lyy)));
    }
}

/// The water as the sources of a pass of type Real see it: the double state and
/// scratch, or their float mirrors (made with the equation of state).
template <class Real>
WaterSourceViewT<Real> water_source_view(const WaterParticles& wp, const WaterScratch& sc) {
    WaterSourceViewT<Real> v;
    if constexpr (std::is_same_v<Real, float>) {
        v.x = sc.xf.data(), v.y = sc.yf.data(), v.m = sc.mf.data(), v.rho = sc.rhof.data();
        v.rho_dev = sc.rho_devf.data(), v.p_rho = sc.p_rhof.data();
        v.inv_rho = sc.inv_rhof.data(), v.phi_rho2 = sc.phi_rho2f.data();
        v.vol = sc.volf.data(), v.vx = sc.vxf.data(), v.vy = sc.vyf.data();
        v.txx = sc.txxf.data(), v.txy = sc.txyf.data(), v.tyy = sc.tyyf.data();
        v.visc_vx = sc.vxf.data(), v.visc_vy = sc.vyf.data(), v.phi = sc.phif.data();
        v.Gx = sc.Gxf.data(), v.Gy = sc.Gyf.data();
    } else {
        v.x = wp.x.data(), v.y = wp.y.data(), v.m = wp.mass.data(), v.rho = sc.rho.data();
        v.rho_dev = sc.rho_dev.data(), v.p_rho = sc.p_rho.data();
        v.inv_rho = sc.inv_rho.data(), v.phi_rho2 = sc.phi_rho2.data();
        v.vol = sc.vol.data(), v.vx = sc.vx.data(), v.vy = sc.vy.data();
        v.txx = wp.txx.data(), v.txy = wp.txy.data(), v.tyy = wp.tyy.data();
        v.visc_vx = sc.vx.data(), v.visc_vy = sc.vy.data(), v.phi = sc.phi.data();
        v.Gx = wp.Gx.data(), v.Gy = wp.Gy.data();
    }
    return v;
}

/// The walls as the water's sources see them: their own (zero) velocity for continuity
/// and AV, the extrapolated one (no or free slip) for the viscous term; no delta term
/// (it is water-water), so their density stands in for its difference.
WaterSourceView wall_source_view(const WallParticles& w, const WallScratch& sc) {
    WaterSourceView v;
    v.x = w.x.data(), v.y = w.y.data(), v.m = sc.mass.data(), v.rho = sc.rho.data();
    v.rho_dev = sc.rho.data(), v.p_rho = sc.p_rho.data();
    v.inv_rho = sc.inv_rho.data(), v.phi_rho2 = sc.phi_rho2.data();
    v.vol = sc.vol.data(), v.vx = sc.zero.data(), v.vy = sc.zero.data();
    v.txx = sc.txx.data(), v.txy = sc.txy.data(), v.tyy = sc.tyy.data();
    v.visc_vx = sc.vx.data(), v.visc_vy = sc.vy.data(), v.phi = sc.phi.data();
    return v;
}

} // namespace

bool WaterPhase::lagged_viscous_stress() const {
    return params_.water.viscous_form == ViscousForm::VelocityGradient &&
           params_.water.viscous_stress_time == ViscousStressTime::Lagged &&
           params_.water.viscosity > 0;
}

void WaterPhase::viscous_stresses(bool water_targets) {
    const PassTimer pass(timings_, "viscous_stresses");
    if (params_.water.pair_precision == PairPrecision::Single)
        viscous_stresses_with<float>(water_targets);
    else
        viscous_stresses_with<double>(water_targets);
}

/// In single precision by default (docs/performance.md): a viscous stress good to about
/// 1e-5 of itself, for less arithmetic.
template <class Real> void WaterPhase::viscous_stresses_with(bool water_targets) {
    const double mu = params_.water.viscosity;
    auto& wp = particles_;
    const auto& w = walls_;
    if (mu == 0.0) return; // the stresses stay zero
    VelocitySourceViewT<Real> water, walls;
    if constexpr (std::is_same_v<Real, float>) {
        // the water's mirrors were made with its equation of state, the walls' with
        // their extrapolation
        water = {scratch_.xf.data(), scratch_.yf.data(), scratch_.volf.data(), scratch_.vxf.data(),
                 scratch_.vyf.data()};
        walls = {wall_scratch_.xf.data(), wall_scratch_.yf.data(), wall_scratch_.volf.data(),
                 wall_scratch_.vxf.data(), wall_scratch_.vyf.data()};
    } else {
        water = {wp.x.data(), wp.y.data(), scratch_.vol.data(), scratch_.vx.data(),
                 scratch_.vy.data()};
        walls = {w.x.data(), w.y.data(), wall_scratch_.vol.data(), wall_scratch_.vx.data(),
                 wall_scratch_.vy.data()};
    }
    const ViscousSources<Real> from{kernel_, grid_, cells_, water, wall_cells_, walls};
    if (water_targets)
        velocity_gradient_into(
            from, static_cast<long>(wp.n), wp.x.data(), wp.y.data(), water, mu,
            [](long) { return true; },
            [&](long a, const ViscousStress& t) {
                wp.txx[a] = t.xx;
                wp.txy[a] = t.xy;
                wp.tyy[a] = t.yy;
                // the mirrors the single-precision rates pass reads
                scratch_.txxf[a] = static_cast<float>(t.xx);
                scratch_.txyf[a] = static_cast<float>(t.xy);
                scratch_.tyyf[a] = static_cast<float>(t.yy);
            });
    // the dry walls (most of a dam break's floor, early) are skipped: no water reads them
    velocity_gradient_into(
        from, static_cast<long>(w.n), w.x.data(), w.y.data(), walls, mu,
        [&](long k) { return wall_scratch_.wet[k] != 0; },
        [&](long k, const ViscousStress& t) {
            wall_scratch_.txx[k] = t.xx;
            wall_scratch_.txy[k] = t.xy;
            wall_scratch_.tyy[k] = t.yy;
        });
}

void WaterPhase::rates_pass() {
    const PassTimer pass(timings_, "water_rates");
    const bool single = params_.water.pair_precision == PairPrecision::Single;
    if (params_.water.delta_correction == DeltaCorrection::Gradient) {
        if (single)
            rates_pass_in<float, true>();
        else
            rates_pass_in<double, true>();
    } else if (single) {
        rates_pass_in<float, false>();
    } else {
        rates_pass_in<double, false>();
    }
}

template <class Real, bool DeltaGradient> void WaterPhase::rates_pass_in() {
    if (params_.water.viscous_form == ViscousForm::Morris)
        rates_pass_with<ViscousForm::Morris, false, Real, DeltaGradient>();
    else if (lagged_viscous_stress())
        rates_pass_with<ViscousForm::VelocityGradient, true, Real, DeltaGradient>();
    else
        rates_pass_with<ViscousForm::VelocityGradient, false, Real, DeltaGradient>();
}

void WaterPhase::delta_gradient_mirrors() {
    const PassTimer pass(timings_, "delta_gradient_mirrors");
    if (params_.water.pair_precision != PairPrecision::Single) return;
    const auto& wp = particles_;
    const long n = static_cast<long>(wp.n);
    const double *Gx = wp.Gx.data(), *Gy = wp.Gy.data();
    float *Gxf = scratch_.Gxf.data(), *Gyf = scratch_.Gyf.data();
#pragma omp parallel
    {
        const ThreadSplit::Range part = split_.range(n);
#pragma omp simd
        for (long a = part.first; a < part.last; ++a) {
            Gxf[a] = static_cast<float>(Gx[a]);
            Gyf[a] = static_cast<float>(Gy[a]);
        }
    }
}

void WaterPhase::delta_gradient() {
    const PassTimer pass(timings_, "delta_gradient");
    if (params_.water.pair_precision == PairPrecision::Single)
        delta_gradient_with<float>();
    else
        delta_gradient_with<double>();
}

template <class Real> void WaterPhase::delta_gradient_with() {
    auto& wp = particles_;
    const long n = static_cast<long>(wp.n);
    const WaterSourceViewT<Real> w = water_source_view<Real>(wp, scratch_);
    const DensitySourceViewT<Real> src{w.x, w.y, w.vol, w.rho_dev};
    const KernelFor<Real> kernel(kernel_);
#pragma omp parallel
    for (const long a : split_.range(n)) {
        const auto e =
            gather(cells_.rows_around(grid_, wp.x[a], wp.y[a]),
                   DensityGradientEvalT<Real>{kernel, src, w.x[a], w.y[a], w.rho_dev[a]});
        const auto t = [&](int k) { return static_cast<double>(e.total(k)); };
        using S = DensityGradientSum;
        const DensityGradient G =
            renormalised_density_gradient(t(S::Sx), t(S::Sy), t(S::Axx), t(S::Axy), t(S::Ayy));
        wp.Gx[a] = G.x;
        wp.Gy[a] = G.y;
        scratch_.Gxf[a] = static_cast<float>(G.x);
        scratch_.Gyf[a] = static_cast<float>(G.y);
    }
    delta_gradient_valid_ = true;
}

/// NextStress: the pass also sums each target's velocity gradient and leaves the viscous
/// stress it gives for the next step's pass (docs/water.md, "one step behind").
template <ViscousForm Viscous, bool NextStress, class Real, bool DeltaGradient>
void WaterPhase::rates_pass_with() {
    auto& wp = particles_;
    const auto& w = walls_;
    // Water sources in the pass's precision (docs/performance.md, "Precision"), walls in
    // double
    const WaterSourceViewT<Real> water = water_source_view<Real>(wp, scratch_);
    // Walls: their own (zero) velocity for continuity and AV, the extrapolated one (no or
    // free slip) for the viscous term; the delta term is water-water.
    const WaterSourceView walls = wall_source_view(w, wall_scratch_);
    const auto& c = rate_constants_;
    const auto cr = rate_constants_.as<Real>();
    const double mu = params_.water.viscosity;
    const long n = static_cast<long>(wp.n);
    const double g = gravity_;
    const double gx = params_.tank.hydraulic_gradient * gravity_;
    // The split's contiguous ranges, as the kicks, the drift and the equation of state
    // use: each thread then reads and writes the particles its own core's cache holds;
    // dynamic chunks handed the lines to and fro between the cores (docs/performance.md).
    // This pass, the step's largest, times the split for all of them.
#pragma omp parallel
    {
        const ThreadSplit::Busy busy(split_);
        RowRangesByCell water_rows(cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = cells_.keys.data();
        using FromWater = WaterRateEval<true, false, Viscous, NextStress, Real, DeltaGradient>;
        using FromWalls = WaterRateEval<false, true, Viscous, NextStress>;
        // one evaluator of each kind per thread, moved from target to target
        FromWater from_water{};
        from_water.c = cr;
        from_water.s = water;
        FromWalls from_walls{};
        from_walls.c = c;
        from_walls.s = walls;
        for (const long a : split_.range(n)) {
            const double ra = scratch_.rho[a];
            const double fa = scratch_.phi_rho2[a];
            const double xa = wp.x[a], ya = wp.y[a];
            const double phi_a = scratch_.phi[a];
            const auto R = [](double v) { return static_cast<Real>(v); };
            // the target as the water sources hold it (element a of the same view)
            auto& tw = from_water.a;
            tw.x = water.x[a], tw.y = water.y[a], tw.vx = water.vx[a], tw.vy = water.vy[a];
            tw.rho = water.rho[a], tw.rho_dev = water.rho_dev[a], tw.p_rho = water.p_rho[a];
            tw.inv_rho = water.inv_rho[a];
            tw.sxx = R(fa * wp.txx[a]), tw.sxy = R(fa * wp.txy[a]), tw.syy = R(fa * wp.tyy[a]);
            tw.phi = water.phi[a];
            tw.Gx = DeltaGradient ? water.Gx[a] : Real(0);
            tw.Gy = DeltaGradient ? water.Gy[a] : Real(0);
            const auto ew = gather(water_rows.around(cell_of[a], xa, ya), from_water);
            // and in double, as the walls' sources are
            auto& tk = from_walls.a;
            tk.x = xa, tk.y = ya, tk.vx = scratch_.vx[a], tk.vy = scratch_.vy[a];
            tk.rho = ra, tk.rho_dev = scratch_.rho_dev[a], tk.p_rho = scratch_.p_rho[a];
            tk.inv_rho = scratch_.inv_rho[a];
            tk.sxx = fa * wp.txx[a], tk.sxy = fa * wp.txy[a], tk.syy = fa * wp.tyy[a];
            tk.phi = phi_a, tk.Gx = 0.0, tk.Gy = 0.0;
            const auto ek = gather(wall_rows.around(cell_of[a], xa, ya), from_walls);
            const auto tot = [&](int k) { return ew.total(k) + ek.total(k); };
            if constexpr (NextStress) {
                const auto L = [&](int k) {
                    return ew.total(FromWater::kGradient + k) + ek.total(FromWalls::kGradient + k);
                };
                using V = VelocityGradientSum;
                const ViscousStress t =
                    viscous_stress(mu, L(V::Lxx), L(V::Lxy), L(V::Lyx), L(V::Lyy));
                scratch_.txx_next[a] = t.xx;
                scratch_.txy_next[a] = t.xy;
                scratch_.tyy_next[a] = t.yy;
            }
            using Sum = WaterRateSum;
            wp.ax[a] =
                -phi_a * tot(Sum::PressureX) + tot(Sum::ViscousX) + ek.total(Sum::RepulsionX) + gx;
            wp.ay[a] =
                -phi_a * tot(Sum::PressureY) + tot(Sum::ViscousY) + ek.total(Sum::RepulsionY) - g;
            wp.drho[a] = tot(Sum::Continuity) + c.delta_coeff * phi_a * ew.total(Sum::Delta);
            wp.dphi[a] = 0.0; // the coupling's volume_fraction_rate sets it when there is soil
            if constexpr (DeltaGradient) {
                const auto S = [&](int k) {
                    return static_cast<double>(ew.total(FromWater::kDensityGradient + k));
                };
                using D = DensityGradientSum;
                const DensityGradient G = renormalised_density_gradient(
                    S(D::Sx), S(D::Sy), S(D::Axx), S(D::Axy), S(D::Ayy));
                scratch_.Gx_next[a] = G.x;
                scratch_.Gy_next[a] = G.y;
            }
        }
    }
    split_.rebalance();
    if constexpr (DeltaGradient) {
        // as the viscous stress below: every target read the previous pass's gradients
        wp.Gx.swap(scratch_.Gx_next);
        wp.Gy.swap(scratch_.Gy_next);
        delta_gradient_valid_ = true;
    }
    if constexpr (NextStress) {
        // only now: every target above read the sources' stress of the previous pass.
        // A swap of the buffers, not a copy (same size and zero padding; the registry
        // holds the columns, not their data); the next pass rewrites all of txx_next.
        wp.txx.swap(scratch_.txx_next);
        wp.txy.swap(scratch_.txy_next);
        wp.tyy.swap(scratch_.tyy_next);
        viscous_stress_valid_ = true;
    }
}

void WaterPhase::kick(double half_dt) {
    auto& wp = particles_;
    const double volume_fraction_min = params_.coupling.volume_fraction_min;
    const ThreadSplit::Range part = split_.range(static_cast<long>(wp.n));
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

void WaterPhase::predict(double half_dt) {
    const auto& wp = particles_;
    const ThreadSplit::Range part = split_.range(static_cast<long>(wp.n));
    const double *vx = wp.vx.data(), *vy = wp.vy.data(), *rho = wp.rho.data(), *phi = wp.phi.data();
    const double *ax = wp.ax.data(), *ay = wp.ay.data(), *drho = wp.drho.data(),
                 *dphi = wp.dphi.data();
    double *pvx = scratch_.vx.data(), *pvy = scratch_.vy.data(), *prho = scratch_.rho.data(),
           *pphi = scratch_.phi.data();
#pragma omp simd
    for (long a = part.first; a < part.last; ++a) {
        pvx[a] = vx[a] + half_dt * ax[a];
        pvy[a] = vy[a] + half_dt * ay[a];
        prho[a] = rho[a] + half_dt * drho[a];
        pphi[a] = phi[a] + half_dt * dphi[a];
    }
}

} // namespace mixsph
