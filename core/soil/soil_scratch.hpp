#pragma once
// The soil's per-step derived arrays, and the walls' and the platen's as the soil sees
// them. Recomputed from the state after every sort, never saved.
#include "core/column.hpp"

#include <cstddef>

namespace mixsph {

struct SoilScratch {
    RealColumn vx, vy, rho;        ///< evaluated with (predicted)
    RealColumn sxx, syy, sxy, szz; ///< predicted stress after the return mapping
    RealColumn vol;                ///< m / rho
    RealColumn Sxx, Syy, Sxy;      ///< phi sigma / rho^2, the momentum's stress term
    RealColumn Lxx, Lxy, Lyx, Lyy; ///< velocity gradient
    RealColumn smooth[4];          ///< regularised stress before it is copied back
    /// float mirrors of what the soil sources carry, for the single-precision soil-soil
    /// passes (soil.pair_precision; docs/performance.md, "Precision"); rho_devf is rho
    /// less phi_s0 rho~_s, for the delta term's differences
    FloatColumn xf, yf, mf, rhof, rho_devf, volf, vxf, vyf, Sxxf, Syyf, Sxyf;
    void resize(std::size_t n);
};

/// The pore-pressure gradient at each soil particle: what the soil's momentum takes of
/// the water, as the buoyancy -(1/rho~_s) grad p. The coupling computes it into the soil's
/// between-step columns (SoilParticles::gpx, gpy); zero without water.
struct PorePressureGradient {
    const RealColumn &x, &y;
};

/// What the walls carry for the soil: Shepard-extrapolated from the soil neighbours.
struct WallSoilScratch {
    RealColumn rho, mass, vol; ///< partial density; mass = rho V0
    RealColumn sxx, syy, sxy;  ///< extrapolated stress (yy with the geostatic term)
    RealColumn szz;            ///< extrapolated out-of-plane stress
    RealColumn Sxx, Syy, Sxy;  ///< phi sigma / rho^2
    RealColumn vx, vy;         ///< extrapolated velocity: mirrored (rough) or copied (smooth)
    RealColumn zero;
    /// of a Coulomb floor (fixed geometry): 1 for the floor proper, whose force along the
    /// floor is the floor's tangential one, and 1 for every particle below the floor,
    /// corners included, whose force normal to it is the floor's normal one; else 0
    RealColumn floor_tangential, floor_normal;
    void resize(std::size_t n);
};

} // namespace mixsph
