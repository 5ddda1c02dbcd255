// The soil passes of Simulation (FORMULATION.md §4, §6): wall extrapolation, velocity
// gradient, constitutive update, rates, and the soil's part of the kick-drift-kick.
#include "core/coupling_terms.hpp"
#include "core/simulation.hpp"
#include "core/stress_smoothing.hpp"
#include "core/velocity_gradient.hpp"

#include <cmath>
#include <type_traits>

namespace mixsph {

// Every soil loop runs on the soil's split (core/thread_split.hpp): contiguous ranges,
// so that each thread keeps the lines its core wrote (docs/performance.md, session 8),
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

void Simulation::soil_kick(double half_dt) {
    auto& s = state_.soil;
    const DruckerPrager model = soil_model_;
    const ThreadSplit::Range part = soil_split_.range(static_cast<long>(s.n));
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
}

void Simulation::soil_predict(double half_dt) {
    const auto& s = state_.soil;
    const DruckerPrager model = soil_model_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const ThreadSplit::Range part = soil_split_.range(static_cast<long>(s.n));
    const double *vx = s.vx.data(), *vy = s.vy.data(), *rho0 = s.rho.data(), *mass = s.mass.data();
    const double *ax = s.ax.data(), *ay = s.ay.data(), *drho = s.drho.data();
    const StressStep stress(s);
    double *pvx = ssc_.vx.data(), *pvy = ssc_.vy.data(), *prho = ssc_.rho.data();
    double *psxx = ssc_.sxx.data(), *psyy = ssc_.syy.data(), *psxy = ssc_.sxy.data();
    double *pszz = ssc_.szz.data(), *vol = ssc_.vol.data(), *Sxx = ssc_.Sxx.data();
    double *Syy = ssc_.Syy.data(), *Sxy = ssc_.Sxy.data();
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
}

bool Simulation::soil_pairs_single() const {
    // the hourglass term reads the velocity gradients in double: that pass stays double
    return params_.soil.pair_precision == PairPrecision::Single &&
           !(soil_constants_.hourglass_mu > 0);
}

void Simulation::soil_mirrors() {
    const PassTimer pass(timings_, "soil_mirrors");
    const auto& s = state_.soil;
    const double rho0 = params_.soil.volume_fraction * params_.soil.density;
    const auto f = [](double v) { return static_cast<float>(v); };
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    for (const long i : soil_split_.range(n)) {
        // a pure function of the double state (FORMULATION.md §8)
        ssc_.xf[i] = f(s.x[i]);
        ssc_.yf[i] = f(s.y[i]);
        ssc_.mf[i] = f(s.mass[i]);
        ssc_.rhof[i] = f(ssc_.rho[i]);
        ssc_.rho_devf[i] = f(ssc_.rho[i] - rho0);
        ssc_.volf[i] = f(ssc_.vol[i]);
        ssc_.vxf[i] = f(ssc_.vx[i]);
        ssc_.vyf[i] = f(ssc_.vy[i]);
        ssc_.Sxxf[i] = f(ssc_.Sxx[i]);
        ssc_.Syyf[i] = f(ssc_.Syy[i]);
        ssc_.Sxyf[i] = f(ssc_.Sxy[i]);
    }
}

WallSoilExtrapolationEval Simulation::soil_extrapolation_at(double x, double y) const {
    const auto& s = state_.soil;
    return {kernel_,
            s.x.data(),
            s.y.data(),
            ssc_.rho.data(),
            ssc_.sxx.data(),
            ssc_.syy.data(),
            ssc_.sxy.data(),
            ssc_.szz.data(),
            ssc_.vx.data(),
            ssc_.vy.data(),
            x,
            y,
            0.0,
            -gravity_};
}

void Simulation::soil_wall_extrapolation() {
    const PassTimer pass(timings_, "soil_wall_extrapolation");
    const auto& w = state_.walls;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const bool floor_rough = params_.soil.floor == SoilFloor::Rough;
    const bool side_rough = params_.soil.side_walls == WallSlip::NoSlip;
    const double rho_default = params_.soil.volume_fraction * params_.soil.density;
    const long n = static_cast<long>(w.n);
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) {
        const auto ev = soil_extrapolation_at(w.x[k], w.y[k]);
        const auto acc = gather(soil_cells_.rows_around(grid_, w.x[k], w.y[k]), ev);
        const double sw = acc.total(0);
        double rho = rho_default, sxx = 0, syy = 0, sxy = 0, szz = 0, vx = 0, vy = 0;
        if (sw > 1e-12 * kernel_.alpha_d) {
            rho = acc.total(1) / sw;
            const double xx = acc.total(2) / sw, yy = acc.total(3) / sw, zz = acc.total(8) / sw;
            // geostatic term, as Adami's hydrostatic one: d sigma_yy = -(rho~_s - rho~_w) g . r
            // below the still water level, -rho~_s g . r above it; the normal stresses in
            // the plane and out of it follow in their local ratio
            const double dyy = -params_.soil_effective_density_at(w.y[k]) * acc.total(5) / sw;
            syy = yy + dyy;
            sxx = xx + (yy < 0.0 ? xx / yy : 0.0) * dyy;
            szz = zz + (yy < 0.0 ? zz / yy : 0.0) * dyy;
            // a wall mirrors the soil's velocity normal to it (so that the soil's strain rate
            // sees it confine); a rough wall mirrors the tangential part too, a smooth one
            // copies it, and mirrors the shear stress, so that it carries none
            const bool side = w.nx_out[k] != 0, below = w.ny_out[k] < 0;
            sxy = acc.total(4) / sw;
            if (side && !side_rough) sxy = -sxy;
            if (below && !floor_rough) sxy = -sxy;
            vx = (side || (below && floor_rough) ? -1.0 : 1.0) * acc.total(6) / sw;
            vy = (below || (side && side_rough) ? -1.0 : 1.0) * acc.total(7) / sw;
        }
        wssc_.rho[k] = rho;
        wssc_.mass[k] = rho * wssc_.vol[k];
        wssc_.sxx[k] = sxx;
        wssc_.syy[k] = syy;
        wssc_.sxy[k] = sxy;
        wssc_.szz[k] = szz;
        const double f = rho * inv_rho_s / (rho * rho);
        wssc_.Sxx[k] = f * sxx;
        wssc_.Syy[k] = f * syy;
        wssc_.Sxy[k] = f * sxy;
        wssc_.vx[k] = vx;
        wssc_.vy[k] = vy;
    }
}

