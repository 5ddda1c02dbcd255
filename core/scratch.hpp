#pragma once
// Per-step derived arrays. Recomputed from the state after every sort, never saved:
// a restart re-derives them in the same fixed order (RUNTIME_NOTES.md).
#include "core/column.hpp"
#include "core/params.hpp"

#include <cstddef>
#include <type_traits>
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

/// What the implicit drag step needs of a particle (FORMULATION.md §5, docs/coupling.md):
/// its pair weight (C_a V_a for water, V_i for soil, so that a pair's K_ai = C_a V_a V_i
/// W_ai is the same product from both sides), its drag stiffness Lambda = sum K / m and
/// its decay, and the walls' factor of its weight (set with the pair list, per drift).
/// For the water, set only for the particles in contact with soil: nothing reads others.
struct DragScratch {
    RealColumn weight, lambda;
    RealColumn decay; ///< exp(-Lambda tau)
    RealColumn share; ///< 1 / sqrt(1 - the walls' share of the support)
    void resize(std::size_t n);
};

/// Per soil-water pair, in the storage precision of the pair list's geometry: the drag's
/// f(lambda) K and forcing lead c (FORMULATION.md §5, docs/coupling.md) and the pair's
/// term of the volume-fraction rate (P-20).
template <class Real> struct PairFactors { ColumnOf<Real> relax, lead, term; };

/// Per soil-water pair (core/soil_water_pairs.hpp): its factors, and the impulse of the
/// current drag half-step, always double (both particles receive it: the exchange stays
/// equal and opposite to the last bit).
struct PairScratch {
    RealColumn jx, jy;
    /// The factors in the precision the scratch was sized for (the other stays empty).
    template <class Real> PairFactors<Real>& factors() {
        if constexpr (std::is_same_v<Real, float>)
            return single_;
        else
            return double_;
    }
    void resize(std::size_t pairs, PairPrecision precision);

  private:
    PairFactors<double> double_;
    PairFactors<float> single_;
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

struct SoilScratch {
    RealColumn vx, vy, rho;        ///< evaluated with (predicted)
    RealColumn sxx, syy, sxy, szz; ///< predicted stress after the return mapping
    RealColumn vol;                ///< m / rho
    RealColumn Sxx, Syy, Sxy;      ///< phi sigma / rho^2, the momentum's stress term
    RealColumn Lxx, Lxy, Lyx, Lyy; ///< velocity gradient
    RealColumn smooth[4];          ///< regularised stress before it is copied back
    RealColumn gpx, gpy;           ///< pore-pressure gradient at the particle (coupling)
    /// float mirrors of what the soil sources carry, for the single-precision soil-soil
    /// passes (soil.pair_precision; docs/performance.md, "Precision"); rho_devf is rho
    /// less phi_s0 rho~_s, for the delta term's differences
    FloatColumn xf, yf, mf, rhof, rho_devf, volf, vxf, vyf, Sxxf, Syyf, Sxyf;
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
