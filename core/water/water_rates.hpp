#pragma once
// The water's continuity and momentum, one fused pair evaluator: one neighbour pass
// feeds d(rho)/dt and dv/dt, for water and wall sources alike (docs/formulation.md
// "Continuity and density diffusion", "Water momentum"; Wang et al. (2017) Eq. (18)
// without the drag, which is a separate implicit step):
//
//   d rho_a/dt = sum_b m_b v_ab . grad_a W_ab
//              + 2 delta h c_f phi_a sum_b V_b (d_a - d_b) r_ab . grad_a W_ab / (r_ab^2 + eta^2)
//   dv_a/dt    = -phi_a sum_b m_b ((p_a + p_b) / (rho_a rho_b) + Pi_ab) grad_a W_ab
//              + sum_b m_b (phi_a tau_a / rho_a^2 + phi_b tau_b / rho_b^2) . grad_a W_ab
//              + f_repulsion (wall sources) + g
//
// with d = rho~ - rho~^H(y) the intrinsic density's departure from hydrostatic, Pi_ab the
// artificial viscosity and tau the laminar stress (or, in the Morris form,
// mu sum_b m_b (phi_a + phi_b) / (rho_a rho_b) r_ab . grad W / (r^2 + eta^2) v_ab).
#include "core/params.hpp"
#include "core/sph/pair_terms.hpp"
#include "core/sph/velocity_gradient.hpp"
#include "core/water/density_gradient.hpp"

#include <type_traits>