void Simulation::soil_velocity_gradient() {
    const PassTimer pass(timings_, "soil_velocity_gradient");
    const auto& s = state_.soil;
    const auto& w = state_.walls;
    const VelocitySourceView soil{s.x.data(), s.y.data(), ssc_.vol.data(), ssc_.vx.data(),
                                  ssc_.vy.data()};
    const VelocitySourceView walls{w.x.data(), w.y.data(), wssc_.vol.data(), wssc_.vx.data(),
                                   wssc_.vy.data()};
    const auto& pl = state_.platen;
    const VelocitySourceView platen{pl.x.data(), pl.y.data(), psc_.vol.data(), psc_.vx.data(),
                                    psc_.vy.data()};
    const VelocitySourceViewF soil_f{ssc_.xf.data(), ssc_.yf.data(), ssc_.volf.data(),
                                     ssc_.vxf.data(), ssc_.vyf.data()};
    const KernelFor<float> kernel_f(kernel_);
    const bool single = soil_pairs_single();
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    {
        RowRangesByCell soil_rows(soil_cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = soil_cells_.keys.data();
        for (const long i : soil_split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            const RowRanges& rows = soil_rows.around(cell_of[i], x, y);
            double L[4];
            if (single) {
                const auto a =
                    gather(rows, VelocityGradientEvalF{kernel_f, soil_f, ssc_.xf[i], ssc_.yf[i],
                                                       ssc_.vxf[i], ssc_.vyf[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] = a.total(k);
            } else {
                const auto a =
                    gather(rows, VelocityGradientEval{kernel_, soil, x, y, ssc_.vx[i], ssc_.vy[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] = a.total(k);
            }
            const auto b =
                gather(wall_rows.around(cell_of[i], x, y),
                       VelocityGradientEval{kernel_, walls, x, y, ssc_.vx[i], ssc_.vy[i]});
            for (int k = 0; k < 4; ++k)
                L[k] += b.total(k);
            if (with_platen) {
                const auto c =
                    gather(platen_cells_.rows_around(grid_, x, y),
                           VelocityGradientEval{kernel_, platen, x, y, ssc_.vx[i], ssc_.vy[i]});
                for (int k = 0; k < 4; ++k)
                    L[k] += c.total(k);
            }
            ssc_.Lxx[i] = L[0];
            ssc_.Lxy[i] = L[1];
            ssc_.Lyx[i] = L[2];
            ssc_.Lyy[i] = L[3];
        }
    }
}

void Simulation::soil_stress_rates() {
    const PassTimer pass(timings_, "soil_stress_rates");
    auto& s = state_.soil;
    const long n = static_cast<long>(s.n);
    const double inv_sqrt3 = 1.0 / std::sqrt(3.0);
    const SoilParams& sp = params_.soil;
    const double inv_rho_s = 1.0 / sp.density;
#pragma omp parallel
    for (const long i : soil_split_.range(n)) {
        const Stress t{ssc_.sxx[i], ssc_.syy[i], ssc_.sxy[i], ssc_.szz[i]};
        DruckerPrager model = soil_model_;
        if (sp.dilatancy_model == DilatancyModel::CriticalState)
            model.b = critical_state_flow_coefficient(ssc_.rho[i] * inv_rho_s, sp.critical_state_k3,
                                                      sp.critical_state_phi_eq);
        const StressRate r =
            stress_rate(model, t, {ssc_.Lxx[i], ssc_.Lxy[i], ssc_.Lyx[i], ssc_.Lyy[i]});
        s.dsxx[i] = r.rate.xx;
        s.dsyy[i] = r.rate.yy;
        s.dsxy[i] = r.rate.xy;
        s.dszz[i] = r.rate.zz;
        // equivalent plastic strain rate of the flow lambda. dH/dsigma: deviatoric part lambda. s /
        // (2 sqrt J2)
        s.deps_p[i] = r.plastic_multiplier_rate * inv_sqrt3;
    }
}

void Simulation::soil_rates() {
    const PassTimer pass(timings_, "soil_rates");
    if (soil_constants_.hourglass_mu > 0)
        soil_rates_with<true, double>();
    else if (soil_pairs_single())
        soil_rates_with<false, float>();
    else
        soil_rates_with<false, double>();
}

template <bool Hourglass, class Real> void Simulation::soil_rates_with() {
    auto& s = state_.soil;
    const auto& w = state_.walls;
    const SoilSourceView soil{s.x.data(),      s.y.data(),      s.mass.data(),   ssc_.rho.data(),
                              ssc_.vol.data(), ssc_.vx.data(),  ssc_.vy.data(),  ssc_.Sxx.data(),
                              ssc_.Syy.data(), ssc_.Sxy.data(), ssc_.Lxx.data(), ssc_.Lxy.data(),
                              ssc_.Lyx.data(), ssc_.Lyy.data(), ssc_.rho.data()};
    const SoilSourceViewT<float> soil_f{
        ssc_.xf.data(),  ssc_.yf.data(),  ssc_.mf.data(),   ssc_.rhof.data(), ssc_.volf.data(),
        ssc_.vxf.data(), ssc_.vyf.data(), ssc_.Sxxf.data(), ssc_.Syyf.data(), ssc_.Sxyf.data(),
        nullptr,         nullptr,         nullptr,          nullptr,          ssc_.rho_devf.data()};
    // walls: their own (zero) velocity for continuity and AV; stress extrapolated; no
    // hourglass term (they carry no velocity gradient)
    const SoilSourceView walls{
        w.x.data(),        w.y.data(),        wssc_.mass.data(), wssc_.rho.data(), wssc_.vol.data(),
        wssc_.zero.data(), wssc_.zero.data(), wssc_.Sxx.data(),  wssc_.Syy.data(), wssc_.Sxy.data(),
        nullptr,           nullptr,           nullptr,           nullptr};
    // the platen: its prescribed stress, its velocity (docs/coupling.md)
    const auto& pl = state_.platen;
    const SoilSourceView platen{pl.x.data(),     pl.y.data(),     psc_.mass.data(), psc_.rho.data(),
                                psc_.vol.data(), psc_.vx.data(),  psc_.vy.data(),   psc_.Sxx.data(),
                                psc_.Syy.data(), psc_.Sxy.data(), nullptr,          nullptr,
                                nullptr,         nullptr};
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
    const double g = gravity_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const double load = surcharge_factor_at_rates();
#pragma omp parallel
    {
        const ThreadSplit::Busy busy(soil_split_);
        RowRangesByCell soil_rows(soil_cells_, grid_), wall_rows(wall_cells_, grid_);
        const int* cell_of = soil_cells_.keys.data();
        for (const long i : soil_split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            const RowRanges& rows = soil_rows.around(cell_of[i], x, y);
            const auto a = [&] {
                if constexpr (std::is_same_v<Real, float>)
                    return gather(rows, SoilRateEval<true, false, false, float>{
                                            soil_constants_f_, soil_f, ssc_.xf[i], ssc_.yf[i],
                                            ssc_.vxf[i], ssc_.vyf[i], ssc_.rhof[i], ssc_.Sxxf[i],
                                            ssc_.Syyf[i], ssc_.Sxyf[i], 0.0f, 0.0f, 0.0f, 0.0f,
                                            ssc_.rho_devf[i]});
                else
                    return gather(rows, SoilRateEval<true, false, Hourglass>{
                                            soil_constants_, soil, x, y, ssc_.vx[i], ssc_.vy[i],
                                            ssc_.rho[i], ssc_.Sxx[i], ssc_.Syy[i], ssc_.Sxy[i],
                                            ssc_.Lxx[i], ssc_.Lxy[i], ssc_.Lyx[i], ssc_.Lyy[i],
                                            ssc_.rho[i]});
            }();
            const auto b = gather(wall_rows.around(cell_of[i], x, y),
                                  SoilRateEval<false, true>{soil_constants_, walls, x, y,
                                                            ssc_.vx[i], ssc_.vy[i], ssc_.rho[i],
                                                            ssc_.Sxx[i], ssc_.Syy[i], ssc_.Sxy[i]});
            // buoyancy -(1/rho~_s) grad p (zero without water), and any surcharge
            s.ax[i] = a.total(0) + b.total(0) + b.total(4) - inv_rho_s * ssc_.gpx[i];
            s.ay[i] = a.total(1) + b.total(1) + b.total(5) - g - inv_rho_s * ssc_.gpy[i] +
                      load * s.load_ay[i];
            s.drho[i] = a.total(2) + b.total(2) + soil_delta_coeff_ * a.total(3);
            if (with_platen) {
                const auto c = gather(platen_cells_.rows_around(grid_, x, y),
                                      SoilRateEval<false, false>{
                                          soil_constants_, platen, x, y, ssc_.vx[i], ssc_.vy[i],
                                          ssc_.rho[i], ssc_.Sxx[i], ssc_.Syy[i], ssc_.Sxy[i]});
                s.ax[i] += c.total(0);
                s.ay[i] += c.total(1);
                s.drho[i] += c.total(2);
                platen_fy_[i] = s.mass[i] * c.total(1);
            }
        }
    }
    soil_split_.rebalance();
}

void Simulation::soil_smooth_stress() {
    const PassTimer pass(timings_, "soil_smooth_stress");
    auto& s = state_.soil;
    const SmoothingForm form = params_.soil.stress_smoothing;
    // the linear form's correction is at most the dry bulk weight over a support radius
    const double max_correction =
        params_.soil.volume_fraction * params_.soil.density * gravity_ * kernel_.support;
    const auto& w = state_.walls;
    const auto& pl = state_.platen;
    const bool with_platen = has_platen();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    for (const long i : soil_split_.range(n)) {
        const double x = s.x[i], y = s.y[i];
        const auto a = gather(soil_cells_.rows_around(grid_, x, y),
                              StressSmoothingEval{kernel_, s.x.data(), s.y.data(), ssc_.vol.data(),
                                                  s.sxx.data(), s.syy.data(), s.sxy.data(),
                                                  s.szz.data(), x, y});
        // walls carry the geostatically extrapolated stress, so the floor is no edge
        const auto b = gather(wall_cells_.rows_around(grid_, x, y),
                              StressSmoothingEval{kernel_, w.x.data(), w.y.data(), wssc_.vol.data(),
                                                  wssc_.sxx.data(), wssc_.syy.data(),
                                                  wssc_.sxy.data(), wssc_.szz.data(), x, y});
        double sums[StressSmoothingEval::kSums];
        for (int k = 0; k < StressSmoothingEval::kSums; ++k)
            sums[k] = a.total(k) + b.total(k);
        if (with_platen) { // the platen's prescribed stress, as the walls' extrapolated one
            const auto c =
                gather(platen_cells_.rows_around(grid_, x, y),
                       StressSmoothingEval{kernel_, pl.x.data(), pl.y.data(), psc_.vol.data(),
                                           psc_.sxx.data(), psc_.syy.data(), psc_.sxy.data(),
                                           psc_.szz.data(), x, y});
            for (int k = 0; k < StressSmoothingEval::kSums; ++k)
                sums[k] += c.total(k);
        }
        Stress t = smoothed_stress(sums, form, max_correction);
        return_map(soil_model_, t);
        ssc_.smooth[0][i] = t.xx;
        ssc_.smooth[1][i] = t.yy;
        ssc_.smooth[2][i] = t.xy;
        ssc_.smooth[3][i] = t.zz;
    }
#pragma omp parallel
    for (const long i : soil_split_.range(n)) {
        s.sxx[i] = ssc_.smooth[0][i];
        s.syy[i] = ssc_.smooth[1][i];
        s.sxy[i] = ssc_.smooth[2][i];
        s.szz[i] = ssc_.smooth[3][i];
    }
}

} // namespace mixsph
