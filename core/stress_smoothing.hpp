#pragma once
// Regularisation of the soil stress (docs/soil.md, "Choice: stress regularisation"): the
// stress is replaced, every few steps, by its kernel interpolation from the neighbours.
// Shepard (zeroth order) or moving least squares on the basis (1, rx, ry) (first
// order). Only the first-order form reproduces a linear field — the geostatic state —
// at a free surface or where the particle volumes vary; a Shepard bias there, repeated
// every few steps, ratchets the lateral stress of a layer at rest (docs/soil.md).
#include "core/drucker_prager.hpp"
#include "core/pair_loop.hpp"
#include "core/params.hpp"

namespace mixsph {

/// Sums for one target: 0-5 the moments sum V W p p^T of p = (1, rx, ry) (00, 0x, 0y,
/// xx, xy, yy); then for each component c (xx, yy, xy, zz) sum V W p sigma_c (3 each).
struct StressSmoothingEval {
    WendlandQuintic2D kernel;
    const double *x, *y, *vol, *sxx, *syy, *sxy, *szz;
    double xa, ya;
    static constexpr int kSums = 18;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, x[j], y[j], valid);
        const double w = vol[j] * g.W, wx = w * g.rx, wy = w * g.ry;
        acc[0][l] += w;
        acc[1][l] += wx;
        acc[2][l] += wy;
        acc[3][l] += wx * g.rx;
        acc[4][l] += wx * g.ry;
        acc[5][l] += wy * g.ry;
        const double c[4] = {sxx[j], syy[j], sxy[j], szz[j]};
        for (int k = 0; k < 4; ++k) {
            acc[6 + 3 * k][l] += w * c[k];
            acc[7 + 3 * k][l] += wx * c[k];
            acc[8 + 3 * k][l] += wy * c[k];
        }
    }
};

/// The interpolated stress from the summed moments. The linear form solves
/// A beta = (1, 0, 0) for the moment matrix A and weighs each source by
/// beta . (1, rx, ry); where A is near singular (a particle with its neighbours on a
/// line, or on one side only, as at a detached front) it falls back to Shepard.
inline Stress smoothed_stress(const double (&m)[StressSmoothingEval::kSums], SmoothingForm form) {
    double b0 = 1.0 / m[0], b1 = 0.0, b2 = 0.0;
    if (form == SmoothingForm::Linear) {
        const double c00 = m[3] * m[5] - m[4] * m[4];
        const double c01 = m[2] * m[4] - m[1] * m[5];
        const double c02 = m[1] * m[4] - m[2] * m[3];
        const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
        // det / (m0 c00) in (0, 1] measures how far the neighbours sit to one side;
        // c00 / (Mxx Myy) in (0, 1] how far they are from a line
        if (c00 > 1e-3 * m[3] * m[5] && det > 1e-3 * m[0] * c00) {
            b0 = c00 / det;
            b1 = c01 / det;
            b2 = c02 / det;
        }
    }
    return {b0 * m[6] + b1 * m[7] + b2 * m[8], b0 * m[9] + b1 * m[10] + b2 * m[11],
            b0 * m[12] + b1 * m[13] + b2 * m[14], b0 * m[15] + b1 * m[16] + b2 * m[17]};
}

} // namespace mixsph
