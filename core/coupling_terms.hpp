#pragma once
// Pair terms of the two-fluid coupling, FORMULATION.md §5 and docs/coupling.md: the water
// volume fraction (P-19, P-20), the pore-pressure gradient at a soil particle, and the
// implicit inter-phase Darcy drag (P-17). Pure evaluators for the one neighbour loop.
#include "core/pair_loop.hpp"

#include <cmath>

namespace mixsph {

/// P-20 at a water particle over its soil neighbours: 0 sum m_j (v_a - v_j) . grad_a W_aj.
/// d phi_a / dt = -sum / rho~_s.
struct VolumeFractionRateEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *m, *vx, *vy; ///< soil
    double xa, ya, vxa, vya;
    static constexpr int kSums = 1;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, x[j], y[j], valid);
        acc[0][l] += m[j] * g.F * ((vxa - vx[j]) * g.rx + (vya - vy[j]) * g.ry);
    }
};

/// sum_j w_j W_aj: the soil mass summation of P-19 (w = m), the walls' share of the
/// kernel support (w = V0), the drag stiffness sums (w = V or C V).
struct KernelSumEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *w;
    double xa, ya;
    static constexpr int kSums = 1;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, x[j], y[j], valid);
        acc[0][l] += w[j] * g.W;
    }
};

/// Pore pressure at a soil particle from the water (and wall) particles around it:
/// 0 sum V W, 1 sum V p W (Shepard p*), 2,3 sum V p grad W, 4,5 sum V grad W, so that
/// the difference form sum V (p_b - p*) grad W = (2,3) - p* (4,5) needs one pass.
struct PorePressureEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *vol, *p;
    double xi, yi;
    static constexpr int kSums = 6;
    double& target_x() { return xi; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xi, yi, x[j], y[j], valid);
        const double vW = vol[j] * g.W, vF = vol[j] * g.F;
        acc[0][l] += vW;
        acc[1][l] += vW * p[j];
        acc[2][l] += vF * p[j] * g.rx;
        acc[3][l] += vF * p[j] * g.ry;
        acc[4][l] += vF * g.rx;
        acc[5][l] += vF * g.ry;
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
    if (x < 1e-3) return tau * (0.5 + x * (1.0 / 12.0));
    return tau / (1.0 - e_a * e_b) - 1.0 / lambda;
}

/// The drag impulse a particle receives from the other phase in an implicit step of
/// length tau: 0,1 sum K_ab f(lambda_ab) (u_a - u_b), K_ab = w_a w_b W_ab and lambda_ab
/// = Lambda_a + Lambda_b, on the velocities led by the other forces' accelerations,
/// u = v + a (c - shift): shift = 0 when the kick by a comes after the drag, tau when
/// it came before. Both phases use this one evaluator, and K, lambda, c and so each
/// pair's impulse are the same floating-point products seen from either side: the
/// exchange is equal and opposite pair by pair.
/// One phase as the drag sees it: positions, drag weights w, stiffness Lambda and its
/// decay exp(-Lambda tau), the velocities the drag acts on, the other forces'
/// accelerations.
struct DragPhaseView {
    const double *x, *y, *w, *lambda, *decay, *vx, *vy, *ax, *ay;
};

/// One particle of a DragPhaseView, as the target of a pair loop.
struct DragParticle {
    double x, y, w, lambda, decay, vx, vy, ax, ay;
    static DragParticle of(const DragPhaseView& v, long a) {
        return {v.x[a],  v.y[a],  v.w[a],  v.lambda[a], v.decay[a],
                v.vx[a], v.vy[a], v.ax[a], v.ay[a]};
    }
};

struct DragImpulseEval {
    WendlandQuintic2D kernel;
    DragPhaseView o; ///< the other phase
    DragParticle a;  ///< the target
    double tau, shift;
    static constexpr int kSums = 2;
    double& target_x() { return a.x; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, a.x, a.y, o.x[j], o.y[j], valid);
        const double K = (a.w * o.w[j]) * g.W;
        const double lam = a.lambda + o.lambda[j];
        const double f = K * drag_relaxation(lam, tau, a.decay, o.decay[j]);
        const double c = drag_forcing_lead(lam, tau, a.decay, o.decay[j]) - shift;
        acc[0][l] += f * ((a.vx + c * a.ax) - (o.vx[j] + c * o.ax[j]));
        acc[1][l] += f * ((a.vy + c * a.ay) - (o.vy[j] + c * o.ay[j]));
    }
};

/// Hydraulic conductivity k at a water volume fraction phi_f: the constant k, or
/// Kozeny-Carman (P-24) k = K_p rho~_f g / mu, K_p = d^2 phi_f^3 / (150 phi_s^2).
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

/// Drag coefficient of P-17 with the partial unit weight: C = phi_f^2 rho~_f g / k.
inline double drag_coefficient(double phi_f, double rho_f, double g, double k) {
    return phi_f * phi_f * rho_f * g / k;
}

/// Dilatancy angle of the critical-state option (P-21 to P-23):
/// tan psi = K3 (phi_s - phi_eq); returns the flow-rule coefficient b = 3 sin psi.
inline double critical_state_flow_coefficient(double phi_s, double k3, double phi_eq) {
    const double t = k3 * (phi_s - phi_eq);
    return 3.0 * t / std::sqrt(1.0 + t * t);
}

} // namespace mixsph
