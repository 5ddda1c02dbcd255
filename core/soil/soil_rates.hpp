#pragma once
// Soil continuity (with the delta term on the partial density) and momentum with the
// partial effective stress and artificial viscosity, FORMULATION.md §4, as one fused
// pair evaluator for soil and wall sources. The pore-pressure and drag terms of the
// coupled model are added by the coupling passes (issue 4).
#include "core/sph/pair_terms.hpp"

#include <type_traits>

namespace mixsph {

/// Read-only view of the particles a soil particle interacts with, in the pass's
/// arithmetic type (float: the single-precision mirrors, docs/performance.md "Precision").
template <class Real> struct SoilSourceViewT {
    const Real *x, *y, *m, *rho, *vol;
    const Real *vx, *vy;               ///< velocity for continuity and AV
    const Real *Sxx, *Syy, *Sxy;       ///< phi sigma / rho^2
    const Real *Lxx, *Lxy, *Lyx, *Lyy; ///< velocity gradient (hourglass control)
    /// the density the delta term differences: rho itself in double; in float, rho less
    /// the initial phi_s0 rho~_s, a small number a float holds to 1e-7 of itself
    const Real* rho_dev = nullptr;
};
using SoilSourceView = SoilSourceViewT<double>;

template <class Real> struct SoilRateConstantsT : PairConstantsT<Real> {
    Real hourglass_mu = 0; ///< 2 mu_hg of the hourglass control (soil.hourglass_viscosity)

    /// The same constants in another arithmetic type.
    template <class To> SoilRateConstantsT<To> as() const {
        SoilRateConstantsT<To> o;
        this->convert_into(o);
        o.hourglass_mu = static_cast<To>(hourglass_mu);
        return o;
    }
};
using SoilRateConstants = SoilRateConstantsT<double>;

/// Sums: 0,1 stress divergence and AV; 2 continuity; 3 delta; 4,5 wall repulsion.
/// WithHourglass adds to 0,1 a viscous term on the part of a pair's relative velocity
/// that the two particles' velocity gradients do not explain,
/// e_ab = v_ab - (L_a + L_b) r_ab / 2: zero for any linear velocity field, it damps the
/// row-alternating mode the SPH gradient cannot see (docs/soil.md).
/// Real = float runs the soil-soil terms on float mirrors (soil.pair_precision); the wall
/// repulsion and the hourglass term stay double.
template <bool WithDelta, bool WithRepulsion, bool WithHourglass = false, class RealT = double>
struct SoilRateEval {
    using Real = RealT;
    static_assert(std::is_same_v<Real, double> || !(WithRepulsion || WithHourglass),
                  "the wall repulsion and the hourglass term are evaluated in double");
    SoilRateConstantsT<Real> c;
    SoilSourceViewT<Real> s;
    Real xa, ya, vxa, vya, rho_a;
    Real Sxx, Syy, Sxy;                      ///< target's phi sigma / rho^2
    Real Lxx = 0, Lxy = 0, Lyx = 0, Lyy = 0; ///< target's velocity gradient (hourglass)
    Real rho_dev_a = 0;                      ///< target's s.rho_dev (WithDelta)
    static constexpr int kSums = 6;
    Real& target_x() { return xa; }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(c.kernel, xa, ya, s.x[j], s.y[j], valid);
        const Real rb = s.rho[j];
        const PairFlowT<Real> fl = pair_flow(g, vxa - s.vx[j], vya - s.vy[j], rho_a, rb, c);
        const Real vr = fl.vr, inv_r2e = fl.inv_r2e, pi_ab = fl.pi;
        const Real mF = s.m[j] * g.F;
        // (S_a + S_b - Pi I) . grad W, tension positive
        const Real Txx = Sxx + s.Sxx[j] - pi_ab, Tyy = Syy + s.Syy[j] - pi_ab, Txy = Sxy + s.Sxy[j];
        acc[0][l] += mF * (Txx * g.rx + Txy * g.ry);
        acc[1][l] += mF * (Txy * g.rx + Tyy * g.ry);
        acc[2][l] += mF * vr;
        if constexpr (WithHourglass) {
            const double lxx = 0.5 * (Lxx + s.Lxx[j]), lxy = 0.5 * (Lxy + s.Lxy[j]),
                         lyx = 0.5 * (Lyx + s.Lyx[j]), lyy = 0.5 * (Lyy + s.Lyy[j]);
            const double ex = (vxa - s.vx[j]) - (lxx * g.rx + lxy * g.ry);
            const double ey = (vya - s.vy[j]) - (lyx * g.rx + lyy * g.ry);
            const double k = c.hourglass_mu * mF / (rho_a * rb) * g.r2 * inv_r2e;
            acc[0][l] += k * ex;
            acc[1][l] += k * ey;
        }
        if constexpr (WithDelta)
            acc[3][l] += s.vol[j] * (rho_dev_a - s.rho_dev[j]) * g.r2 * g.F * inv_r2e;
        if constexpr (WithRepulsion) {
            const double f = wall_repulsion(g, valid, c.repulsion_D, c.repulsion_r0);
            acc[4][l] += f * g.rx;
            acc[5][l] += f * g.ry;
        }
    }
};

/// Shepard extrapolation of the soil onto a wall particle: 0 sum W, 1 rho W, 2-4 sigma W
/// (xx, yy, xy), 5 (g . r_wj) W for the geostatic term, 6,7 v W, 8 sigma_zz W.
struct WallSoilExtrapolationEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *rho, *sxx, *syy, *sxy, *szz, *vx, *vy;
    double xw, yw, gx, gy;
    static constexpr int kSums = 9;
    double& target_x() { return xw; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xw, yw, x[j], y[j], valid);
        acc[0][l] += g.W;
        acc[1][l] += rho[j] * g.W;
        acc[2][l] += sxx[j] * g.W;
        acc[3][l] += syy[j] * g.W;
        acc[4][l] += sxy[j] * g.W;
        acc[5][l] += (gx * g.rx + gy * g.ry) * g.W;
        acc[6][l] += vx[j] * g.W;
        acc[7][l] += vy[j] * g.W;
        acc[8][l] += szz[j] * g.W;
    }
};

} // namespace mixsph
