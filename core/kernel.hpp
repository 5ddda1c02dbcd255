#pragma once
// Wendland quintic (C2) kernel in 2D, FORMULATION.md §2.
#include <cmath>

namespace mixsph {

struct WendlandQuintic2D {
    double h = 0;
    double support = 0;  ///< 2h
    double support2 = 0; ///< (2h)^2
    double alpha_d = 0;  ///< 7 / (4 pi h^2)
    double inv_h = 0;

    WendlandQuintic2D() = default;
    explicit WendlandQuintic2D(double smoothing_length)
        : h(smoothing_length), support(2 * smoothing_length),
          support2(4 * smoothing_length * smoothing_length),
          alpha_d(7.0 / (4.0 * M_PI * smoothing_length * smoothing_length)),
          inv_h(1.0 / smoothing_length) {}

    /// W(r); zero for r >= 2h.
    double value(double r) const {
        const double q = r * inv_h;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return alpha_d * t2 * t2 * (2.0 * q + 1.0);
    }

    /// (dW/dr) / r, so that grad_a W_ab = r_ab * gradient_over_r(r). Finite at r = 0.
    /// Branch-free for q < 2; callers mask pairs outside the support.
    double gradient_over_r(double r) const {
        const double q = r * inv_h;
        const double t = 1.0 - 0.5 * q;
        return -5.0 * alpha_d * inv_h * inv_h * t * t * t;
    }

    /// dW/dr.
    double derivative(double r) const {
        if (r * inv_h >= 2.0) return 0.0;
        return gradient_over_r(r) * r;
    }
};

} // namespace mixsph
