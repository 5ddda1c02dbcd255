// The soil phase's passes (docs/soil.md); the platen's are in core/soil/platen.cpp.
#include "core/soil/soil_phase.hpp"

#include "core/soil/stress_smoothing.hpp"
#include "core/sph/drift.hpp"
#include "core/sph/velocity_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace mixsph {

SoilPhase::SoilPhase(const SimulationParams& params, const CellGrid& grid,
                     const WendlandQuintic2D& kernel, SoilParticles& soil, const CellTable& cells,
                     PlatenParticles& platen, const CellTable& platen_cells,
                     const WallParticles& walls, const CellTable& wall_cells, StepTimings& timings)
    : params_(params), grid_(grid), kernel_(kernel), particles_(soil), cells_(cells),
      platen_(platen), platen_cells_(platen_cells), walls_(walls), wall_cells_(wall_cells),
      timings_(timings), gravity_(params.numerics.gravity), gravity_x_(params.gravity_x()),
      gravity_y_(params.gravity_y()),
      floor_mu_(params.soil.coulomb_floor()
                    ? std::tan(params.soil.floor_friction_angle_deg * (M_PI / 180.0))
                    : 0.0) {
    const SoilParams& sp = params.soil;
    model_ =
        DruckerPrager::from_material(sp.youngs_modulus, sp.poisson_ratio, sp.friction_angle_deg,
                                     sp.cohesion, sp.flow_rule, sp.dilatancy_angle_deg);
    constants_ = {{kernel_, kernel_.h, 0.01 * kernel_.h * kernel_.h, sp.artificial_viscosity_alpha,
                   sp.artificial_viscosity_beta, sp.sound_speed, params.walls.repulsion_strength,
                   params.repulsion_radius()}};
    delta_coeff_ = 2.0 * sp.delta * kernel_.h * sp.sound_speed;
    // mu_hg = zeta rho~_s phi_s0 c_s h: a viscosity of the artificial viscosity's scale
    constants_.hourglass_mu =
        2.0 * sp.hourglass_viscosity * sp.density * sp.volume_fraction * sp.sound_speed * kernel_.h;
    constants_f_ = constants_.as<float>();
    scratch_.resize(particles_.n);
    wall_scratch_.resize(walls_.n);
    platen_scratch_.resize(platen_.n);
    platen_force_y_.assign(particles_.n + kLanes, 0.0);
    // a wall particle's volume is fixed (Adami et al. 2012)
    std::fill(wall_scratch_.vol.begin(), wall_scratch_.vol.begin() + static_cast<long>(walls_.n),
              params.wall_particle_volume());
    // a corner particle's force along the floor is the side wall's normal push; its force
    // normal to the floor is the floor's
    for (std::size_t k = 0; k < walls_.n; ++k) {
        const bool below = walls_.ny_out[k] < 0;
        wall_scratch_.floor_tangential[k] = below && walls_.nx_out[k] == 0 ? 1.0 : 0.0;
        wall_scratch_.floor_normal[k] = below ? 1.0 : 0.0;
    }
}

void SoilPhase::drift(double dt) {
    mixsph::drift(particles_, dt, grid_.period_x, split_);
    if (has_platen()) {
#pragma omp master
        platen_drift(dt);
    }
}

SoilForCoupling SoilPhase::for_coupling() {
    return {particles_, cells_, scratch_.vx, scratch_.vy};
}

void SoilPhase::rates(const SoilRateInputs& in) {
    if (pairs_single()) mirrors();
    wall_extrapolation();
    if (has_platen()) platen_sources(in.time);
    velocity_gradient();
    stress_rates();
    rates_pass(in.pore_pressure_gradient, in.time);
    if (has_platen()) platen_acceleration(in.time);
}

// Every soil loop runs on the soil's split (core/sph/thread_split.hpp): contiguous ranges,
// so that each thread keeps the lines its core wrote (docs/performance.md),
// sized by the threads' measured times in the soil rates pass.

