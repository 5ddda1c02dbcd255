#pragma once
// Deposit geometry from soil particle positions (docs/tools.md): the free surface h(x),
// the front L_f, the height H_f. Pure functions; no files.
#include <vector>

namespace mixsph::extract {

struct DepositGrid {
    double dx = 0;        ///< particle spacing of the run: the grid spacing in x
    double h = 0;         ///< SPH smoothing length of the run
    double length = 0;    ///< tank length: the grid spans [0, length)
    double cell_mass = 0; ///< phi_s0 dx^2: a soil particle's m / rho~_s
    double phi_bulk = 0;  ///< phi_s0, the bulk solid fraction
};

struct SurfacePoint {
    double x, height;
};

/// h(x) at x = (i + 1/2) dx: the highest y where the kernel-interpolated solid fraction
/// phi_s(x, y) = sum_j (m_j / rho~_s) W(|x - x_j|) is at least half phi_bulk (0 where it
/// never is). Searched on a dx/8 grid in y, refined by linear interpolation.
std::vector<SurfacePoint> surface_profile(const DepositGrid& grid, const std::vector<double>& xs,
                                          const std::vector<double>& ys);

struct DepositShape {
    double front = 0;  ///< L_f: the right edge of the last bin with h >= min_height, m
    double height = 0; ///< H_f: the largest h, m
};

/// min_height: how deep the deposit must be to count as reached (extract runout uses dx
/// by default; --front-height makes it a fraction of H_i).
DepositShape deposit_shape(const DepositGrid& grid, const std::vector<SurfacePoint>& profile,
                           double min_height);

} // namespace mixsph::extract
