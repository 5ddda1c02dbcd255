#pragma once
// Generalised wall condition of Adami, Hu & Adams (2012), docs/formulation.md "Wall
// boundary": a wall particle w takes the Shepard-interpolated pressure of its water
// neighbours plus the hydrostatic term,
//   p_w = (sum_f p_f W_wf + (g . r_wf) sum_f rho~_f W_wf) / sum_f W_wf,
// its water's volume fraction phi_w = sum_f phi_f W_wf / sum_f W_wf, and for the viscous
// term the mirrored (no-slip) or copied (free-slip) velocity +-sum_f v_f W_wf / sum_f W_wf.
#include "core/sph/pair_loop.hpp"

namespace mixsph {

struct WallExtrapolationSource {
    const double *x = nullptr, *y = nullptr;
    const double* p = nullptr;
    const double* rho_t = nullptr; ///< intrinsic density
    const double *vx = nullptr, *vy = nullptr;
    const double* phi = nullptr; ///< volume fraction: the wall carries its water's, so a wall next
                                 ///< to the mixture has the partial density the water there has
};

/// The sums of WallExtrapolationEval, by name.
struct WallExtrapolationSum {
    enum : int {
        Weight,         ///< sum W
        Pressure,       ///< sum p W
        Hydrostatic,    ///< sum rho_t (g . r_wb) W
        VelocityX,      ///< sum vx W
        VelocityY,      ///< sum vy W
        VolumeFraction, ///< sum phi W
    };
};

struct WallExtrapolationEval {
    using Sum = WallExtrapolationSum;
    WendlandQuintic2D kernel;
    WallExtrapolationSource s;
    double xw, yw, gx, gy;
    static constexpr int kSums = 6;
    double& target_x() { return xw; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xw, yw, s.x[j], s.y[j], valid);
        acc[Sum::Weight][l] += g.W;
        acc[Sum::Pressure][l] += s.p[j] * g.W;
        acc[Sum::Hydrostatic][l] += s.rho_t[j] * (gx * g.rx + gy * g.ry) * g.W;
        acc[Sum::VelocityX][l] += s.vx[j] * g.W;
        acc[Sum::VelocityY][l] += s.vy[j] * g.W;
        acc[Sum::VolumeFraction][l] += s.phi[j] * g.W;
    }
};

} // namespace mixsph
