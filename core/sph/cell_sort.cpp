#include "core/sph/cell_sort.hpp"

#include <algorithm>
#include <numeric>

namespace mixsph {

std::size_t CellSorter::sort(const CellGrid& grid, const double* x, const double* y, std::size_t n,
                             CellTable& table) {
    key_.resize(n);
    const long nl = static_cast<long>(n);
    long escaped = 0; // an integer sum: the same on any thread count
#pragma omp parallel for schedule(static) reduction(+ : escaped) if (nl > 8192)
    for (long i = 0; i < nl; ++i) {
        escaped += grid.contains(x[i], y[i]) ? 0 : 1;
        key_[static_cast<std::size_t>(i)] = grid.cell_of(x[i], y[i]);
    }
    const std::size_t num_cells = static_cast<std::size_t>(grid.num_cells());
    const bool table_valid = table.start.size() == num_cells + 1 && table.keys.size() == n;
    const bool order_was_identity = changed_.empty() && order_.size() == n;
    changed_.clear();
    // No particle changed cell since the last build (most steps of a slow flow): the
    // order and the table stand as they are
    if (table_valid && key_ == table.keys) {
        if (!order_was_identity) {
            order_.resize(n);
            std::iota(order_.begin(), order_.end(), 0);
        }
        return static_cast<std::size_t>(escaped);
    }
    // the span the last build occupied, which a rebuild must clear
    const int old_lo = table_valid && n > 0 ? table.keys.front() : 0;
    const int old_hi = table_valid && n > 0 ? table.keys.back() : static_cast<int>(num_cells) - 1;
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    table.keys = key_;
    // A budget of n moves: past it the counting sort is cheaper (after a restore, or
    // the first sort of a built case)
    if (insertion_sort(table.keys, n))
        table_from_sorted_keys(static_cast<int>(num_cells), table_valid, old_lo, old_hi, table);
    else
        counting_sort_by_cell(key_, static_cast<int>(num_cells), table, order_);
    for (std::size_t i = 0; i < n; ++i)
        if (order_[i] != static_cast<int>(i)) changed_.push_back(static_cast<int>(i));
    return static_cast<std::size_t>(escaped);
}

bool CellSorter::insertion_sort(std::vector<int>& keys, std::size_t budget) {
    const std::size_t n = keys.size();
    std::size_t moved = 0;
    for (std::size_t i = 1; i < n; ++i) {
        const int k = keys[i];
        if (k >= keys[i - 1]) continue;
        const int o = order_[i];
        std::size_t j = i;
        // past strictly greater keys only: equal keys keep their order (stability)
        for (; j > 0 && keys[j - 1] > k; --j) {
            keys[j] = keys[j - 1];
            order_[j] = order_[j - 1];
        }
        keys[j] = k;
        order_[j] = o;
        moved += i - j;
        if (moved > budget) return false;
    }
    return true;
}

void CellSorter::table_from_sorted_keys(int num_cells, bool valid, int old_lo, int old_hi,
                                        CellTable& table) {
    auto& start = table.start;
    const auto& keys = table.keys;
    const int n = static_cast<int>(keys.size());
    // start[c] is the first position whose key is at least c: 0 below the occupied
    // span, n above it. A tank is mostly empty cells (the dam break's: 5 per particle),
    // so only the span this build and the last one occupied is rewritten.
    int lo = 0, hi = num_cells;
    if (valid && n > 0) {
        lo = std::min(old_lo, keys.front());
        hi = std::max(old_hi, keys.back()) + 1;
    } else {
        start.resize(static_cast<std::size_t>(num_cells) + 1);
    }
    int c = lo;
    for (int i = 0; i < n; ++i) {
        const int k = keys[static_cast<std::size_t>(i)];
        if (k < c) continue;
        std::fill(start.begin() + c, start.begin() + k + 1, i);
        c = k + 1;
    }
    std::fill(start.begin() + c, start.begin() + hi + 1, n);
}

} // namespace mixsph
