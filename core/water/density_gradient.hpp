#pragma once
// The renormalised gradient of the water's departure from hydrostatic density, d =
// rho~ - rho~^H(y), for the gradient-corrected delta term (Antuono et al. 2012;
// water.delta_correction: gradient; docs/formulation.md "Continuity and density
// diffusion", docs/water.md):
//   G_a = L_a^-1 sum_b V_b (d_b - d_a) grad_a W_ab,  L_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
// exact for a linear d whatever the support holds. Water sources only, as the delta term.
#include "core/sph/pair_loop.hpp"

namespace mixsph {

template <class Real> struct DensitySourceViewT {
    const Real *x, *y, *vol; ///< vol = m / rho
    const Real* rho_dev;     ///< d, the intrinsic density minus its hydrostatic value
};

/// One source's terms, with VF = V_b (dW/dr)/r and dd = d_b - d_a, added to sums
/// first .. first+4: sum VF dd r_ab (x, y), then sum VF r_ab (x) r_ab (xx, xy, yy), which
/// is -L (grad_a W_ab = F r_ab and x_b - x_a = -r_ab). Shared by the pass below and the
/// water rates pass that sums them alongside (for the next step's term).
/// The five sums of the density gradient, from a pass's first one: S = sum VF dd r_ab,
/// and A = sum VF r_ab (x) r_ab = -L.
struct DensityGradientSum {
    enum : int { Sx, Sy, Axx, Axy, Ayy };
};

template <class Real, int K>
inline void add_density_gradient(Real (&acc)[K][kLanes], int first, int l, Real VF, Real dd,
                                 Real rx, Real ry) {
    using Sum = DensityGradientSum;
    acc[first + Sum::Sx][l] += VF * dd * rx;
    acc[first + Sum::Sy][l] += VF * dd * ry;
    acc[first + Sum::Axx][l] += VF * rx * rx;
    acc[first + Sum::Axy][l] += VF * rx * ry;
    acc[first + Sum::Ayy][l] += VF * ry * ry;
}

/// The pass of its own (the first step, or a checkpoint without the field).
template <class RealT> struct DensityGradientEvalT {
    using Real = RealT;
    KernelFor<Real> kernel;
    DensitySourceViewT<Real> s;
    Real xa, ya, da;
    static constexpr int kSums = 5;
    Real& target_x() { return xa; }
    bool outside(int j) const { return beyond_support(kernel, xa, ya, s.x[j], s.y[j]); }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(kernel, xa, ya, s.x[j], s.y[j], valid);
        add_density_gradient(acc, 0, l, s.vol[j] * g.F, s.rho_dev[j] - da, g.rx, g.ry);
    }
};

struct DensityGradient {
    double x, y;
};

/// G = L^-1 S from the sums above. Where the support holds too few particles to fix a
/// gradient (det L below 0.1; a full support gives L = I, det 1; a flat free surface
/// about 0.5), G = 0 and the term falls back to the hydrostatic correction alone.
inline DensityGradient renormalised_density_gradient(double Sx, double Sy, double Axx, double Axy,
                                                     double Ayy) {
    const double Lxx = -Axx, Lxy = -Axy, Lyy = -Ayy;
    const double det = Lxx * Lyy - Lxy * Lxy;
    if (!(det > 0.1)) return {0.0, 0.0};
    return {(Lyy * Sx - Lxy * Sy) / det, (Lxx * Sy - Lxy * Sx) / det};
}

} // namespace mixsph
