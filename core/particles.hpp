#pragma once
// Per-phase particle storage: one struct of arrays per phase (docs/architecture.md).
// Every column is padded by kLanes entries past the last particle so the lane-block
// neighbour loops can read past a range's end; padding holds finite, harmless values.
#include "core/field_registry.hpp"

#include <cstddef>

namespace mixsph {

/// Water particles (docs/formulation.md "Notation"): x, v, m, partial density rho, volume
/// fraction phi. Intrinsic density is rho / phi.
struct WaterParticles {
    std::size_t n = 0;
    // state
    RealColumn x, y, vx, vy, mass, rho, phi;
    // between-step: rates at the end of the previous step (kick-drift-kick), and the
    // viscous stress that rates pass computed, which the next one uses (lagged)
    RealColumn ax, ay, drho, dphi;
    RealColumn txx, txy, tyy;
    /// and the renormalised gradient of the departure from hydrostatic density that pass
    /// computed (water.delta_correction: gradient; zero otherwise), also for the next one
    RealColumn Gx, Gy;
    IndexColumn id;

    FieldRegistry registry();
    void resize(std::size_t count);
};

/// Soil particles (docs/formulation.md "Notation"): x, v, m, partial density rho (phi_s = rho /
/// rho~_s), intrinsic effective stress (xx, yy, xy, zz; tension positive) and the
/// accumulated equivalent plastic strain (a diagnostic).
struct SoilParticles {
    std::size_t n = 0;
    // state
    RealColumn x, y, vx, vy, mass, rho, sxx, syy, sxy, szz, eps_p;
    RealColumn load_ay; ///< constant external load per unit mass (a surcharge), m/s^2
    // between-step rates
    RealColumn ax, ay, drho, dsxx, dsyy, dsxy, dszz, deps_p;
    /// between-step: the water's pressure gradient at the particle, from the last
    /// coupled rates; the soil's sub-steps of a multi-rate step hold it (docs/coupling.md)
    RealColumn gpx, gpy;
    IndexColumn id;

    FieldRegistry registry();
    void resize(std::size_t count);
};

/// Fixed wall particles. Geometry is static; the rest is re-derived every step from
/// the neighbouring particles (generalised wall condition), so none of it is state.
struct WallParticles {
    std::size_t n = 0;
    RealColumn x, y, mass;
    RealColumn nx_out, ny_out; ///< unit normal pointing out of the fluid (into the wall)
    IndexColumn id;

    FieldRegistry registry();
    void resize(std::size_t count);
};

/// A rigid, frictionless, permeable loading platen resting on a soil layer's top
/// (soil.surcharge_mode: platen): rows of particles above the soil that the soil sees
/// as a source carrying the prescribed stress, and the water does not see at all. They
/// move together, vertically only, with one acceleration (ay, the same in every entry).
struct PlatenParticles {
    std::size_t n = 0;
    RealColumn x, y, vx, vy, mass;
    RealColumn ax, ay; ///< between-step: the platen's acceleration (ax stays 0)
    IndexColumn id;

    FieldRegistry registry();
    void resize(std::size_t count);
};

/// Resizes every column of a registry to count + kLanes, filling the padding.
void resize_registry(FieldRegistry reg, std::size_t count);

} // namespace mixsph