namespace {
/// The stress columns and their rates, as raw pointers for the vectorised loops: the
/// stress advanced by dt before its return mapping.
struct StressStep {
    const double *xx, *yy, *xy, *zz, *dxx, *dyy, *dxy, *dzz;
    explicit StressStep(const SoilParticles& s)
        : xx(s.sxx.data()), yy(s.syy.data()), xy(s.sxy.data()), zz(s.szz.data()),
          dxx(s.dsxx.data()), dyy(s.dsyy.data()), dxy(s.dsxy.data()), dzz(s.dszz.data()) {}
    Stress advanced(long i, double dt) const {
        return {xx[i] + dt * dxx[i], yy[i] + dt * dyy[i], xy[i] + dt * dxy[i], zz[i] + dt * dzz[i]};
    }
};
} // namespace

void SoilPhase::kick(double half_dt) {
    auto& s = particles_;
    const DruckerPrager model = model_;
    const ThreadSplit::Range part = split_.range(static_cast<long>(s.n));
    // raw pointers and simd: GCC cannot prove the columns distinct
    double *vx = s.vx.data(), *vy = s.vy.data(), *rho = s.rho.data(), *eps = s.eps_p.data();
    double *sxx = s.sxx.data(), *syy = s.syy.data(), *sxy = s.sxy.data(), *szz = s.szz.data();
    const double *ax = s.ax.data(), *ay = s.ay.data(), *drho = s.drho.data();
    const double* deps = s.deps_p.data();
    const StressStep stress(s);
#pragma omp simd
    for (long i = part.first; i < part.last; ++i) {
        vx[i] += half_dt * ax[i];
        vy[i] += half_dt * ay[i];
        rho[i] += half_dt * drho[i];
        eps[i] += half_dt * deps[i];
        // the return mapping follows every stress update (Bui et al. 2008)
        const Stress t = returned_to_yield(model, stress.advanced(i, half_dt));
        sxx[i] = t.xx;
        syy[i] = t.yy;
        sxy[i] = t.xy;
        szz[i] = t.zz;
    }
    if (has_platen()) {
        // on the master thread, as the platen's drift that follows it
#pragma omp master
        platen_kick(half_dt);
    }
}

void SoilPhase::predict(double half_dt) {
    const auto& s = particles_;
    const DruckerPrager model = model_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const ThreadSplit::Range part = split_.range(static_cast<long>(s.n));
    const double *vx = s.vx.data(), *vy = s.vy.data(), *rho0 = s.rho.data(), *mass = s.mass.data();
    const double *ax = s.ax.data(), *ay = s.ay.data(), *drho = s.drho.data();
    const StressStep stress(s);
    double *pvx = scratch_.vx.data(), *pvy = scratch_.vy.data(), *prho = scratch_.rho.data();
    double *psxx = scratch_.sxx.data(), *psyy = scratch_.syy.data(), *psxy = scratch_.sxy.data();
    double *pszz = scratch_.szz.data(), *vol = scratch_.vol.data(), *Sxx = scratch_.Sxx.data();
    double *Syy = scratch_.Syy.data(), *Sxy = scratch_.Sxy.data();
#pragma omp simd
    for (long i = part.first; i < part.last; ++i) {
        pvx[i] = vx[i] + half_dt * ax[i];
        pvy[i] = vy[i] + half_dt * ay[i];
        const double r = rho0[i] + half_dt * drho[i];
        prho[i] = r;
        const Stress t = returned_to_yield(model, stress.advanced(i, half_dt));
        psxx[i] = t.xx;
        psyy[i] = t.yy;
        psxy[i] = t.xy;
        pszz[i] = t.zz;
        vol[i] = mass[i] / r;
        // partial stress phi sigma~ over rho^2, with phi = rho / rho~_s
        const double f = r * inv_rho_s / (r * r);
        Sxx[i] = f * t.xx;
        Syy[i] = f * t.yy;
        Sxy[i] = f * t.xy;
    }
    if (has_platen()) {
#pragma omp master
        platen_predict(half_dt);
    }
}

