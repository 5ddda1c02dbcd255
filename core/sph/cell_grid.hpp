#pragma once
// Cell-linked list with particles sorted by cell (row-major), docs/formulation.md "Kernel and
// neighbour search", "Determinism". Row-major order makes the cells of a neighbour row one
// contiguous index range, so a neighbour loop is a few streams through memory. The sort is a stable
// counting sort, so the neighbour order (and every floating-point sum) is a pure function of the
// particle order before the sort: identical for any thread count or restart.
#include "core/column.hpp"

#include <cassert>
#include <cstdint>
#include <vector>

namespace mixsph {

/// Cells searched on each side of a particle's cell: the cell edge is support / kReach.
/// Smaller cells make the searched area hug the support circle (fewer wasted lanes)
/// but add row ranges. Measured on the 20k-particle dam break, 1 thread, best of 5:
/// kReach 1: 458, 2: 378, 3: 392 ns per particle-step.
inline constexpr int kReach = 2;
inline constexpr int kRows = 2 * kReach + 1;

/// The source index ranges around one target: one contiguous range per cell row, and,
/// next to a periodic edge, the rows' part across the edge, whose sources sit one period
/// away: the loop sees them with the target moved by `wrap_shift` (pair_loop.hpp).
struct RowRanges {
    int begin[kRows];
    int end[kRows];
    int wrap_begin[kRows];
    int wrap_end[kRows];
    double wrap_shift = 0; ///< 0: no part across an edge

    /// Whether any range holds a source.
    bool any() const {
        int n = 0;
        for (int k = 0; k < kRows; ++k)
            n |= end[k] - begin[k];
        if (wrap_shift != 0)
            for (int k = 0; k < kRows; ++k)
                n |= wrap_end[k] - wrap_begin[k];
        return n != 0;
    }
};

/// Grid geometry shared by every particle set (water, soil, walls).
struct CellGrid {
    double x0 = 0, y0 = 0; ///< lower-left corner of the domain
    double cell = 1;       ///< cell edge, >= kernel support / kReach
    double inv_cell = 1;
    int nx = 1, ny = 1;
    /// Periodic in x with this period (= nx cell, the domain's length), or 0: bounded.
    double period_x = 0;

    CellGrid() = default;
    CellGrid(double xmin, double ymin, double xmax, double ymax, double cell_size);
    /// x in [0, length) periodic, y bounded: cells of at least `min_cell` that tile the
    /// period exactly. Throws if the period holds fewer than 2 kReach + 1 cells (a row
    /// would then meet the same source twice).
    static CellGrid periodic_in_x(double length, double ymin, double ymax, double min_cell);
    bool periodic() const { return period_x > 0; }

    double xmax() const { return x0 + nx * cell; }
    double ymax() const { return y0 + ny * cell; }
    bool contains(double x, double y) const {
        return x >= x0 && y >= y0 && x < xmax() && y < ymax();
    }
    /// Column and row of a point's cell, clamped to the grid (callers check contains()
    /// for escapes).
    struct Coords {
        int cx, cy;
    };
    Coords coords_of(double x, double y) const {
        int cx = static_cast<int>((x - x0) * inv_cell);
        int cy = static_cast<int>((y - y0) * inv_cell);
        cx = cx < 0 ? 0 : (cx >= nx ? nx - 1 : cx);
        cy = cy < 0 ? 0 : (cy >= ny ? ny - 1 : cy);
        return {cx, cy};
    }
    /// Cell of a point, clamped to the grid.
    int cell_of(double x, double y) const {
        const Coords c = coords_of(x, y);
        return c.cy * nx + c.cx;
    }
    int num_cells() const { return nx * ny; }
};

/// Where each cell's particles start in one sorted particle set.
struct CellTable {
    std::vector<int> start; ///< size num_cells + 1
    std::vector<int> keys;  ///< the cell of each sorted position, as of the last build

    RowRanges rows_around(const CellGrid& g, double x, double y) const {
        // the coordinates directly: recovering them from the cell index took an integer
        // division, a fifth of this function's time (perf, dam break)
        const auto [cx, cy] = g.coords_of(x, y);
        const int lo = cx >= kReach ? cx - kReach : 0;
        const int hi = cx < g.nx - kReach ? cx + kReach : g.nx - 1;
        RowRanges r; // the wrap ranges are set only when wrap_shift says they are used
        for (int k = 0; k < kRows; ++k) {
            const int row = cy - kReach + k;
            if (row < 0 || row >= g.ny) {
                r.begin[k] = r.end[k] = 0;
                continue;
            }
            r.begin[k] = start[row * g.nx + lo];
            r.end[k] = start[row * g.nx + hi + 1];
        }
        if (g.periodic() && (cx < kReach || cx >= g.nx - kReach)) add_wrap(g, cx, cy, r);
        return r;
    }

  private:
    /// The cells [wlo, whi] at the other end of each row, across the periodic edge.
    void add_wrap(const CellGrid& g, int cx, int cy, RowRanges& r) const {
        int wlo, whi;
        if (cx < kReach) { // left edge: sources near x = L, seen from x + L
            wlo = g.nx + cx - kReach, whi = g.nx - 1;
            r.wrap_shift = g.period_x;
        } else { // right edge: sources near 0, seen from x - L
            wlo = 0, whi = cx + kReach - g.nx;
            r.wrap_shift = -g.period_x;
        }
        for (int k = 0; k < kRows; ++k) {
            const int row = cy - kReach + k;
            r.wrap_begin[k] = r.wrap_end[k] = 0;
            if (row < 0 || row >= g.ny) continue;
            r.wrap_begin[k] = start[row * g.nx + wlo];
            r.wrap_end[k] = start[row * g.nx + whi + 1];
        }
    }
};

/// The row ranges of one source set around a run of targets sorted by cell: the
/// targets of one cell share them, so they are looked up once per cell (a sorted set
/// holds about (h / dx)^2 particles a cell), not once per target. `target_cell` is
/// the target's cell as its own set's last sort found it (CellTable::keys), which holds
/// while the positions are those of that sort.
class RowRangesByCell {
  public:
    RowRangesByCell(const CellTable& sources, const CellGrid& grid)
        : sources_(sources), grid_(grid) {}
    const RowRanges& around(int target_cell, double x, double y) {
        assert(target_cell == grid_.cell_of(x, y) && "the target moved since its sort");
        if (target_cell != cell_) {
            rows_ = sources_.rows_around(grid_, x, y);
            cell_ = target_cell;
        }
        return rows_;
    }

  private:
    const CellTable& sources_;
    const CellGrid& grid_;
    int cell_ = -1;
    RowRanges rows_{};
};

/// Stable counting sort of n points by cell. Fills `table` and `order` (order[new] =
/// old index). Returns the number of points outside the grid (escaped particles).
std::size_t sort_by_cell(const CellGrid& grid, const double* x, const double* y, std::size_t n,
                         CellTable& table, std::vector<int>& order);
/// The same from each point's cell, already computed.
void counting_sort_by_cell(const std::vector<int>& cell, int num_cells, CellTable& table,
                           std::vector<int>& order);

/// Reorders a padded column in place by `order` (scratch is reused between calls).
template <class Column> void permute(Column& col, const std::vector<int>& order, Column& scratch) {
    const std::size_t n = order.size();
    scratch.resize(col.size());
    for (std::size_t i = 0; i < n; ++i)
        scratch[i] = col[order[i]];
    for (std::size_t i = n; i < col.size(); ++i)
        scratch[i] = col[i];
    col.swap(scratch);
}

} // namespace mixsph
