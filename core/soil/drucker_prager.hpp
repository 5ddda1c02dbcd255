#pragma once
// Elastic-perfectly plastic Drucker-Prager soil, paper Eqs. (6)-(16) (docs/formulation.md "Soil")
// and the return mapping of Bui et al. (2008). Plane strain; stress tension positive; the four
// components xx, yy, xy, zz. Pure functions of a stress and a velocity gradient.
#include "core/params.hpp"

#include <cmath>

namespace mixsph {

struct Stress {
    double xx = 0, yy = 0, xy = 0, zz = 0;
    double I1() const { return xx + yy + zz; }
    /// J2 of the deviator: (s:s)/2.
    double J2() const {
        const double m = I1() / 3.0;
        const double sx = xx - m, sy = yy - m, sz = zz - m;
        return 0.5 * (sx * sx + sy * sy + sz * sz) + xy * xy;
    }
};

/// Shear and bulk moduli of an isotropic elastic solid from E and nu, Pa.
inline double shear_modulus(double youngs_modulus, double poisson) {
    return youngs_modulus / (2.0 * (1.0 + poisson));
}
inline double bulk_modulus(double youngs_modulus, double poisson) {
    return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson));
}

struct DruckerPrager {
    double G = 0, K = 0; ///< shear and bulk moduli, Pa
    double alpha = 0;    ///< alpha_theta = tan(theta) / sqrt(9 + 12 tan^2 theta)  (paper Eq. (7))
    double kc = 0;       ///< 3 c / sqrt(9 + 12 tan^2 theta)
    double b = 0;        ///< flow-rule coefficient: alpha (associated) or 3 sin(psi)

    static DruckerPrager from_material(double youngs_modulus, double poisson, double friction_deg,
                                       double cohesion, FlowRule rule, double dilatancy_deg) {
        DruckerPrager d;
        d.G = shear_modulus(youngs_modulus, poisson);
        d.K = bulk_modulus(youngs_modulus, poisson);
        const double t = std::tan(friction_deg * M_PI / 180.0);
        const double root = std::sqrt(9.0 + 12.0 * t * t);
        d.alpha = t / root;
        d.kc = 3.0 * cohesion / root;
        d.b = rule == FlowRule::Associated ? d.alpha : 3.0 * std::sin(dilatancy_deg * M_PI / 180.0);
        return d;
    }

    /// F = sqrt(J2) + alpha I1 - kc  (paper Eq. (6)); F <= 0 is admissible.
    double yield(const Stress& s) const { return std::sqrt(s.J2()) + alpha * s.I1() - kc; }
};

/// Velocity gradient L_ab = dv_a/dx_b in the plane.
struct VelocityGradient {
    double xx = 0, xy = 0, yx = 0, yy = 0;
};

struct StressRate {
    Stress rate;
    double plastic_multiplier_rate = 0; ///< lambda-dot (0 when elastic)
};

/// Jaumann stress rate (paper Eqs. (11)-(15)), one code path for both flow rules:
/// sigma. = sigma.omega^T + omega.sigma + 2G e. + K eps_v I - lambda. (3 K b I + G/sqrt(J2) s).
/// The plastic part applies when the stress is on the yield surface and lambda. > 0.
inline StressRate stress_rate(const DruckerPrager& m, const Stress& s, const VelocityGradient& L) {
    const double exx = L.xx, eyy = L.yy, exy = 0.5 * (L.xy + L.yx);
    const double w = 0.5 * (L.xy - L.yx); // spin omega_xy
    const double ev = exx + eyy;          // eps_zz = 0 (plane strain)
    const double third = ev / 3.0;
    StressRate out;
    Stress& r = out.rate;
    // rotation (Jaumann)
    r.xx = 2.0 * w * s.xy;
    r.yy = -2.0 * w * s.xy;
    r.xy = w * (s.yy - s.xx);
    r.zz = 0.0;
    // elastic
    r.xx += 2.0 * m.G * (exx - third) + m.K * ev;
    r.yy += 2.0 * m.G * (eyy - third) + m.K * ev;
    r.xy += 2.0 * m.G * exy;
    r.zz += 2.0 * m.G * (0.0 - third) + m.K * ev;
    // plastic, on the yield surface only
    const double J2 = s.J2();
    const double scale = std::abs(m.alpha * s.I1()) + m.kc + 1e-30;
    if (J2 > 0.0 && m.yield(s) > -1e-9 * scale) {
        const double sq = std::sqrt(J2);
        const double mean = s.I1() / 3.0;
        const double sx = s.xx - mean, sy = s.yy - mean, sz = s.zz - mean;
        const double s_eps = sx * exx + sy * eyy + 2.0 * s.xy * exy; // s : eps. (eps_zz = 0)
        const double lam =
            (3.0 * m.alpha * m.K * ev + (m.G / sq) * s_eps) / (9.0 * m.alpha * m.b * m.K + m.G);
        if (lam > 0.0) {
            const double iso = 3.0 * m.K * m.b, dev = m.G / sq;
            r.xx -= lam * (iso + dev * sx);
            r.yy -= lam * (iso + dev * sy);
            r.zz -= lam * (iso + dev * sz);
            r.xy -= lam * dev * s.xy;
            out.plastic_multiplier_rate = lam;
        }
    }
    return out;
}

/// Return mapping of Bui et al. (2008): tension cut-off, then scaling of the deviator
/// back onto the yield surface. Written with selects rather than branches, and by
/// value, so that the soil's kick and prediction loops vectorise around it.
inline Stress returned_to_yield(const DruckerPrager& m, const Stress& s) {
    // 1. tension cut-off: move the apex back, shifting the normal components
    const double I1_trial = s.xx + s.yy + s.zz;
    const bool cut = m.alpha > 0.0 && -m.alpha * I1_trial + m.kc < 0.0;
    const double shift = cut ? (I1_trial - m.kc / m.alpha) / 3.0 : 0.0;
    const double xx = s.xx - shift, yy = s.yy - shift, zz = s.zz - shift;
    // 2. scale the deviator by r = (-alpha I1 + kc) / sqrt(J2)
    const double I1 = xx + yy + zz;
    const double mean = I1 / 3.0;
    const double sx = xx - mean, sy = yy - mean, sz = zz - mean;
    const double J2 = 0.5 * (sx * sx + sy * sy + sz * sz) + s.xy * s.xy;
    const double limit = -m.alpha * I1 + m.kc;
    const double root = std::sqrt(J2);
    const bool scale = J2 > 0.0 && root > limit;
    const double r = scale ? limit / root : 1.0;
    if (!scale) return {xx, yy, s.xy, zz};
    return {mean + r * sx, mean + r * sy, s.xy * r, mean + r * sz};
}

/// The same in place; true when the stress was changed.
inline bool return_map(const DruckerPrager& m, Stress& s) {
    const Stress r = returned_to_yield(m, s);
    const bool changed = r.xx != s.xx || r.yy != s.yy || r.xy != s.xy || r.zz != s.zz;
    s = r;
    return changed;
}

/// Dilatancy angle of the critical-state option (paper Eqs. (21)-(23)):
/// tan psi = K3 (phi_s - phi_eq); returns the flow-rule coefficient b = 3 sin psi.
inline double critical_state_flow_coefficient(double phi_s, double k3, double phi_eq) {
    const double t = k3 * (phi_s - phi_eq);
    return 3.0 * t / std::sqrt(1.0 + t * t);
}

} // namespace mixsph
