#pragma once
// The water's per-step derived arrays, and the walls' as the water sees them. Recomputed
// from the state after every sort, never saved: a restart re-derives them in the same
// fixed order.
#include "core/column.hpp"

#include <cstddef>
#include <vector>

namespace mixsph {

struct WaterScratch {
    RealColumn vx, vy;  ///< velocity the rates are evaluated with (predicted)
    RealColumn rho;     ///< partial density the rates are evaluated with
    RealColumn rho_t;   ///< intrinsic density rho / phi
    RealColumn rho_dev; ///< rho_t minus the hydrostatic intrinsic density at its depth
    RealColumn p;       ///< pressure
    RealColumn txx_next, txy_next, tyy_next;  ///< viscous stress the rates pass computes (lagged)
    RealColumn p_rho, inv_rho, phi_rho2, vol; ///< p/rho, 1/rho, phi/rho^2, m/rho: no
                                              ///< divisions in pair loops
    RealColumn phi;                           ///< volume fraction the rates are evaluated with
    /// the gradient of rho_dev the rates pass computes (gradient form), for the next step
    RealColumn Gx_next, Gy_next;
    /// float mirrors of what the water sources carry, for the single-precision passes
    /// (the water-water rates and the viscous stress; docs/performance.md, "Precision")
    FloatColumn xf, yf, volf, vxf, vyf;
    FloatColumn mf, rhof, rho_devf, p_rhof, inv_rhof, phi_rho2f, txxf, txyf, tyyf, phif;
    FloatColumn Gxf, Gyf;
    void resize(std::size_t n);
};

struct WallScratch {
    RealColumn p;             ///< extrapolated pressure (Adami et al. 2012)
    RealColumn rho;           ///< density from the inverse EOS of p
    RealColumn vx, vy;        ///< extrapolated velocity for the viscous term (no/free slip)
    RealColumn zero;          ///< the wall's own (zero) velocity, for continuity and AV
    RealColumn phi;           ///< water volume fraction, Shepard-extrapolated from the water
    RealColumn txx, txy, tyy; ///< viscous stress from the extrapolated velocities
    RealColumn p_rho, inv_rho, phi_rho2, vol;
    RealColumn mass; ///< rho * V0: the wall's volume is fixed, its mass follows rho
    FloatColumn xf, yf, volf, vxf, vyf; ///< float mirrors for the viscous pass
    /// 1 when some water lies inside the wall's support (its Shepard sum is positive):
    /// only such a wall is a source of any water particle, so only its viscous stress
    /// is computed
    std::vector<unsigned char> wet;
    void resize(std::size_t n);
};

} // namespace mixsph
