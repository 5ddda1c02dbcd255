#pragma once
// The soil-water pairs inside the kernel support, listed once per particle positions
// (docs/coupling.md, "The coupling runs over a pair list"). From the sort to the next
// drift the positions do not change, and in that time the coupling visits the same
// pairs eight times: three drag half-steps, two stiffness sums, the volume-fraction
// rate and the pore-pressure gradient. Listing each pair with its kernel geometry once
// replaces a neighbour search and a kernel evaluation per pair in each of them, and each
// pair's drag impulse is computed once for both of its particles, so the exchange is
// equal and opposite by construction. The geometry is stored in float by default
// (coupling.pair_precision): the passes stream it, and at a few hundred thousand
// particles it outgrows the caches.
//
// Order (docs/formulation.md "Determinism"): soil-major, soil particles ascending, each one's water
// in the neighbour loop's row order; the water-major view lists each water particle's pairs in soil
// order. Both are functions of the sorted state only, so every sum over them is the same on any
// thread count and after a restart.
#include "core/column.hpp"
#include "core/params.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/thread_split.hpp"

#include <type_traits>
#include <vector>

namespace mixsph {

/// The pairs' kernel geometry in the precision coupling.pair_precision stores it in:
/// computed in double from the double separation, then rounded once.
template <class Real> struct SoilWaterGeometry {
    ColumnOf<Real> W;      ///< per pair: W_ia (> 0)
    ColumnOf<Real> F;      ///< per pair: (dW/dr) / r
    ColumnOf<Real> rx, ry; ///< per pair: x_i - x_a (soil minus water, across an edge when
                           ///< periodic)
};

struct SoilWaterPairs {
    std::vector<int> soil_begin;  ///< soil i's pairs: [soil_begin[i], soil_begin[i + 1])
    std::vector<int> water;       ///< per pair: its water particle
    std::vector<int> soil;        ///< per pair: its soil particle
    std::vector<int> water_begin; ///< water a's pairs: by_water[water_begin[a] .. [a + 1])
    std::vector<int> by_water;    ///< pair indices, water-major
    std::vector<int> contact;     ///< water particles with at least one pair, ascending

    std::size_t size() const { return water.size(); }

    /// The geometry in the precision the list was built in (the other one stays empty).
    template <class Real> const SoilWaterGeometry<Real>& geometry() const {
        if constexpr (std::is_same_v<Real, float>)
            return single_;
        else
            return double_;
    }

    /// Lists every (soil i, water a) with |x_i - x_a|^2 < (2h)^2. `split` gives each
    /// thread its range of the soil to scan and of the pairs to sort; the list is the
    /// same for any split (the pieces join in thread order). `soil_cell` is each soil
    /// particle's cell (the soil's CellTable::keys for the positions given); `precision`
    /// the geometry's storage.
    void build(const WendlandQuintic2D& kernel, const CellGrid& grid, const double* soil_x,
               const double* soil_y, const int* soil_cell, long num_soil, const double* water_x,
               const double* water_y, long num_water, const CellTable& water_cells,
               const ThreadSplit& split = {}, PairPrecision precision = PairPrecision::Double);

  private:
    /// One thread's pairs, for a contiguous range of soil particles. The arrays only
    /// grow (`used` of them hold pairs): no allocation or zero-fill once warm.
    struct alignas(64) Piece { // one cache line or more each: the threads write their own
        std::vector<int> water;
        std::vector<double> rx, ry;
        std::size_t used = 0;
        std::vector<int> count; ///< pairs per soil particle of the range
        void scan(double support2, double xi, double yi, const double* wx, const double* wy,
                  int begin, int end, int& n);
    };
    SoilWaterGeometry<double> double_;
    SoilWaterGeometry<float> single_;
    std::vector<Piece> pieces_;          ///< one per thread
    std::vector<std::vector<int>> fill_; ///< per thread: next water-major slot per water
    void build_water_major(long num_water, const ThreadSplit& split);
};

} // namespace mixsph