bool SoilPhase::pairs_single() const {
    // the hourglass term reads the velocity gradients in double: that pass stays double
    return params_.soil.pair_precision == PairPrecision::Single && !(constants_.hourglass_mu > 0);
}

void SoilPhase::mirrors() {
    const PassTimer pass(timings_, "soil_mirrors");
    const auto& s = particles_;
    const double rho0 = params_.soil.volume_fraction * params_.soil.density;
    const auto f = [](double v) { return static_cast<float>(v); };
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    for (const long i : split_.range(n)) {
        // a pure function of the double state (docs/formulation.md "Determinism")
        scratch_.xf[i] = f(s.x[i]);
        scratch_.yf[i] = f(s.y[i]);
        scratch_.mf[i] = f(s.mass[i]);
        scratch_.rhof[i] = f(scratch_.rho[i]);
        scratch_.rho_devf[i] = f(scratch_.rho[i] - rho0);
        scratch_.volf[i] = f(scratch_.vol[i]);
        scratch_.vxf[i] = f(scratch_.vx[i]);
        scratch_.vyf[i] = f(scratch_.vy[i]);
        scratch_.Sxxf[i] = f(scratch_.Sxx[i]);
        scratch_.Syyf[i] = f(scratch_.Syy[i]);
        scratch_.Sxyf[i] = f(scratch_.Sxy[i]);
    }
}

WallSoilExtrapolationEval SoilPhase::extrapolation_at(double x, double y) const {
    const auto& s = particles_;
    const auto& sc = scratch_;
    SoilExtrapolationSource src;
    src.x = s.x.data(), src.y = s.y.data(), src.rho = sc.rho.data();
    src.sxx = sc.sxx.data(), src.syy = sc.syy.data(), src.sxy = sc.sxy.data();
    src.szz = sc.szz.data(), src.vx = sc.vx.data(), src.vy = sc.vy.data();
    return {kernel_, src, x, y, gravity_y_};
}

void SoilPhase::wall_extrapolation() {
    const PassTimer pass(timings_, "soil_wall_extrapolation");
    const auto& w = walls_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const bool floor_rough = params_.soil.floor == SoilFloor::Rough;
    // a Coulomb floor is smooth to the pair sums, tangential velocity copied and shear
    // stress mirrored: its friction is a force of its own (rates_pass_with). The stress
    // regularisation sees the shear continued, the traction the floor carries
    const bool coulomb = params_.soil.coulomb_floor();
    const bool side_rough = params_.soil.side_walls == WallSlip::NoSlip;
    const double rho_default = params_.soil.volume_fraction * params_.soil.density;
    // on an incline the layers' shear stress grows with depth as their normal stress does,
    // in the ratio g_x / g_y = -tan(beta)
    const bool inclined = gravity_x_ != 0;
    const double shear_per_normal = gravity_x_ / gravity_y_;
    const long n = static_cast<long>(w.n);
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) {
        const auto ev = extrapolation_at(w.x[k], w.y[k]);
        const auto acc = gather(cells_.rows_around(grid_, w.x[k], w.y[k]), ev);
        using Sum = WallSoilExtrapolationSum;
        const double sw = acc.total(Sum::Weight);
        double rho = rho_default, sxx = 0, syy = 0, sxy = 0, szz = 0, vx = 0, vy = 0;
        double pair_sxy = 0; ///< the shear stress the pair sums see
        if (sw > 1e-12 * kernel_.alpha_d) {
            rho = acc.total(Sum::Density) / sw;
            const double xx = acc.total(Sum::StressXX) / sw, yy = acc.total(Sum::StressYY) / sw,
                         zz = acc.total(Sum::StressZZ) / sw;
            // geostatic term, as Adami's hydrostatic one for layers along the floor:
            // d sigma_yy = -(rho~_s - rho~_w) g_y (y_w - y_j) below the still water level,
            // -rho~_s g_y (y_w - y_j) above it; the normal stresses in the plane and out of
            // it follow in their local ratio, and on an incline the shear stress in g_x / g_y
            const double dyy =
                -params_.soil_effective_density_at(w.y[k]) * acc.total(Sum::Geostatic) / sw;
            syy = yy + dyy;
            sxx = xx + (yy < 0.0 ? xx / yy : 0.0) * dyy;
            szz = zz + (yy < 0.0 ? zz / yy : 0.0) * dyy;
            // a wall mirrors the soil's velocity normal to it (so that the soil's strain rate
            // sees it confine); a rough wall mirrors the tangential part too, a smooth one
            // copies it, and mirrors the shear stress, so that it carries none
            const bool side = w.nx_out[k] != 0, below = w.ny_out[k] < 0;
            sxy = acc.total(Sum::StressXY) / sw;
            if (inclined) sxy += shear_per_normal * dyy;
            if (side && !side_rough) sxy = -sxy;
            if (below && !floor_rough) sxy = -sxy;
            pair_sxy = below && coulomb && !side ? -sxy : sxy;
            vx = (side || (below && floor_rough && !coulomb) ? -1.0 : 1.0) *
                 acc.total(Sum::VelocityX) / sw;
            vy = (below || (side && side_rough) ? -1.0 : 1.0) * acc.total(Sum::VelocityY) / sw;
        }
        wall_scratch_.rho[k] = rho;
        wall_scratch_.mass[k] = rho * wall_scratch_.vol[k];
        wall_scratch_.sxx[k] = sxx;
        wall_scratch_.syy[k] = syy;
        wall_scratch_.sxy[k] = sxy;
        wall_scratch_.szz[k] = szz;
        const double f = rho * inv_rho_s / (rho * rho);
        wall_scratch_.Sxx[k] = f * sxx;
        wall_scratch_.Syy[k] = f * syy;
        wall_scratch_.Sxy[k] = f * pair_sxy;
        wall_scratch_.vx[k] = vx;
        wall_scratch_.vy[k] = vy;
    }
}

