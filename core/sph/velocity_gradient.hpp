#pragma once
// The SPH velocity gradient and the laminar stress it gives (docs/formulation.md
// "Laminar viscous stress"):
//   grad v_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab,   V_b = m_b / rho_b
//   tau_a    = mu (grad v_a + grad v_a^T - (2/3) div v_a I)
#include "core/sph/pair_loop.hpp"

namespace mixsph {

/// One source's terms of grad v_a = sum_b V_b (v_b - v_a) (x) grad_a W_ab, with VF =
/// V_b (dW/dr)/r and (dvx, dvy) = v_b - v_a, added to sums first .. first+3 (Lxx, Lxy,
/// Lyx, Lyy) of lane l: shared by the gradient passes and the water rates pass that
/// sums the gradient alongside (the lagged viscous stress).
/// The four sums of the velocity gradient L_ab = dv_a/dx_b, from a pass's first one.
struct VelocityGradientSum {
    enum : int { Lxx, Lxy, Lyx, Lyy };
};

template <class Real, int K>
inline void add_velocity_gradient(Real (&acc)[K][kLanes], int first, int l, Real VF, Real dvx,
                                  Real dvy, Real rx, Real ry) {
    using Sum = VelocityGradientSum;
    acc[first + Sum::Lxx][l] += VF * dvx * rx;
    acc[first + Sum::Lxy][l] += VF * dvx * ry;
    acc[first + Sum::Lyx][l] += VF * dvy * rx;
    acc[first + Sum::Lyy][l] += VF * dvy * ry;
}

template <class Real> struct VelocitySourceViewT {
    const Real *x, *y, *vol, *vx, *vy; ///< vol = m / rho
};
using VelocitySourceView = VelocitySourceViewT<double>;
using VelocitySourceViewF = VelocitySourceViewT<float>;

/// Accumulates L_ab = dv_a/dx_b (VelocityGradientSum). In double (the soil), or in
/// float on float mirrors of the state (the water's viscous stress, docs/performance.md):
/// the relative difference from the double pass is about 1e-5
/// (tests/unit/test_water_rates.cpp), far below the discretisation error.
template <class RealT> struct VelocityGradientEvalT {
    using Real = RealT;
    KernelFor<Real> kernel;
    VelocitySourceViewT<Real> s;
    Real xa, ya, vxa, vya;
    static constexpr int kSums = 4;
    Real& target_x() { return xa; }

    inline void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l) const {
        const PairGeometryT<Real> g = pair_geometry(kernel, xa, ya, s.x[j], s.y[j], valid);
        add_velocity_gradient(acc, 0, l, s.vol[j] * g.F, s.vx[j] - vxa, s.vy[j] - vya, g.rx, g.ry);
    }
};
using VelocityGradientEval = VelocityGradientEvalT<double>;
using VelocityGradientEvalF = VelocityGradientEvalT<float>;

struct ViscousStress {
    double xx, xy, yy;
};

inline ViscousStress viscous_stress(double mu, double Lxx, double Lxy, double Lyx, double Lyy) {
    const double third_div = (Lxx + Lyy) / 3.0;
    return {mu * (2.0 * Lxx - 2.0 * third_div), mu * (Lxy + Lyx),
            mu * (2.0 * Lyy - 2.0 * third_div)};
}

} // namespace mixsph
