#pragma once
// Pair terms shared by the water and the soil evaluators (docs/formulation.md
// "Artificial viscosity", "Repulsive force"):
//   Pi_ab = (-alpha c mu_ab + beta mu_ab^2) / rho_bar_ab  if v_ab . r_ab < 0, else 0,
//           mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2)      (Monaghan)
//   f_ab  = D ((r0 / r)^12 - (r0 / r)^4) r_ab / r^2      for r < r0, else 0
// the second the paper's repulsive wall force.
#include "core/sph/pair_loop.hpp"

namespace mixsph {

/// The constants both phases' rate evaluators share: what `pair_flow` and the wall
/// repulsion read. Each phase's constants extend it.
template <class Real> struct PairConstantsT {
    KernelFor<Real> kernel;
    Real h = 0, eta2 = 0; ///< eta2 = 0.01 h^2
    Real artificial_viscosity_alpha = 0, artificial_viscosity_beta = 0, sound_speed = 0;
    Real repulsion_D = 0, repulsion_r0 = 0;

    /// These constants in another arithmetic type, into o's shared part.
    template <class To> void convert_into(PairConstantsT<To>& o) const {
        o.kernel = decltype(o.kernel)(kernel);
        const auto f = [](Real v) { return static_cast<To>(v); };
        o.h = f(h), o.eta2 = f(eta2), o.artificial_viscosity_alpha = f(artificial_viscosity_alpha),
        o.artificial_viscosity_beta = f(artificial_viscosity_beta);
        o.sound_speed = f(sound_speed);
        o.repulsion_D = f(repulsion_D), o.repulsion_r0 = f(repulsion_r0);
    }
};

/// Monaghan artificial viscosity Pi_ab for approaching pairs (v.r < 0), with
/// mu = h v.r / (r^2 + eta^2) and rho_bar = (rho_a + rho_b) / 2. `inv_r2e` is
/// 1 / (r^2 + eta^2) and `inv_rho_bar` 2 / (rho_a + rho_b), precomputed by the caller
/// from one division.
template <class Real>
inline Real artificial_viscosity(Real vr, Real h, Real alpha, Real beta, Real c, Real inv_r2e,
                                 Real inv_rho_bar) {
    const Real mu = h * vr * inv_r2e;
    return vr < Real(0) ? (-alpha * c * mu + beta * mu * mu) * inv_rho_bar : Real(0);
}

/// What both phases' rate evaluators need of a pair's relative motion, from one
/// division: v_ab . r_ab, 1 / (r^2 + eta^2) and the artificial viscosity Pi_ab.
/// `Constants` provides h, eta2, artificial_viscosity_alpha, artificial_viscosity_beta and
/// sound_speed, of type Real.
template <class Real> struct PairFlowT { Real vr, inv_r2e, pi; };
using PairFlow = PairFlowT<double>;

template <class Real, class Constants>
inline PairFlowT<Real> pair_flow(const PairGeometryT<Real>& g, Real vx, Real vy, Real rho_a,
                                 Real rho_b, const Constants& c) {
    PairFlowT<Real> f;
    f.vr = vx * g.rx + vy * g.ry;
    // one division per pair: inv = 1 / ((r^2 + eta^2)(rho_a + rho_b))
    const Real inv = Real(1) / ((g.r2 + c.eta2) * (rho_a + rho_b));
    f.inv_r2e = inv * (rho_a + rho_b);
    f.pi =
        artificial_viscosity(f.vr, c.h, c.artificial_viscosity_alpha, c.artificial_viscosity_beta,
                             c.sound_speed, f.inv_r2e, Real(2) * inv * (g.r2 + c.eta2));
    return f;
}

/// Repulsive force per unit mass D[(r0/r)^12 - (r0/r)^4] r_vec / r^2 for r < r0, as a
/// factor of (rx, ry); zero outside r0 or for an invalid lane. In double only: for
/// r = 1e-3 r0, (r0/r)^12 is 1e36, at the edge of float's range.
inline double wall_repulsion(const PairGeometry& g, bool valid, double D, double r0) {
    const double on = (valid && g.r2 < r0 * r0) ? 1.0 : 0.0;
    const double rr = g.r > 1e-3 * r0 ? g.r : 1e-3 * r0;
    const double q = r0 / rr;
    const double q4 = q * q * q * q;
    return on * D * (q4 * q4 * q4 - q4) / (rr * rr);
}

} // namespace mixsph