void SoilPhase::velocity_gradient() {
    const PassTimer pass(timings_, "soil_velocity_gradient");
    const auto& s = particles_;
    const auto& w = walls_;
    const VelocitySourceView soil{s.x.data(), s.y.data(), scratch_.vol.data(), scratch_.vx.data(),
                                  scratch_.vy.data()};
    const VelocitySourceView walls{w.x.data(), w.y.data(), wall_scratch_.vol.data(),
                                   wall_scratch_.vx.data(), wall_scratch_.vy.data()};
    const auto& pl = platen_;
    const VelocitySourceView platen{pl.x.data(), pl.y.data(), platen_scratch_.vol.data(),
                                    platen_scratch_.vx.data(), platen_scratch_.vy.data()};
    const VelocitySourceViewF soil_f{scratch_.xf.data(), scratch_.yf.data(), scratch_.volf.data(),
                                     scratch_.vxf.data(), scratch_.vyf.data()};
    const KernelFor<float> kernel_f(kernel_);
    const bool single = pairs_single();
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    {
        RowRangesByCell soil_rows(cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = cells_.keys.data();
        for (const long i : split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            const RowRanges& rows = soil_rows.around(cell_of[i], x, y);
            double L[4];
            if (single) {
                const auto a = gather(rows, VelocityGradientEvalF{kernel_f, soil_f, scratch_.xf[i],
                                                                  scratch_.yf[i], scratch_.vxf[i],
                                                                  scratch_.vyf[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] = a.total(k);
            } else {
                const auto a = gather(rows, VelocityGradientEval{kernel_, soil, x, y,
                                                                 scratch_.vx[i], scratch_.vy[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] = a.total(k);
            }
            const auto b =
                gather(wall_rows.around(cell_of[i], x, y),
                       VelocityGradientEval{kernel_, walls, x, y, scratch_.vx[i], scratch_.vy[i]});
            for (int k = 0; k < 4; ++k)
                L[k] += b.total(k);
            if (with_platen) {
                const auto c = gather(
                    platen_cells_.rows_around(grid_, x, y),
                    VelocityGradientEval{kernel_, platen, x, y, scratch_.vx[i], scratch_.vy[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] += c.total(k);
            }
            scratch_.Lxx[i] = L[0];
            scratch_.Lxy[i] = L[1];
            scratch_.Lyx[i] = L[2];
            scratch_.Lyy[i] = L[3];
        }
    }
}

void SoilPhase::stress_rates() {
    const PassTimer pass(timings_, "soil_stress_rates");
    auto& s = particles_;
    const long n = static_cast<long>(s.n);
    const double inv_sqrt3 = 1.0 / std::sqrt(3.0);
    const SoilParams& sp = params_.soil;
    const double inv_rho_s = 1.0 / sp.density;
#pragma omp parallel
    for (const long i : split_.range(n)) {
        const Stress t{scratch_.sxx[i], scratch_.syy[i], scratch_.sxy[i], scratch_.szz[i]};
        DruckerPrager model = model_;
        if (sp.dilatancy_model == DilatancyModel::CriticalState)
            model.b = critical_state_flow_coefficient(
                scratch_.rho[i] * inv_rho_s, sp.critical_state_k3, sp.critical_state_phi_eq);
        const StressRate r = stress_rate(
            model, t, {scratch_.Lxx[i], scratch_.Lxy[i], scratch_.Lyx[i], scratch_.Lyy[i]});
        s.dsxx[i] = r.rate.xx;
        s.dsyy[i] = r.rate.yy;
        s.dsxy[i] = r.rate.xy;
        s.dszz[i] = r.rate.zz;
        // equivalent plastic strain rate of the flow lambda. dH/dsigma: deviatoric part lambda. s /
        // (2 sqrt J2)
        s.deps_p[i] = r.plastic_multiplier_rate * inv_sqrt3;
    }
}

void SoilPhase::rates_pass(const PorePressureGradient& gp, double time) {
    const PassTimer pass(timings_, "soil_rates");
    if (constants_.hourglass_mu > 0)
        rates_pass_on_floor<true, double>(gp, time);
    else if (pairs_single())
        rates_pass_on_floor<false, float>(gp, time);
    else
        rates_pass_on_floor<false, double>(gp, time);
}

template <bool Hourglass, class Real>
void SoilPhase::rates_pass_on_floor(const PorePressureGradient& gp, double time) {
    if (params_.soil.coulomb_floor())
        rates_pass_with<Hourglass, Real, true>(gp, time);
    else
        rates_pass_with<Hourglass, Real, false>(gp, time);
}

template <bool Hourglass, class Real, bool CoulombFloor>
void SoilPhase::rates_pass_with(const PorePressureGradient& gp, double time) {
    auto& s = particles_;
    const auto& w = walls_;
    SoilSourceView soil;
    soil.x = s.x.data(), soil.y = s.y.data(), soil.m = s.mass.data();
    soil.rho = scratch_.rho.data(), soil.vol = scratch_.vol.data();
    soil.vx = scratch_.vx.data(), soil.vy = scratch_.vy.data();
    soil.Sxx = scratch_.Sxx.data(), soil.Syy = scratch_.Syy.data(), soil.Sxy = scratch_.Sxy.data();
    soil.Lxx = scratch_.Lxx.data(), soil.Lxy = scratch_.Lxy.data();
    soil.Lyx = scratch_.Lyx.data(), soil.Lyy = scratch_.Lyy.data();
    soil.rho_dev = scratch_.rho.data();
    SoilSourceViewT<float> soil_f; // the mirrors: no velocity gradient (no hourglass term)
    soil_f.x = scratch_.xf.data(), soil_f.y = scratch_.yf.data(), soil_f.m = scratch_.mf.data();
    soil_f.rho = scratch_.rhof.data(), soil_f.vol = scratch_.volf.data();
    soil_f.vx = scratch_.vxf.data(), soil_f.vy = scratch_.vyf.data();
    soil_f.Sxx = scratch_.Sxxf.data(), soil_f.Syy = scratch_.Syyf.data();
    soil_f.Sxy = scratch_.Sxyf.data(), soil_f.rho_dev = scratch_.rho_devf.data();
    // walls: their own (zero) velocity for continuity and AV; stress extrapolated; no
    // hourglass term (they carry no velocity gradient)
    const auto& ws = wall_scratch_;
    SoilSourceView walls;
    walls.x = w.x.data(), walls.y = w.y.data(), walls.m = ws.mass.data();
    walls.rho = ws.rho.data(), walls.vol = ws.vol.data();
    walls.vx = ws.zero.data(), walls.vy = ws.zero.data();
    walls.Sxx = ws.Sxx.data(), walls.Syy = ws.Syy.data(), walls.Sxy = ws.Sxy.data();
    walls.floor_tangential = ws.floor_tangential.data(),
    walls.floor_normal = ws.floor_normal.data();
    // the platen: its prescribed stress, its velocity (docs/coupling.md)
    const auto& pl = platen_;
    const auto& ps = platen_scratch_;
    SoilSourceView platen;
    platen.x = pl.x.data(), platen.y = pl.y.data(), platen.m = ps.mass.data();
    platen.rho = ps.rho.data(), platen.vol = ps.vol.data();
    platen.vx = ps.vx.data(), platen.vy = ps.vy.data();
    platen.Sxx = ps.Sxx.data(), platen.Syy = ps.Syy.data(), platen.Sxy = ps.Sxy.data();
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
    const double g = -gravity_y_, gx = gravity_x_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const double load = surcharge_factor(time);
    const double inv_dt = 1.0 / params_.numerics.dt, mu = floor_mu_;
#pragma omp parallel
    {
        const ThreadSplit::Busy busy(split_);
        RowRangesByCell soil_rows(cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = cells_.keys.data();
        for (const long i : split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            const RowRanges& rows = soil_rows.around(cell_of[i], x, y);
            // the target as the wall and platen sources see it (no hourglass, no delta term)
            SoilRateTarget t;
            t.x = x, t.y = y, t.vx = scratch_.vx[i], t.vy = scratch_.vy[i], t.rho = scratch_.rho[i];
            t.Sxx = scratch_.Sxx[i], t.Syy = scratch_.Syy[i], t.Sxy = scratch_.Sxy[i];
            const auto a = [&] {
                if constexpr (std::is_same_v<Real, float>) {
                    SoilRateTargetT<float> tf;
                    tf.x = scratch_.xf[i], tf.y = scratch_.yf[i];
                    tf.vx = scratch_.vxf[i], tf.vy = scratch_.vyf[i], tf.rho = scratch_.rhof[i];
                    tf.Sxx = scratch_.Sxxf[i], tf.Syy = scratch_.Syyf[i], tf.Sxy = scratch_.Sxyf[i];
                    tf.rho_dev = scratch_.rho_devf[i];
                    return gather(
                        rows, SoilRateEval<true, false, false, float>{constants_f_, soil_f, tf});
                } else {
                    SoilRateTarget ts = t;
                    ts.Lxx = scratch_.Lxx[i], ts.Lxy = scratch_.Lxy[i];
                    ts.Lyx = scratch_.Lyx[i], ts.Lyy = scratch_.Lyy[i];
                    ts.rho_dev = scratch_.rho[i];
                    return gather(rows, SoilRateEval<true, false, Hourglass>{constants_, soil, ts});
                }
            }();
            const auto b = gather(
                wall_rows.around(cell_of[i], x, y),
                SoilRateEval<false, true, false, double, CoulombFloor>{constants_, walls, t});
            using Sum = SoilRateSum;
            // buoyancy -(1/rho~_s) grad p (zero without water), and any surcharge
            s.ax[i] = a.total(Sum::StressX) + b.total(Sum::StressX) + b.total(Sum::RepulsionX) -
                      inv_rho_s * gp.x[i];
            s.ay[i] = a.total(Sum::StressY) + b.total(Sum::StressY) + b.total(Sum::RepulsionY) - g -
                      inv_rho_s * gp.y[i] + load * s.load_ay[i];
            s.drho[i] = a.total(Sum::Continuity) + b.total(Sum::Continuity) +
                        delta_coeff_ * a.total(Sum::Delta);
            if (with_platen) {
                const auto c = gather(platen_cells_.rows_around(grid_, x, y),
                                      SoilRateEval<false, false>{constants_, platen, t});
                s.ax[i] += c.total(Sum::StressX);
                s.ay[i] += c.total(Sum::StressY);
                s.drho[i] += c.total(Sum::Continuity);
                platen_force_y_[i] = s.mass[i] * c.total(Sum::StressY);
            }
            if (gx != 0) s.ax[i] += gx; // an incline's gravity along the floor
            if constexpr (CoulombFloor) {
                // the floor's force on the particle (docs/formulation.md, "Coulomb floor"):
                // normal to it the pair sums' push, never a pull; along it, in place of the
                // pair sums', the traction that stops the particle's half-step velocity
                // within the step, at most tan(delta) times the normal one
                const double other = s.ax[i] - b.total(Sum::FloorX);
                const double stop = -(other + s.vx[i] * inv_dt);
                const double normal = std::max(b.total(Sum::FloorY), 0.0);
                const double limit = mu * normal;
                s.ax[i] = other + std::clamp(stop, -limit, limit);
                s.ay[i] += normal - b.total(Sum::FloorY);
            }
        }
    }
    split_.rebalance();
}

void SoilPhase::smooth_stress() {
    const PassTimer pass(timings_, "soil_smooth_stress");
    auto& s = particles_;
    const SmoothingForm form = params_.soil.stress_smoothing;
    // the linear form's correction is at most the dry bulk weight over a support radius
    const double max_correction =
        params_.soil.volume_fraction * params_.soil.density * gravity_ * kernel_.support;
    const auto& w = walls_;
    const auto& pl = platen_;
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    for (const long i : split_.range(n)) {
        const double x = s.x[i], y = s.y[i];
        const auto a = gather(cells_.rows_around(grid_, x, y),
                              StressSmoothingEval{kernel_, s.x.data(), s.y.data(),
                                                  scratch_.vol.data(), s.sxx.data(), s.syy.data(),
                                                  s.sxy.data(), s.szz.data(), x, y});
        // walls carry the geostatically extrapolated stress, so the floor is no edge
        const auto b =
            gather(wall_cells_.rows_around(grid_, x, y),
                   StressSmoothingEval{kernel_, w.x.data(), w.y.data(), wall_scratch_.vol.data(),
                                       wall_scratch_.sxx.data(), wall_scratch_.syy.data(),
                                       wall_scratch_.sxy.data(), wall_scratch_.szz.data(), x, y});
        double sums[StressSmoothingEval::kSums];
        for (int k = 0; k < StressSmoothingEval::kSums; ++k)
            sums[k] = a.total(k) + b.total(k);
        if (with_platen) { // the platen's prescribed stress, as the walls' extrapolated one
            const auto c = gather(
                platen_cells_.rows_around(grid_, x, y),
                StressSmoothingEval{kernel_, pl.x.data(), pl.y.data(), platen_scratch_.vol.data(),
                                    platen_scratch_.sxx.data(), platen_scratch_.syy.data(),
                                    platen_scratch_.sxy.data(), platen_scratch_.szz.data(), x, y});
            for (int k = 0; k < StressSmoothingEval::kSums; ++k)
                sums[k] += c.total(k);
        }
        Stress t = smoothed_stress(sums, form, max_correction);
        return_map(model_, t);
        scratch_.smooth[0][i] = t.xx;
        scratch_.smooth[1][i] = t.yy;
        scratch_.smooth[2][i] = t.xy;
        scratch_.smooth[3][i] = t.zz;
    }
#pragma omp parallel
    for (const long i : split_.range(n)) {
        s.sxx[i] = scratch_.smooth[0][i];
        s.syy[i] = scratch_.smooth[1][i];
        s.sxy[i] = scratch_.smooth[2][i];
        s.szz[i] = scratch_.smooth[3][i];
    }
}

} // namespace mixsph
