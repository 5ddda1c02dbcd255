#pragma once
// Tait equation of state on the intrinsic water density rho~ = rho / phi
// (docs/formulation.md "Equation of state"):
//   p = B ((rho~ / rho~_0)^gamma - 1),   B = rho~_0 c_f^2 / gamma
#include <cmath>

namespace mixsph {

struct TaitEOS {
    double rho0 = 1000; ///< reference intrinsic density, kg/m^3
    double gamma = 7;
    double B = 0; ///< rho0 c^2 / gamma, Pa
    double inv_rho0 = 0;
    double inv_gamma = 0;

    TaitEOS() = default;
    TaitEOS(double reference_density, double sound_speed, double exponent)
        : rho0(reference_density), gamma(exponent),
          B(reference_density * sound_speed * sound_speed / exponent),
          inv_rho0(1.0 / reference_density), inv_gamma(1.0 / exponent) {}

    double pressure(double intrinsic_density) const {
        return B * (std::pow(intrinsic_density * inv_rho0, gamma) - 1.0);
    }
    /// Inverse EOS; pressures at or below -B (cavitation) are clamped to a tiny density.
    double density(double p) const {
        const double arg = 1.0 + p / B;
        return rho0 * std::pow(arg > 1e-6 ? arg : 1e-6, inv_gamma);
    }
};

/// gamma = 7 is by far the common case; an integer power is ~10x cheaper than pow().
/// p for gamma = 7 as an integer power, branch-free (a loop over it vectorises).
inline double tait7_pressure(const TaitEOS& eos, double intrinsic_density) {
    const double r = intrinsic_density * eos.inv_rho0;
    const double r2 = r * r;
    return eos.B * (r2 * r2 * r2 * r - 1.0);
}

inline double tait_pressure_fast(const TaitEOS& eos, double intrinsic_density) {
    if (eos.gamma == 7.0) return tait7_pressure(eos, intrinsic_density);
    return eos.pressure(intrinsic_density);
}

/// Whether tait7_density covers p: |p/B| <= 0.5.
inline bool tait7_density_covers(const TaitEOS& eos, double p) {
    const double x = p / eos.B;
    return x <= 0.5 && x >= -0.5;
}

/// Inverse EOS for gamma = 7 without pow(): y = (1 + p/B)^(1/7) from its Taylor start
/// and three Newton steps (quadratic convergence: exact to rounding for |p/B| <= 0.5,
/// tait7_density_covers). Branch-free: a loop over it vectorises.
inline double tait7_density(const TaitEOS& eos, double p) {
    const double x = p / eos.B;
    const double a = 1.0 + x;
    double y = 1.0 + x * (1.0 / 7.0 - x * (3.0 / 49.0));
    for (int k = 0; k < 3; ++k) {
        const double y2 = y * y, y3 = y2 * y, y6 = y3 * y3;
        y -= (y6 * y - a) / (7.0 * y6);
    }
    return eos.rho0 * y;
}

/// The inverse EOS: tait7_density where it covers p, else pow.
inline double tait_density_fast(const TaitEOS& eos, double p) {
    if (eos.gamma != 7.0 || !tait7_density_covers(eos, p)) return eos.density(p);
    return tait7_density(eos, p);
}

} // namespace mixsph
