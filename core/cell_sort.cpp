#include "core/cell_sort.hpp"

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
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    sorted_ = key_;
    // A budget of n moves: past it the counting sort is cheaper (after a restore, or
    // the first sort of a built case)
    if (insertion_sort(n))
        table_from_sorted_keys(grid.num_cells(), table);
    else
        sort_by_cell(grid, x, y, n, table, order_);
    changed_.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (order_[i] != static_cast<int>(i)) changed_.push_back(static_cast<int>(i));
    return static_cast<std::size_t>(escaped);
}

bool CellSorter::insertion_sort(std::size_t budget) {
    const std::size_t n = sorted_.size();
    std::size_t moved = 0;
    for (std::size_t i = 1; i < n; ++i) {
        const int k = sorted_[i];
        if (k >= sorted_[i - 1]) continue;
        const int o = order_[i];
        std::size_t j = i;
        // past strictly greater keys only: equal keys keep their order (stability)
        for (; j > 0 && sorted_[j - 1] > k; --j) {
            sorted_[j] = sorted_[j - 1];
            order_[j] = order_[j - 1];
        }
        sorted_[j] = k;
        order_[j] = o;
        moved += i - j;
        if (moved > budget) return false;
    }
    return true;
}

void CellSorter::table_from_sorted_keys(int num_cells, CellTable& table) const {
    auto& start = table.start;
    const int n = static_cast<int>(sorted_.size());
    // start[c] is the first position whose key is at least c: 0 below the occupied
    // span, n above it. A tank is mostly empty cells (the dam break's: 5 per particle),
    // so only the span this build and the last one occupied is rewritten.
    int lo = 0, hi = num_cells;
    if (table.count == n && start.size() == static_cast<std::size_t>(num_cells) + 1 && n > 0) {
        lo = std::min(table.span_lo, sorted_.front());
        hi = std::max(table.span_hi, sorted_.back()) + 1;
    } else {
        start.resize(static_cast<std::size_t>(num_cells) + 1);
    }
    int c = lo;
    for (int i = 0; i < n; ++i) {
        const int k = sorted_[static_cast<std::size_t>(i)];
        if (k < c) continue;
        std::fill(start.begin() + c, start.begin() + k + 1, i);
        c = k + 1;
    }
    std::fill(start.begin() + c, start.begin() + hi + 1, n);
    table.count = n;
    table.span_lo = n > 0 ? sorted_.front() : 0;
    table.span_hi = n > 0 ? sorted_.back() : -1;
}

} // namespace mixsph
