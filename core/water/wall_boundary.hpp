#pragma once
// Generalised wall condition of Adami, Hu & Adams (2012), FORMULATION.md §6: a wall
// particle takes the Shepard-interpolated pressure of its water neighbours plus the
// hydrostatic term, and for the viscous term the mirrored (no-slip) or copied
// (free-slip) velocity.
#include "core/sph/pair_loop.hpp"

namespace mixsph {

struct WallExtrapolationSource {
    const double *x, *y, *p, *rho_t, *vx, *vy;
    const double* phi; ///< volume fraction: the wall carries its water's, so a wall next to
                       ///< the mixture has the partial density the water there has
};

/// 0 sum W, 1 sum p W, 2 sum rho_t (g . r_wb) W, 3 sum vx W, 4 sum vy W, 5 sum phi W.
struct WallExtrapolationEval {
    WendlandQuintic2D kernel;
    WallExtrapolationSource s;
    double xw, yw, gx, gy;
    static constexpr int kSums = 6;
    double& target_x() { return xw; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xw, yw, s.x[j], s.y[j], valid);
        acc[0][l] += g.W;
        acc[1][l] += s.p[j] * g.W;
        acc[2][l] += s.rho_t[j] * (gx * g.rx + gy * g.ry) * g.W;
        acc[3][l] += s.vx[j] * g.W;
        acc[4][l] += s.vy[j] * g.W;
        acc[5][l] += s.phi[j] * g.W;
    }
};

} // namespace mixsph
