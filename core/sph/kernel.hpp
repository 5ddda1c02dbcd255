#pragma once
// Wendland quintic (C2) kernel in 2D (docs/formulation.md "Kernel and neighbour search"):
//   W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1),   q = r / h <= 2
#include <cmath>
#include <type_traits>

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

/// The constants the pair loops use, in a pass's arithmetic type (float for the
/// single-precision passes; the double passes use WendlandQuintic2D itself).
template <class Real> struct KernelScalars {
    Real support2 = 0, inv_h = 0, alpha_d = 0;
    KernelScalars() = default;
    KernelScalars(const WendlandQuintic2D& k) // NOLINT: implicit, as a pass's member
        : support2(static_cast<Real>(k.support2)), inv_h(static_cast<Real>(k.inv_h)),
          alpha_d(static_cast<Real>(k.alpha_d)) {}
};

/// The kernel as a pass of type Real holds it: itself in double, its constants in float.
template <class Real>
using KernelFor =
    std::conditional_t<std::is_same_v<Real, double>, WendlandQuintic2D, KernelScalars<Real>>;

} // namespace mixsph
