#pragma once
// The soil's continuity and momentum, one fused pair evaluator for soil, wall and platen
// sources (docs/formulation.md "Continuity and density diffusion", "Soil momentum"):
//
//   d rho_i/dt = sum_j m_j v_ij . grad_i W_ij
//              + 2 delta h c_s sum_j V_j (rho_i - rho_j) r_ij . grad_i W_ij / (r_ij^2 + eta^2)
//   dv_i/dt    = sum_j m_j (S_i + S_j - Pi_ij I) . grad_i W_ij + f_repulsion (walls)
//              - (1/rho~_s) grad p + g
//
// with S = phi_s sigma / rho^2 the partial effective stress (tension positive) and Pi_ij
// the artificial viscosity. On a Coulomb floor the rates pass bounds the floor's part of
// the wall sums (docs/formulation.md, "Coulomb floor"). The buoyancy -(1/rho~_s) grad p is the
// coupling's pore-pressure gradient, added by the soil's rates pass; the drag is a separate
// implicit step.
#include "core/sph/pair_terms.hpp"

#include <type_traits>

namespace mixsph {

/// Read-only view of the particles a soil particle interacts with, in the pass's
/// arithmetic type (float: the single-precision mirrors, docs/performance.md "Precision").
template <class Real> struct SoilSourceViewT {
    const Real *x = nullptr, *y = nullptr, *m = nullptr, *rho = nullptr, *vol = nullptr;
    const Real *vx = nullptr, *vy = nullptr;                   ///< velocity for continuity and AV
    const Real *Sxx = nullptr, *Syy = nullptr, *Sxy = nullptr; ///< phi sigma / rho^2
    /// velocity gradient (hourglass control)
    const Real *Lxx = nullptr, *Lxy = nullptr, *Lyx = nullptr, *Lyy = nullptr;
    /// the density the delta term differences: rho itself in double; in float, rho less
    /// the initial phi_s0 rho~_s, a small number a float holds to 1e-7 of itself
    const Real* rho_dev = nullptr;
    /// wall sources on a Coulomb floor: 1 where a wall particle's force along the floor
    /// (x) or normal to it (y) counts as the floor's, 0 elsewhere (SoilRateEval's
    /// WithFloor)
    const Real *floor_tangential = nullptr, *floor_normal = nullptr;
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

/// The sums of SoilRateEval, by name.
struct SoilRateSum {
    enum : int {
        StressX, ///< stress divergence and AV (and the hourglass term)
        StressY,
        Continuity,
        Delta, ///< before the factor 2 delta h c_s
        RepulsionX,
        RepulsionY,
        FloorX, ///< WithFloor: the floor's part of StressX + RepulsionX
        FloorY, ///< WithFloor: the floor's part of StressY + RepulsionY
    };
};

/// The target particle i of a SoilRateEval, in the pass's arithmetic type.
template <class Real> struct SoilRateTargetT {
    Real x, y, vx, vy, rho;
    Real Sxx, Syy, Sxy;                      ///< phi sigma / rho^2
    Real Lxx = 0, Lxy = 0, Lyx = 0, Lyy = 0; ///< velocity gradient (hourglass)
    Real rho_dev = 0;                        ///< as the sources' rho_dev (WithDelta)
};

using SoilRateTarget = SoilRateTargetT<double>;

/// WithHourglass adds to the stress sums a viscous term on the part of a pair's relative velocity
/// that the two particles' velocity gradients do not explain,
/// e_ab = v_ab - (L_a + L_b) r_ab / 2: zero for any linear velocity field, it damps the
/// row-alternating mode the SPH gradient cannot see (docs/soil.md).
/// Real = float runs the soil-soil terms on float mirrors (soil.pair_precision); the wall
/// repulsion and the hourglass term stay double.
/// WithFloor (wall sources of a Coulomb floor) also sums the floor's part of the wall
/// force, weighted by the sources' floor_tangential and floor_normal.
template <bool WithDelta, bool WithRepulsion, bool WithHourglass = false, class RealT = double,
          bool WithFloor = false>
struct SoilRateEval {
    using Real = RealT;
    static_assert(std::is_same_v<Real, double> || !(WithRepulsion || WithHourglass),
                  "the wall repulsion and the hourglass term are evaluated in double");
    static_assert(WithRepulsion || !WithFloor, "the floor's sums are the wall sources'");
    using Sum = SoilRateSum;
    SoilRateConstantsT<Real> c;
    SoilSourceViewT<Real> s;
    SoilRateTargetT<Real> a; ///< the target
    static constexpr int kSums = WithFloor ? 8 : 6;
    Real& target_x() { return a.x; }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(c.kernel, a.x, a.y, s.x[j], s.y[j], valid);
        const Real rb = s.rho[j];
        const PairFlowT<Real> fl = pair_flow(g, a.vx - s.vx[j], a.vy - s.vy[j], a.rho, rb, c);
        const Real vr = fl.vr, inv_r2e = fl.inv_r2e, pi_ab = fl.pi;
        const Real mF = s.m[j] * g.F;
        // (S_a + S_b - Pi I) . grad W, tension positive
        const Real Txx = a.Sxx + s.Sxx[j] - pi_ab, Tyy = a.Syy + s.Syy[j] - pi_ab,
                   Txy = a.Sxy + s.Sxy[j];
        acc[Sum::StressX][l] += mF * (Txx * g.rx + Txy * g.ry);
        acc[Sum::StressY][l] += mF * (Txy * g.rx + Tyy * g.ry);
        acc[Sum::Continuity][l] += mF * vr;
        if constexpr (WithHourglass) {
            const double lxx = 0.5 * (a.Lxx + s.Lxx[j]), lxy = 0.5 * (a.Lxy + s.Lxy[j]),
                         lyx = 0.5 * (a.Lyx + s.Lyx[j]), lyy = 0.5 * (a.Lyy + s.Lyy[j]);
            const double ex = (a.vx - s.vx[j]) - (lxx * g.rx + lxy * g.ry);
            const double ey = (a.vy - s.vy[j]) - (lyx * g.rx + lyy * g.ry);
            const double k = c.hourglass_mu * mF / (a.rho * rb) * g.r2 * inv_r2e;
            acc[Sum::StressX][l] += k * ex;
            acc[Sum::StressY][l] += k * ey;
        }
        if constexpr (WithDelta)
            acc[Sum::Delta][l] += s.vol[j] * (a.rho_dev - s.rho_dev[j]) * g.r2 * g.F * inv_r2e;
        if constexpr (WithRepulsion) {
            const double f = wall_repulsion(g, valid, c.repulsion_D, c.repulsion_r0);
            acc[Sum::RepulsionX][l] += f * g.rx;
            acc[Sum::RepulsionY][l] += f * g.ry;
            if constexpr (WithFloor) {
                acc[Sum::FloorX][l] +=
                    s.floor_tangential[j] * (mF * (Txx * g.rx + Txy * g.ry) + f * g.rx);
                acc[Sum::FloorY][l] +=
                    s.floor_normal[j] * (mF * (Txy * g.rx + Tyy * g.ry) + f * g.ry);
            }
        }
    }
};

/// The (predicted) soil as the Shepard extrapolation onto a wall or platen particle
/// reads it.
struct SoilExtrapolationSource {
    const double *x = nullptr, *y = nullptr, *rho = nullptr;
    const double *sxx = nullptr, *syy = nullptr, *sxy = nullptr, *szz = nullptr;
    const double *vx = nullptr, *vy = nullptr;
};

/// The sums of WallSoilExtrapolationEval, by name.
struct WallSoilExtrapolationSum {
    enum : int {
        Weight,    ///< sum W
        Density,   ///< sum rho W
        StressXX,  ///< sum sigma_xx W
        StressYY,  ///< sum sigma_yy W
        StressXY,  ///< sum sigma_xy W
        Geostatic, ///< sum g_y (y_w - y_j) W, for the geostatic term
        VelocityX, ///< sum vx W
        VelocityY, ///< sum vy W
        StressZZ,  ///< sum sigma_zz W
    };
};

/// Shepard extrapolation of the soil onto a wall (or platen) particle w (docs/formulation.md
/// "Wall boundary"): sum_j f_j W_wj / sum_j W_wj of each field f. The geostatic sum takes
/// the soil's layers to lie along the floor: its stress varies with y alone.
struct WallSoilExtrapolationEval {
    using Sum = WallSoilExtrapolationSum;
    WendlandQuintic2D kernel;
    SoilExtrapolationSource s;
    double xw, yw;
    double gy; ///< gravity normal to the floor, g_y (-g on a level floor)
    static constexpr int kSums = 9;
    double& target_x() { return xw; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xw, yw, s.x[j], s.y[j], valid);
        acc[Sum::Weight][l] += g.W;
        acc[Sum::Density][l] += s.rho[j] * g.W;
        acc[Sum::StressXX][l] += s.sxx[j] * g.W;
        acc[Sum::StressYY][l] += s.syy[j] * g.W;
        acc[Sum::StressXY][l] += s.sxy[j] * g.W;
        acc[Sum::Geostatic][l] += gy * g.ry * g.W;
        acc[Sum::VelocityX][l] += s.vx[j] * g.W;
        acc[Sum::VelocityY][l] += s.vy[j] * g.W;
        acc[Sum::StressZZ][l] += s.szz[j] * g.W;
    }
};

} // namespace mixsph
