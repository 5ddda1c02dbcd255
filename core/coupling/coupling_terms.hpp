#pragma once
// Pair terms of the two-fluid coupling (docs/formulation.md "Coupling", docs/coupling.md):
//
//   phi_a      = 1 - (1/rho~_s) sum_i m_i W_ai / s_a                (paper Eq. (19))
//   C          = phi_f^2 rho~_f g / k,  K_ai = C_a V_a V_i W_ai     (paper Eq. (17))
//   grad p_i   = sum_b V_b (p_b - p*_i) grad_i W_ib,  p*_i = sum_b V_b p_b W_ib / sum_b V_b W_ib
//   k          = d^2 phi_f^3 / (150 phi_s^2) rho~_f g / mu           (paper Eq. (24))
//
// with s_a the part of the kernel support inside the tank: the kernel sums, the
// pore-pressure gradient at a soil particle, and the factors of the implicit inter-phase
// Darcy drag. The soil-water sums run over the pair list (core/coupling/soil_water_pairs.hpp);
// the evaluators serve the wall sums.
#include "core/sph/pair_loop.hpp"

#include <cmath>

namespace mixsph {

/// sum_j w_j W_aj: the soil mass summation of paper Eq. (19) (w = m), the walls' share of the
/// kernel support (w = V0), the drag stiffness sums (w = V or C V).
struct KernelSumEval {
    enum Sum : int { Total }; ///< its one sum
    WendlandQuintic2D kernel;
    const double *x, *y, *w;
    double xa, ya;
    static constexpr int kSums = 1;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, x[j], y[j], valid);
        acc[Total][l] += w[j] * g.W;
    }
};

/// The sums of the pore pressure at a soil particle, by name: the Shepard p* and the
/// difference form sum V (p_b - p*) grad W = PressureGradient - p* Gradient, in one pass.
struct PorePressureSum {
    enum : int {
        Weight,            ///< sum V W
        PressureWeight,    ///< sum V p W
        PressureGradientX, ///< sum V p grad W
        PressureGradientY,
        GradientX, ///< sum V grad W
        GradientY,
    };
};

/// One source's terms of the pore-pressure sums, given its volume, pressure and the
/// pair's W, F and r_ib = x_i - x_b: for the wall gather and the water's pair list alike.
template <class Acc>
inline void add_pore_pressure_terms(double vol, double p, double W, double F, double rx, double ry,
                                    Acc&& add) {
    const double vW = vol * W, vF = vol * F;
    using Sum = PorePressureSum;
    add(Sum::Weight, vW);
    add(Sum::PressureWeight, vW * p);
    add(Sum::PressureGradientX, vF * p * rx);
    add(Sum::PressureGradientY, vF * p * ry);
    add(Sum::GradientX, vF * rx);
    add(Sum::GradientY, vF * ry);
}

/// Pore pressure at a soil particle from the water (and wall) particles around it
/// (PorePressureSum).
struct PorePressureEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *vol, *p;
    double xi, yi;
    static constexpr int kSums = 6;
    double& target_x() { return xi; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xi, yi, x[j], y[j], valid);
        add_pore_pressure_terms(vol[j], p[j], g.W, g.F, g.rx, g.ry,
                                [&](int k, double v) { acc[k][l] += v; });
    }
};

/// (1 - exp(-lambda tau)) / lambda, the impulse factor of a linear drag integrated
/// exactly over tau, for lambda = Lambda_a + Lambda_b given E = exp(-Lambda tau) of each
/// side: exp(-lambda tau) = E_a E_b, so the pair loop needs no exp. Below x = lambda tau
/// = 1e-4 the difference 1 - E_a E_b loses digits; there the series to x^2 is exact to
/// round-off. Tends to tau for a weak drag and to 1/lambda for a stiff one.
inline double drag_relaxation(double lambda, double tau, double e_a, double e_b) {
    const double x = lambda * tau;
    const double series = tau * (1.0 - x * (0.5 - x * (1.0 / 6.0)));
    const double lam = lambda > 0.0 ? lambda : 1.0;
    return x < 1e-4 ? series : (1.0 - e_a * e_b) / lam;
}

/// The lead c = tau / (1 - exp(-x)) - 1 / lambda, x = lambda tau, at which the drag
/// must see the other forces' acceleration a for a kick a tau and a drag over tau to
/// give the exact solution of dw/dt = a - lambda w:
/// w' = w exp(-x) + a (1 - exp(-x)) / lambda = w + a tau - (1 - exp(-x)) (w + a c).
/// Without it a stiff drag leaves the slip a tau / 2 of the kick, whatever k is, in
/// place of the terminal a / lambda (docs/coupling.md). Tends to tau / 2 for a weak
/// drag and to tau - 1 / lambda for a stiff one; below x = 1e-3 the series, whose next
/// term is x^3 / 720.
inline double drag_forcing_lead(double lambda, double tau, double e_a, double e_b) {
    const double x = lambda * tau;
    const double series = tau * (0.5 + x * (1.0 / 12.0));
    // both branches, then a select: the pair loop over the drag list vectorises
    const double lam = x < 1e-3 ? 1.0 : lambda;
    const double one_minus = x < 1e-3 ? 1.0 : 1.0 - e_a * e_b;
    return x < 1e-3 ? series : tau / one_minus - 1.0 / lam;
}

/// Hydraulic conductivity k at a water volume fraction phi_f: the constant k, or
/// Kozeny-Carman (paper Eq. (24)) k = K_p rho~_f g / mu, K_p = d^2 phi_f^3 / (150 phi_s^2).
struct Conductivity {
    bool kozeny_carman = false;
    double k = 0;         ///< constant model
    double kc_factor = 0; ///< d^2 rho~_f g / (150 mu) for Kozeny-Carman

    double operator()(double phi_f) const {
        if (!kozeny_carman) return k;
        const double phi_s = phi_f < 1.0 - 1e-6 ? 1.0 - phi_f : 1e-6;
        return kc_factor * phi_f * phi_f * phi_f / (phi_s * phi_s);
    }
};

/// Drag coefficient of paper Eq. (17) with the partial unit weight: C = phi_f^2 rho~_f g / k.
inline double drag_coefficient(double phi_f, double rho_f, double g, double k) {
    return phi_f * phi_f * rho_f * g / k;
}

} // namespace mixsph
