#pragma once
// Continuity with the delta-SPH term and the water momentum equation (P-18 without
// the drag, which is a separate implicit step), FORMULATION.md §3, as one fused pair evaluator: one
// neighbour pass feeds d(rho)/dt and dv/dt. Used for water and wall sources alike.
#include "core/params.hpp"
#include "core/sph/pair_terms.hpp"
#include "core/sph/velocity_gradient.hpp"
#include "core/water/density_gradient.hpp"

#include <type_traits>

namespace mixsph {

/// Read-only view of the particles a water particle interacts with, in the pass's
/// arithmetic type (float: the single-precision mirrors, docs/performance.md).
template <class Real> struct WaterSourceViewT {
    const Real *x, *y, *m;
    const Real* rho;      ///< partial density
    const Real* rho_dev;  ///< intrinsic density minus its hydrostatic value (delta term)
    const Real* p_rho;    ///< p / rho
    const Real* inv_rho;  ///< 1 / rho
    const Real* phi_rho2; ///< phi / rho^2
    const Real* vol;      ///< m / rho
    const Real *vx, *vy;  ///< velocity for continuity and artificial viscosity
    const Real *txx, *txy, *tyy;
    const Real *visc_vx, *visc_vy; ///< velocity the viscous term sees (walls: extrapolated)
    const Real* phi;               ///< volume fraction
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

/// Accumulators: 0,1 pressure+AV; 2,3 viscous; 4 continuity; 5 delta; 6,7 wall repulsion
/// (wall sources only); then, WithGradient, the velocity gradient Lxx, Lxy, Lyx, Lyy of
/// the target (as VelocityGradientEval sums it), for the next step's viscous stress.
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
    WaterRateConstantsT<Real> c;
    WaterSourceViewT<Real> s;
    Real xa, ya, vxa, vya, rho_a, rho_dev_a;
    Real pa_rho;           ///< p_a / rho_a
    Real inv_rho_a;        ///< 1 / rho_a
    Real sxx, sxy, syy;    ///< phi_a tau_a / rho_a^2 (VelocityGradient form)
    Real phi_a = 0;        ///< Morris form
    Real Gxa = 0, Gya = 0; ///< DeltaGradient: the target's gradient of rho_dev
    /// Water sources carry no wall repulsion: two fewer accumulators (no adds of zero,
    /// fewer registers) for the pass that costs most.
    static constexpr int kGradient = WithRepulsion ? 8 : 6; ///< first gradient sum
    static constexpr int kDensityGradient = kGradient + (WithGradient ? 4 : 0);
    static constexpr int kSums = kDensityGradient + (DeltaGradient ? 5 : 0);
    Real& target_x() { return xa; }
    bool outside(int j) const { return beyond_support(c.kernel, xa, ya, s.x[j], s.y[j]); }

    /// Moves the evaluator to another target, in the order the fields are declared: a
    /// pass keeps one evaluator per thread, its constants and sources set once (built
    /// whole for each target, the two of the rates pass stored some 60 words a target).
    void set_target(Real x, Real y, Real vx, Real vy, Real rho, Real rho_dev, Real p_rho,
                    Real inv_rho, Real txx, Real txy, Real tyy, Real phi, Real Gx, Real Gy) {
        xa = x, ya = y, vxa = vx, vya = vy, rho_a = rho, rho_dev_a = rho_dev;
        pa_rho = p_rho, inv_rho_a = inv_rho, sxx = txx, sxy = txy, syy = tyy;
        phi_a = phi, Gxa = Gx, Gya = Gy;
    }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(c.kernel, xa, ya, s.x[j], s.y[j], valid);
        const Real rb = s.rho[j];
        const PairFlowT<Real> fl = pair_flow(g, vxa - s.vx[j], vya - s.vy[j], rho_a, rb, c);
        const Real vr = fl.vr, inv_r2e = fl.inv_r2e, pi_ab = fl.pi;
        const Real mF = s.m[j] * g.F;
        // (p_a + p_b) / (rho_a rho_b): with phi_a in front it vanishes for a uniform p
        // across a jump of phi, which p_a/rho_a^2 + p_b/rho_b^2 does not (docs/coupling.md)
        const Real pres = mF * (pa_rho * s.inv_rho[j] + s.p_rho[j] * inv_rho_a + pi_ab);
        acc[0][l] += pres * g.rx;
        acc[1][l] += pres * g.ry;
        if constexpr (Viscous == ViscousForm::Morris) {
            // (r . grad W) / (r^2 + eta^2) = r^2 F / (r^2 + eta^2)
            const Real k =
                c.viscosity * mF * (phi_a + s.phi[j]) * inv_rho_a * s.inv_rho[j] * g.r2 * inv_r2e;
            acc[2][l] += k * (vxa - s.visc_vx[j]);
            acc[3][l] += k * (vya - s.visc_vy[j]);
        } else {
            const Real fb = s.phi_rho2[j];
            const Real Txx = sxx + fb * s.txx[j], Txy = sxy + fb * s.txy[j],
                       Tyy = syy + fb * s.tyy[j];
            acc[2][l] += mF * (Txx * g.rx + Txy * g.ry);
            acc[3][l] += mF * (Txy * g.rx + Tyy * g.ry);
        }
        acc[4][l] += mF * vr;
        if constexpr (WithDelta) {
            // (rho~_a - rho~_b) - (rho~h_a - rho~h_b), from the departures from hydrostatic
            Real drt = rho_dev_a - s.rho_dev[j];
            // less what the two gradients say of it: for a field quadratic across the
            // pair, exactly the difference (the midpoint rule)
            if constexpr (DeltaGradient) {
                drt -= Real(0.5) * ((Gxa + s.Gx[j]) * g.rx + (Gya + s.Gy[j]) * g.ry);
                add_density_gradient(acc, kDensityGradient, l, s.vol[j] * g.F,
                                     s.rho_dev[j] - rho_dev_a, g.rx, g.ry);
            }
            acc[5][l] += s.vol[j] * drt * g.r2 * g.F * inv_r2e;
        }
        if constexpr (WithRepulsion) {
            const Real f = wall_repulsion(g, valid, c.repulsion_D, c.repulsion_r0);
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
