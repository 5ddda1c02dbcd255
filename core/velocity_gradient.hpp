#pragma once
// SPH velocity gradient grad v_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab and the
// viscous stress tau = mu (grad v + grad v^T - (2/3) div v I), FORMULATION.md §3.
#include "core/pair_loop.hpp"

namespace mixsph {

struct VelocitySourceView {
    const double *x, *y, *vol, *vx, *vy; ///< vol = m / rho
};

/// Accumulates L_ab = dv_a/dx_b: 0 Lxx, 1 Lxy, 2 Lyx, 3 Lyy.
struct VelocityGradientEval {
    WendlandQuintic2D kernel;
    VelocitySourceView s;
    double xa, ya, vxa, vya;
    static constexpr int kSums = 4;

    inline void pair(int j, bool valid, double (&out)[kSums]) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, s.x[j], s.y[j], valid);
        const double VF = s.vol[j] * g.F;
        const double dvx = s.vx[j] - vxa, dvy = s.vy[j] - vya;
        out[0] = VF * dvx * g.rx;
        out[1] = VF * dvx * g.ry;
        out[2] = VF * dvy * g.rx;
        out[3] = VF * dvy * g.ry;
    }
};

struct ViscousStress {
    double xx, xy, yy;
};

inline ViscousStress viscous_stress(double mu, double Lxx, double Lxy, double Lyx, double Lyy) {
    const double third_div = (Lxx + Lyy) / 3.0;
    return {mu * (2.0 * Lxx - 2.0 * third_div), mu * (Lxy + Lyx),
            mu * (2.0 * Lyy - 2.0 * third_div)};
}

} // namespace mixsph