namespace mixsph {

/// Read-only view of the particles a water particle interacts with, in the pass's
/// arithmetic type (float: the single-precision mirrors, docs/performance.md).
template <class Real> struct WaterSourceViewT {
    const Real *x = nullptr, *y = nullptr, *m = nullptr;
    const Real* rho = nullptr;      ///< partial density
    const Real* rho_dev = nullptr;  ///< intrinsic density minus its hydrostatic value (delta term)
    const Real* p_rho = nullptr;    ///< p / rho
    const Real* inv_rho = nullptr;  ///< 1 / rho
    const Real* phi_rho2 = nullptr; ///< phi / rho^2
    const Real* vol = nullptr;      ///< m / rho
    const Real *vx = nullptr, *vy = nullptr; ///< velocity for continuity and artificial viscosity
    const Real *txx = nullptr, *txy = nullptr, *tyy = nullptr;
    const Real *visc_vx = nullptr,
               *visc_vy = nullptr; ///< velocity the viscous term sees (walls: extrapolated)
    const Real* phi = nullptr;     ///< volume fraction
    /// renormalised gradient of rho_dev (DeltaGradient passes only; walls have none)
    const Real *Gx = nullptr, *Gy = nullptr;
};
using WaterSourceView = WaterSourceViewT<double>;

template <class Real> struct WaterRateConstantsT : PairConstantsT<Real> {
    Real delta_coeff = 0; ///< 2 delta h c_f
    Real viscosity = 0;   ///< mu, for the Morris form

    /// The same constants in another arithmetic type.
    template <class To> WaterRateConstantsT<To> as() const {
        WaterRateConstantsT<To> o;
        this->convert_into(o);
        o.delta_coeff = static_cast<To>(delta_coeff);
        o.viscosity = static_cast<To>(viscosity);
        return o;
    }
};
using WaterRateConstants = WaterRateConstantsT<double>;

/// The sums of WaterRateEval, by name. The wall repulsion's (wall sources only) come last
/// of the fixed ones; then, WithGradient, the velocity gradient Lxx, Lxy, Lyx, Lyy of the
/// target (as VelocityGradientEval sums it), for the next step's viscous stress, from
/// WaterRateEval::kGradient; then, DeltaGradient, the density gradient's from
/// WaterRateEval::kDensityGradient.
struct WaterRateSum {
    enum : int {
        PressureX, ///< pressure and artificial viscosity, before the factor -phi_a
        PressureY,
        ViscousX,
        ViscousY,
        Continuity,
        Delta, ///< before the factor 2 delta h c_f phi_a
        RepulsionX,
        RepulsionY,
    };
};

/// The target particle a of a WaterRateEval, in the pass's arithmetic type.
template <class Real> struct WaterRateTargetT {
    Real x, y, vx, vy, rho, rho_dev;
    Real p_rho;          ///< p_a / rho_a
    Real inv_rho;        ///< 1 / rho_a
    Real sxx, sxy, syy;  ///< phi_a tau_a / rho_a^2 (VelocityGradient form)
    Real phi = 0;        ///< Morris form
    Real Gx = 0, Gy = 0; ///< DeltaGradient: the target's gradient of rho_dev
};

/// Real = float runs the same terms on float mirrors (water sources only: the wall
/// repulsion stays double).
/// DeltaGradient: the delta term's difference also less its linear part,
/// (G_a + G_b) . r_ab / 2 (water.delta_correction: gradient), with the gradients the
/// previous pass computed; and this pass's sums for the next one's (DensityGradientEvalT's
/// five, from kDensityGradient on).
template <bool WithDelta, bool WithRepulsion, ViscousForm Viscous = ViscousForm::VelocityGradient,
          bool WithGradient = false, class RealT = double, bool DeltaGradient = false>
struct WaterRateEval {
    using Real = RealT;
    static_assert(std::is_same_v<Real, double> || !WithRepulsion,
                  "the wall repulsion is evaluated in double");
    using Sum = WaterRateSum;
    WaterRateConstantsT<Real> c;
    WaterSourceViewT<Real> s;
    /// The target. A pass keeps one evaluator per thread, its constants and sources set
    /// once, and moves it from target to target by this member (built whole for each
    /// target, the two of the rates pass stored some 60 words a target).
    WaterRateTargetT<Real> a;
    /// Water sources carry no wall repulsion: two fewer accumulators (no adds of zero,
    /// fewer registers) for the pass that costs most.
    static constexpr int kGradient = WithRepulsion ? Sum::RepulsionY + 1 : Sum::Delta + 1;
    static constexpr int kDensityGradient = kGradient + (WithGradient ? 4 : 0);
    static constexpr int kSums = kDensityGradient + (DeltaGradient ? 5 : 0);
    Real& target_x() { return a.x; }
    bool outside(int j) const { return beyond_support(c.kernel, a.x, a.y, s.x[j], s.y[j]); }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(c.kernel, a.x, a.y, s.x[j], s.y[j], valid);
        const Real rb = s.rho[j];
        const PairFlowT<Real> fl = pair_flow(g, a.vx - s.vx[j], a.vy - s.vy[j], a.rho, rb, c);
        const Real vr = fl.vr, inv_r2e = fl.inv_r2e, pi_ab = fl.pi;
        const Real mF = s.m[j] * g.F;
        // (p_a + p_b) / (rho_a rho_b): with phi_a in front it vanishes for a uniform p
        // across a jump of phi, which p_a/rho_a^2 + p_b/rho_b^2 does not (docs/coupling.md)
        const Real pres = mF * (a.p_rho * s.inv_rho[j] + s.p_rho[j] * a.inv_rho + pi_ab);
        acc[Sum::PressureX][l] += pres * g.rx;
        acc[Sum::PressureY][l] += pres * g.ry;
        if constexpr (Viscous == ViscousForm::Morris) {
            // (r . grad W) / (r^2 + eta^2) = r^2 F / (r^2 + eta^2)
            const Real k =
                c.viscosity * mF * (a.phi + s.phi[j]) * a.inv_rho * s.inv_rho[j] * g.r2 * inv_r2e;
            acc[Sum::ViscousX][l] += k * (a.vx - s.visc_vx[j]);
            acc[Sum::ViscousY][l] += k * (a.vy - s.visc_vy[j]);
        } else {
            const Real fb = s.phi_rho2[j];
            const Real Txx = a.sxx + fb * s.txx[j], Txy = a.sxy + fb * s.txy[j],
                       Tyy = a.syy + fb * s.tyy[j];
            acc[Sum::ViscousX][l] += mF * (Txx * g.rx + Txy * g.ry);
            acc[Sum::ViscousY][l] += mF * (Txy * g.rx + Tyy * g.ry);
        }
        acc[Sum::Continuity][l] += mF * vr;
        if constexpr (WithDelta) {
            // (rho~_a - rho~_b) - (rho~h_a - rho~h_b), from the departures from hydrostatic
            Real drt = a.rho_dev - s.rho_dev[j];
            // less what the two gradients say of it: for a field quadratic across the
            // pair, exactly the difference (the midpoint rule)
            if constexpr (DeltaGradient) {
                drt -= Real(0.5) * ((a.Gx + s.Gx[j]) * g.rx + (a.Gy + s.Gy[j]) * g.ry);
                add_density_gradient(acc, kDensityGradient, l, s.vol[j] * g.F,
                                     s.rho_dev[j] - a.rho_dev, g.rx, g.ry);
            }
            acc[Sum::Delta][l] += s.vol[j] * drt * g.r2 * g.F * inv_r2e;
        }
        if constexpr (WithRepulsion) {
            const Real f = wall_repulsion(g, valid, c.repulsion_D, c.repulsion_r0);
            acc[Sum::RepulsionX][l] += f * g.rx;
            acc[Sum::RepulsionY][l] += f * g.ry;
        }
        if constexpr (WithGradient) {
            // the velocity-gradient pass's sums, on the pair geometry already at hand
            add_velocity_gradient(acc, kGradient, l, s.vol[j] * g.F, s.visc_vx[j] - a.vx,
                                  s.visc_vy[j] - a.vy, g.rx, g.ry);
        }
    }
};

} // namespace mixsph
