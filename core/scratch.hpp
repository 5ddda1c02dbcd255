#pragma once
// Per-step derived arrays. Recomputed from the state after every sort, never saved:
// a restart re-derives them in the same fixed order (RUNTIME_NOTES.md).
#include "core/column.hpp"

#include <cstddef>

namespace mixsph {

struct WaterScratch {
    RealColumn vx, vy;                ///< velocity the rates are evaluated with (predicted)
    RealColumn rho;                   ///< partial density the rates are evaluated with
    RealColumn rho_t;                 ///< intrinsic density rho / phi
    RealColumn rho_h;                 ///< hydrostatic intrinsic density at the particle's depth
    RealColumn p;                     ///< pressure
    RealColumn txx, txy, tyy;         ///< viscous stress tau
    RealColumn p_rho2, phi_rho2, vol; ///< p/rho^2, phi/rho^2, m/rho: no divisions in pair loops
    void resize(std::size_t n);
};

struct WallScratch {
    RealColumn p;             ///< extrapolated pressure (Adami et al. 2012)
    RealColumn rho;           ///< density from the inverse EOS of p
    RealColumn vx, vy;        ///< extrapolated velocity for the viscous term (no/free slip)
    RealColumn zero;          ///< the wall's own (zero) velocity, for continuity and AV
    RealColumn phi;           ///< water volume fraction carried by the wall (1 for now)
    RealColumn txx, txy, tyy; ///< viscous stress from the extrapolated velocities
    RealColumn p_rho2, phi_rho2, vol;
    RealColumn mass; ///< rho * V0: the wall's volume is fixed, its mass follows rho
    void resize(std::size_t n);
};

struct SoilScratch {
    RealColumn vx, vy, rho;        ///< evaluated with (predicted)
    RealColumn sxx, syy, sxy, szz; ///< predicted stress after the return mapping
    RealColumn vol;                ///< m / rho
    RealColumn Sxx, Syy, Sxy;      ///< phi sigma / rho^2, the momentum's stress term
    RealColumn Lxx, Lxy, Lyx, Lyy; ///< velocity gradient
    RealColumn smooth[4];          ///< regularised stress before it is copied back
    void resize(std::size_t n);
};

/// What the walls carry for the soil: Shepard-extrapolated from the soil neighbours.
struct WallSoilScratch {
    RealColumn rho, mass, vol; ///< partial density; mass = rho V0
    RealColumn sxx, syy, sxy;  ///< extrapolated stress (yy with the geostatic term)
    RealColumn szz;            ///< extrapolated out-of-plane stress
    RealColumn Sxx, Syy, Sxy;  ///< phi sigma / rho^2
    RealColumn vx, vy;         ///< extrapolated velocity: mirrored (rough) or copied (smooth)
    RealColumn zero;
    void resize(std::size_t n);
};

} // namespace mixsph
