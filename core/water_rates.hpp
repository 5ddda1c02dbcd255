#pragma once
// Continuity with the delta-SPH term and the water momentum equation (P-18 without
// the drag, which is a separate implicit step), FORMULATION.md §3, as one fused pair evaluator: one
// neighbour pass feeds d(rho)/dt and dv/dt. Used for water and wall sources alike.
#include "core/pair_terms.hpp"
#include "core/params.hpp"
#include "core/velocity_gradient.hpp"

namespace mixsph {

/// Read-only view of the particles a water particle interacts with.
struct WaterSourceView {
    const double *x, *y, *m;
    const double* rho;           ///< partial density
    const double *rho_t, *rho_h; ///< intrinsic and hydrostatic intrinsic density (delta term)
    const double* p_rho;         ///< p / rho
    const double* inv_rho;       ///< 1 / rho
    const double* phi_rho2;      ///< phi / rho^2
    const double* vol;           ///< m / rho
    const double *vx, *vy;       ///< velocity for continuity and artificial viscosity
    const double *txx, *txy, *tyy;
    const double *visc_vx, *visc_vy; ///< velocity the viscous term sees (walls: extrapolated)
    const double* phi;               ///< volume fraction
};

struct WaterRateConstants {
    WendlandQuintic2D kernel;
    double h = 0, eta2 = 0; ///< eta2 = 0.01 h^2
    double av_alpha = 0, av_beta = 0, sound_speed = 0;
    double delta_coeff = 0; ///< 2 delta h c_f
    double repulsion_D = 0, repulsion_r0 = 0;
    double viscosity = 0; ///< mu, for the Morris form
};

/// Accumulators: 0,1 pressure+AV; 2,3 viscous; 4 continuity; 5 delta; 6,7 wall repulsion
/// (wall sources only); then, WithGradient, the velocity gradient Lxx, Lxy, Lyx, Lyy of
/// the target (as VelocityGradientEval sums it), for the next step's viscous stress.
template <bool WithDelta, bool WithRepulsion, ViscousForm Viscous = ViscousForm::VelocityGradient,
          bool WithGradient = false>
struct WaterRateEval {
    WaterRateConstants c;
    WaterSourceView s;
    double xa, ya, vxa, vya, rho_a, rho_ta, rho_ha;
    double pa_rho;        ///< p_a / rho_a
    double inv_rho_a;     ///< 1 / rho_a
    double sxx, sxy, syy; ///< phi_a tau_a / rho_a^2 (VelocityGradient form)
    double phi_a = 0;     ///< Morris form
    /// Water sources carry no wall repulsion: two fewer accumulators (no adds of zero,
    /// fewer registers) for the pass that costs most.
    static constexpr int kGradient = WithRepulsion ? 8 : 6; ///< first gradient sum
    static constexpr int kSums = kGradient + (WithGradient ? 4 : 0);
    double& target_x() { return xa; }
    bool outside(int j) const { return beyond_support(c.kernel, xa, ya, s.x[j], s.y[j]); }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(c.kernel, xa, ya, s.x[j], s.y[j], valid);
        const double rb = s.rho[j];
        const PairFlow fl = pair_flow(g, vxa - s.vx[j], vya - s.vy[j], rho_a, rb, c);
        const double vr = fl.vr, inv_r2e = fl.inv_r2e, pi_ab = fl.pi;
        const double mF = s.m[j] * g.F;
        // (p_a + p_b) / (rho_a rho_b): with phi_a in front it vanishes for a uniform p
        // across a jump of phi, which p_a/rho_a^2 + p_b/rho_b^2 does not (docs/coupling.md)
        const double pres = mF * (pa_rho * s.inv_rho[j] + s.p_rho[j] * inv_rho_a + pi_ab);
        acc[0][l] += pres * g.rx;
        acc[1][l] += pres * g.ry;
        if constexpr (Viscous == ViscousForm::Morris) {
            // (r . grad W) / (r^2 + eta^2) = r^2 F / (r^2 + eta^2)
            const double k =
                c.viscosity * mF * (phi_a + s.phi[j]) * inv_rho_a * s.inv_rho[j] * g.r2 * inv_r2e;
            acc[2][l] += k * (vxa - s.visc_vx[j]);
            acc[3][l] += k * (vya - s.visc_vy[j]);
        } else {
            const double fb = s.phi_rho2[j];
            const double Txx = sxx + fb * s.txx[j], Txy = sxy + fb * s.txy[j],
                         Tyy = syy + fb * s.tyy[j];
            acc[2][l] += mF * (Txx * g.rx + Txy * g.ry);
            acc[3][l] += mF * (Txy * g.rx + Tyy * g.ry);
        }
        acc[4][l] += mF * vr;
        if constexpr (WithDelta) {
            const double drt = (rho_ta - s.rho_t[j]) - (rho_ha - s.rho_h[j]);
            acc[5][l] += s.vol[j] * drt * g.r2 * g.F * inv_r2e;
        }
        if constexpr (WithRepulsion) {
            const double f = wall_repulsion(g, valid, c.repulsion_D, c.repulsion_r0);
            acc[6][l] += f * g.rx;
            acc[7][l] += f * g.ry;
        }
        if constexpr (WithGradient) {
            // the velocity-gradient pass's sums, on the pair geometry already at hand
            add_velocity_gradient(acc, kGradient, l, s.vol[j] * g.F, s.visc_vx[j] - vxa,
                                  s.visc_vy[j] - vya, g.rx, g.ry);
        }
    }
};

} // namespace mixsph
