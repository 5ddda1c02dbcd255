#pragma once
// Regularisation of the soil stress (docs/soil.md, "Choice: stress regularisation"): the
// stress is replaced, every few steps, by its kernel interpolation from the neighbours.
// Shepard (zeroth order) or moving least squares on the basis (1, rx, ry) (first
// order):
//   sigma_i <- sum_j V_j W_ij beta_i . (1, x_ij, y_ij) sigma_j,
// beta_i from the moment matrix sum_j V_j W_ij p p^T (linear) or (1 / sum_j V_j W_ij, 0, 0)
// (Shepard); then the return mapping (docs/formulation.md "Stress regularisation"). Only
// the first-order form reproduces a linear field — the geostatic state —
// at a free surface or where the particle volumes vary; a Shepard bias there, repeated
// every few steps, ratchets the lateral stress of a layer at rest (docs/soil.md).
#include "core/params.hpp"
#include "core/soil/drucker_prager.hpp"
#include "core/sph/pair_loop.hpp"

#include <algorithm>

namespace mixsph {

/// The sums of StressSmoothingEval, by name: the moments sum V W p p^T of
/// p = (1, rx, ry), then for each stress component c (xx, yy, xy, zz, in that order)
/// sum V W p sigma_c, three each from Stress + 3 c.
struct StressSmoothingSum {
    enum : int {
        Moment00, ///< sum V W
        Moment0x, ///< sum V W rx
        Moment0y,
        Momentxx, ///< sum V W rx rx
        Momentxy,
        Momentyy,
        Stress, ///< sum V W sigma_c, then sum V W rx sigma_c, sum V W ry sigma_c
    };
};

struct StressSmoothingEval {
    using Sum = StressSmoothingSum;
    WendlandQuintic2D kernel;
    const double *x, *y, *vol, *sxx, *syy, *sxy, *szz;
    double xa, ya;
    static constexpr int kSums = 18;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, x[j], y[j], valid);
        const double w = vol[j] * g.W, wx = w * g.rx, wy = w * g.ry;
        acc[Sum::Moment00][l] += w;
        acc[Sum::Moment0x][l] += wx;
        acc[Sum::Moment0y][l] += wy;
        acc[Sum::Momentxx][l] += wx * g.rx;
        acc[Sum::Momentxy][l] += wx * g.ry;
        acc[Sum::Momentyy][l] += wy * g.ry;
        const double c[4] = {sxx[j], syy[j], sxy[j], szz[j]};
        for (int k = 0; k < 4; ++k) {
            acc[Sum::Stress + 3 * k][l] += w * c[k];
            acc[Sum::Stress + 1 + 3 * k][l] += wx * c[k];
            acc[Sum::Stress + 2 + 3 * k][l] += wy * c[k];
        }
    }
};

/// The interpolated stress from the summed moments. The linear form solves
/// A beta = (1, 0, 0) for the moment matrix A and weighs each source by
/// beta . (1, rx, ry); where A is near singular (a particle with its neighbours on a
/// line, or on one side only, as at a detached front) it falls back to Shepard. Its
/// correction to the Shepard value is limited to +-max_correction per component: the
/// geostatic field's correction at a free surface is half a row's stress step, but at
/// the corner of a collapsing column next to a wall, where the walls' extrapolated
/// stress enters the fit, an unlimited correction fed back on itself and threw grains
/// out of the column (docs/soil.md).
inline Stress smoothed_stress(const double (&m)[StressSmoothingEval::kSums], SmoothingForm form,
                              double max_correction) {
    using Sum = StressSmoothingSum;
    const double M00 = m[Sum::Moment00], M0x = m[Sum::Moment0x], M0y = m[Sum::Moment0y];
    const double Mxx = m[Sum::Momentxx], Mxy = m[Sum::Momentxy], Myy = m[Sum::Momentyy];
    const auto stress = [&](int component, int moment) {
        return m[Sum::Stress + 3 * component + moment];
    };
    const double s0 = 1.0 / M00;
    const Stress shepard{s0 * stress(0, 0), s0 * stress(1, 0), s0 * stress(2, 0),
                         s0 * stress(3, 0)};
    if (form == SmoothingForm::Shepard) return shepard;
    const double c00 = Mxx * Myy - Mxy * Mxy;
    const double c01 = M0y * Mxy - M0x * Myy;
    const double c02 = M0x * Mxy - M0y * Mxx;
    const double det = M00 * c00 + M0x * c01 + M0y * c02;
    // det / (m0 c00) in (0, 1] measures how far the neighbours sit to one side: 1
    // inside, 0.68 on a flat free surface, 0.52 at a corner of the lattice, 0.15 for a
    // grain 0.7 dx above the surface, whose weights then amplify its neighbours' stress
    // 2.4 times (sum |w| / sum w; 1.06 on the surface). c00 / (Mxx Myy) in (0, 1]: how
    // far they are from a line.
    if (!(c00 > 0.3 * Mxx * Myy && det > 0.3 * M00 * c00)) return shepard;
    const double b0 = c00 / det, b1 = c01 / det, b2 = c02 / det;
    const auto limited = [&](int k, double shep) {
        const double lin = b0 * stress(k, 0) + b1 * stress(k, 1) + b2 * stress(k, 2);
        return shep + std::clamp(lin - shep, -max_correction, max_correction);
    };
    return {limited(0, shepard.xx), limited(1, shepard.yy), limited(2, shepard.xy),
            limited(3, shepard.zz)};
}

} // namespace mixsph
