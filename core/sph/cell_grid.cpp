#include "core/sph/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mixsph {

CellGrid::CellGrid(double xmin, double ymin, double xmax, double ymax, double cell_size)
    : x0(xmin), y0(ymin), cell(cell_size), inv_cell(1.0 / cell_size) {
    nx = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell_size)));
    ny = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell_size)));
}

CellGrid CellGrid::periodic_in_x(double length, double ymin, double ymax, double min_cell) {
    const int n = static_cast<int>(std::floor(length / min_cell * (1 + 1e-12)));
    if (n < kRows)
        throw std::invalid_argument("a periodic length of " + std::to_string(length) +
                                    " m holds fewer than " + std::to_string(kRows) + " cells of " +
                                    std::to_string(min_cell) + " m");
    CellGrid g(0.0, ymin, length, ymax, length / n);
    g.nx = n;
    g.period_x = length;
    return g;
}

std::size_t sort_by_cell(const CellGrid& grid, const double* x, const double* y, std::size_t n,
                         CellTable& table, std::vector<int>& order) {
    std::vector<int> cell(n);
    std::size_t escaped = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!grid.contains(x[i], y[i])) ++escaped;
        cell[i] = grid.cell_of(x[i], y[i]);
    }
    counting_sort_by_cell(cell, grid.num_cells(), table, order);
    return escaped;
}

void counting_sort_by_cell(const std::vector<int>& cell, int num_cells, CellTable& table,
                           std::vector<int>& order) {
    const std::size_t n = cell.size();
    table.start.assign(static_cast<std::size_t>(num_cells) + 1, 0);
    int lo = num_cells, hi = -1; // the occupied cells' span
    for (const int c : cell) {
        lo = c < lo ? c : lo;
        hi = c > hi ? c : hi;
        ++table.start[c + 1];
    }
    // Prefix sums over that span only: below it every start is 0, above it n. A tank
    // is mostly empty cells (the dam break's: 5 per particle), and the serial sum over
    // all of them was half of this function's time.
    for (int c = lo; c <= hi; ++c)
        table.start[c + 1] += table.start[c];
    if (hi >= 0) std::fill(table.start.begin() + hi + 2, table.start.end(), static_cast<int>(n));
    order.resize(n);
    table.keys.resize(n);
    if (n == 0) return;
    std::vector<int> fill(table.start.begin() + lo, table.start.begin() + hi + 1);
    for (std::size_t i = 0; i < n; ++i) {
        const int k = fill[cell[i] - lo]++;
        order[k] = static_cast<int>(i);
        table.keys[k] = cell[i];
    }
}

} // namespace mixsph
