#pragma once
// SPH velocity gradient grad v_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab and the
// viscous stress tau = mu (grad v + grad v^T - (2/3) div v I), FORMULATION.md §3.
#include "core/pair_loop.hpp"

namespace mixsph {

/// One source's terms of grad v_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab, with VF =
/// V_b (dW/dr)/r and (dvx, dvy) = v_b - v_a, added to sums first .. first+3 (Lxx, Lxy,
/// Lyx, Lyy) of lane l: shared by the gradient passes and the water rates pass that
/// sums the gradient alongside (the lagged viscous stress).
template <class Real, int K>
inline void add_velocity_gradient(Real (&acc)[K][kLanes], int first, int l, Real VF, Real dvx,
                                  Real dvy, Real rx, Real ry) {
    acc[first + 0][l] += VF * dvx * rx;
    acc[first + 1][l] += VF * dvx * ry;
    acc[first + 2][l] += VF * dvy * rx;
    acc[first + 3][l] += VF * dvy * ry;
}

struct VelocitySourceView {
    const double *x, *y, *vol, *vx, *vy; ///< vol = m / rho
};

/// Accumulates L_ab = dv_a/dx_b: 0 Lxx, 1 Lxy, 2 Lyx, 3 Lyy.
struct VelocityGradientEval {
    WendlandQuintic2D kernel;
    VelocitySourceView s;
    double xa, ya, vxa, vya;
    static constexpr int kSums = 4;
    double& target_x() { return xa; }

    inline void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const PairGeometry g = pair_geometry(kernel, xa, ya, s.x[j], s.y[j], valid);
        add_velocity_gradient(acc, 0, l, s.vol[j] * g.F, s.vx[j] - vxa, s.vy[j] - vya, g.rx, g.ry);
    }
};

/// The same sums in single precision, on float mirrors of the state (the water's viscous
/// stress, docs/performance.md): the relative difference from the double pass is about
/// 1e-5 (tests/unit/test_water_rates.cpp), far below the discretisation error.
struct VelocitySourceViewF {
    const float *x, *y, *vol, *vx, *vy;
};

struct VelocityGradientEvalF {
    using Real = float;
    float support2, inv_h, f_scale; ///< f_scale = -5 alpha_d / h^2
    VelocitySourceViewF s;
    float xa, ya, vxa, vya;
    static constexpr int kSums = 4;
    float& target_x() { return xa; }

    VelocityGradientEvalF(const WendlandQuintic2D& k, const VelocitySourceViewF& src, float x,
                          float y, float vx, float vy)
        : support2(static_cast<float>(k.support2)), inv_h(static_cast<float>(k.inv_h)),
          f_scale(static_cast<float>(-5.0 * k.alpha_d * k.inv_h * k.inv_h)), s(src), xa(x), ya(y),
          vxa(vx), vya(vy) {}

    inline void pair(int j, bool valid, float (&acc)[kSums][kLanes], int l) const {
        const float rx = xa - s.x[j], ry = ya - s.y[j];
        const float r2 = rx * rx + ry * ry;
        const float on = (valid && r2 < support2) ? 1.0f : 0.0f;
        float q = std::sqrt(r2) * inv_h;
        q = q < 2.0f ? q : 2.0f;
        const float t = 1.0f - 0.5f * q;
        const float VF = s.vol[j] * f_scale * t * t * t * on;
        add_velocity_gradient(acc, 0, l, VF, s.vx[j] - vxa, s.vy[j] - vya, rx, ry);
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
