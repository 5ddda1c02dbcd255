#pragma once
// The per-step re-sort of a particle set by cell (docs/formulation.md "Determinism"), made cheap
// for what a step does to the order: between two steps a particle moves about 1e-3 of a cell, so a
// few dozen of 20,000 change cell and the rest keep their order.
//
// The result is the stable sort by cell, which is unique: whichever way it is reached
// (an insertion sort of the nearly sorted keys, or the counting sort of cell_grid.hpp
// when many particles moved), the order, and every sum that follows it, is the same.
#include "core/sph/cell_grid.hpp"

#include <cstddef>
#include <vector>

namespace mixsph {

class CellSorter {
  public:
    /// Sorts n points by cell: fills `table` and order() (order[new] = old index).
    /// Returns the number of points outside the grid (escaped particles).
    std::size_t sort(const CellGrid& grid, const double* x, const double* y, std::size_t n,
                     CellTable& table);

    const std::vector<int>& order() const { return order_; }
    /// Whether the sort left every particle where it was.
    bool identity() const { return changed_.empty(); }

    /// Reorders a padded column in place by order(). Only the changed positions are
    /// moved when they are few (a step's re-sort); `scratch` is reused between calls.
    template <class Column> void apply(Column& col, Column& scratch) const {
        if (changed_.empty()) return;
        if (changed_.size() * 2 > order_.size()) {
            permute(col, order_, scratch);
            return;
        }
        const std::size_t m = changed_.size();
        scratch.resize(m);
        for (std::size_t j = 0; j < m; ++j)
            scratch[j] =
                col[static_cast<std::size_t>(order_[static_cast<std::size_t>(changed_[j])])];
        for (std::size_t j = 0; j < m; ++j)
            col[static_cast<std::size_t>(changed_[j])] = scratch[j];
    }

  private:
    /// Stable insertion sort of `keys` and order_ together, giving up (false) once it
    /// has moved more than `budget` entries: the cost is n plus the distance the movers
    /// travel.
    bool insertion_sort(std::vector<int>& keys, std::size_t budget);
    /// The table's starts from its sorted keys; `valid`: the table holds a build of as
    /// many points, whose occupied span was [old_lo, old_hi].
    static void table_from_sorted_keys(int num_cells, bool valid, int old_lo, int old_hi,
                                       CellTable& table);

    std::vector<int> key_; ///< cell of each point, in the old order
    std::vector<int> order_;
    std::vector<int> changed_; ///< the new positions whose particle changed, ascending
};

} // namespace mixsph
