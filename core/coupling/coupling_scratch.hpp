#pragma once
// The coupling's per-step derived arrays: per particle (the drag) and per soil-water
// pair. Recomputed from the state after every drift, never saved.
#include "core/column.hpp"
#include "core/params.hpp"

#include <cstddef>
#include <type_traits>

namespace mixsph {

/// What the implicit drag step needs of a particle (docs/formulation.md "Coupling",
/// docs/coupling.md): its pair weight (C_a V_a for water, V_i for soil, so that a pair's K_ai = C_a
/// V_a V_i W_ai is the same product from both sides), its drag stiffness Lambda = sum K / m and its
/// decay, and the walls' factor of its weight (set with the pair list, per drift). For the water,
/// set only for the particles in contact with soil: nothing reads others.
struct DragScratch {
    RealColumn weight, lambda;
    RealColumn decay; ///< exp(-Lambda tau)
    RealColumn share; ///< 1 / sqrt(1 - the walls' share of the support)
    void resize(std::size_t n);
};

/// Per soil-water pair, in the storage precision of the pair list's geometry: the drag's
/// f(lambda) K and forcing lead c (docs/formulation.md "Coupling", docs/coupling.md) and the pair's
/// term of the volume-fraction rate (paper Eq. (20)).
template <class Real> struct PairFactors { ColumnOf<Real> relax, lead, term; };

/// Per soil-water pair (core/coupling/soil_water_pairs.hpp): its factors, and the impulse of the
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

} // namespace mixsph
