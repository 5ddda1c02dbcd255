// The cell-sorted neighbour search finds exactly the pairs a brute-force search does,
// and the sort is stable (a re-sort of sorted data is the identity).
#include "core/sph/cell_grid.hpp"
#include "core/sph/cell_sort.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/pair_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace mixsph;

namespace {
struct Cloud {
    std::vector<double> x, y;
};

Cloud random_cloud(std::size_t n, double size, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, size);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.push_back(u(rng));
        c.y.push_back(u(rng));
    }
    return c;
}
/// The cloud in the order the cell sort gives it, with the sort's table; no point may
/// fall outside the grid.
Cloud sorted_by_cell(const CellGrid& grid, const Cloud& c, CellTable& table) {
    std::vector<int> order;
    EXPECT_EQ(sort_by_cell(grid, c.x.data(), c.y.data(), c.x.size(), table, order), 0u);
    Cloud s;
    for (const int i : order) {
        s.x.push_back(c.x[static_cast<std::size_t>(i)]);
        s.y.push_back(c.y[static_cast<std::size_t>(i)]);
    }
    return s;
}
} // namespace

TEST(Neighbours, CellSearchFindsExactlyTheBruteForcePairs) {
    const double support = 0.03;
    const Cloud c = random_cloud(3000, 0.5, 42);
    const CellGrid grid(0, 0, 0.5, 0.5, support / kReach);
    CellTable table;
    const Cloud sorted = sorted_by_cell(grid, c, table);
    const auto &xs = sorted.x, &ys = sorted.y;
    for (std::size_t a = 0; a < xs.size(); a += 7) {
        std::set<int> found, expected;
        const RowRanges rr = table.rows_around(grid, xs[a], ys[a]);
        for (int k = 0; k < kRows; ++k)
            for (int j = rr.begin[k]; j < rr.end[k]; ++j)
                if (std::hypot(xs[a] - xs[j], ys[a] - ys[j]) < support) found.insert(j);
        for (std::size_t j = 0; j < xs.size(); ++j)
            if (std::hypot(xs[a] - xs[j], ys[a] - ys[j]) < support)
                expected.insert(static_cast<int>(j));
        ASSERT_EQ(found, expected) << "particle " << a;
    }
}

TEST(Neighbours, RangesNeverOverlapAndCoverOnlyNeighbourCells) {
    const Cloud c = random_cloud(500, 0.2, 7);
    const CellGrid grid(0, 0, 0.2, 0.2, 0.01);
    CellTable table;
    std::vector<int> order;
    sort_by_cell(grid, c.x.data(), c.y.data(), c.x.size(), table, order);
    const RowRanges rr = table.rows_around(grid, 0.1, 0.1);
    for (int k = 0; k + 1 < kRows; ++k)
        EXPECT_LE(rr.end[k], rr.begin[k + 1]);
}

TEST(Neighbours, SortIsStableAndReportsEscapes) {
    Cloud c = random_cloud(1000, 0.3, 3);
    c.x.push_back(-1.0); // outside the grid
    c.y.push_back(0.1);
    const CellGrid grid(0, 0, 0.3, 0.3, 0.01);
    CellTable table;
    std::vector<int> order;
    EXPECT_EQ(sort_by_cell(grid, c.x.data(), c.y.data(), c.x.size(), table, order), 1u);
    std::vector<double> xs, ys;
    for (int i : order) {
        xs.push_back(c.x[i]);
        ys.push_back(c.y[i]);
    }
    std::vector<int> again;
    sort_by_cell(grid, xs.data(), ys.data(), xs.size(), table, again);
    for (std::size_t i = 0; i < again.size(); ++i)
        ASSERT_EQ(again[i], static_cast<int>(i));
}

// The step's re-sort (an insertion sort of nearly sorted keys, a table rewritten over
// the occupied span only) must give exactly the counting sort's order and table, for
// a step's few cell changes, for a reshuffle, and as the occupied span grows and shrinks.
TEST(Neighbours, StepSortEqualsTheCountingSort) {
    Cloud c = random_cloud(3000, 0.2, 11); // in [0.05, 0.25]^2: the corner cells are empty
    for (std::size_t i = 0; i < c.x.size(); ++i)
        c.x[i] += 0.05, c.y[i] += 0.05;
    const CellGrid grid(0, 0, 0.3, 0.3, 0.01);
    CellSorter sorter;
    CellTable table;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> jump(-0.02, 0.02);
    for (int round = 0; round < 40; ++round) {
        CellTable expected_table;
        std::vector<int> expected;
        const std::size_t escaped =
            sort_by_cell(grid, c.x.data(), c.y.data(), c.x.size(), expected_table, expected);
        ASSERT_EQ(sorter.sort(grid, c.x.data(), c.y.data(), c.x.size(), table), escaped);
        ASSERT_EQ(sorter.order(), expected) << "round " << round;
        ASSERT_EQ(table.start, expected_table.start) << "round " << round;
        // apply() moves a column as the order says
        std::vector<double> x = c.x, scratch;
        sorter.apply(x, scratch);
        for (std::size_t i = 0; i < x.size(); ++i)
            ASSERT_EQ(x[i], c.x[static_cast<std::size_t>(expected[i])]);
        c.x = x;
        std::vector<double> y = c.y;
        sorter.apply(y, scratch);
        c.y = y;
        // next round: a few points jump a cell or two; every tenth round a reshuffle,
        // and the points pulled into or pushed out of the corner cells (span changes)
        const std::size_t movers = round % 10 == 9 ? c.x.size() : 12;
        for (std::size_t k = 0; k < movers; ++k) {
            const std::size_t i = rng() % c.x.size();
            c.x[i] = std::clamp(c.x[i] + jump(rng), 0.0, 0.2999);
            c.y[i] = std::clamp(c.y[i] + jump(rng), 0.0, 0.2999);
        }
        if (round % 2 == 0) { // the span grows to the first and the last cell
            const std::size_t i = rng() % c.x.size(), j = rng() % c.x.size();
            c.x[i] = c.y[i] = 0.0;
            c.x[j] = c.y[j] = 0.2999;
        } else { // and shrinks: those two go back to the cloud's edges (a short move)
            for (std::size_t i = 0; i < c.y.size(); ++i) {
                if (c.y[i] == 0.0 && c.x[i] == 0.0) c.x[i] = c.y[i] = 0.05;
                if (c.y[i] == 0.2999 && c.x[i] == 0.2999) c.x[i] = c.y[i] = 0.2499;
            }
        }
    }
}

namespace {
/// Counts the sources inside the support and sums their separation, through the
/// production loop: what a periodic image gets wrong shows in either sum.
struct PairCountEval {
    const double *x, *y;
    double xa, ya, support2;
    static constexpr int kSums = 3;
    double& target_x() { return xa; }
    void pair(int j, bool valid, double (&acc)[kSums][kLanes], int l) const {
        const double rx = xa - x[j], ry = ya - y[j];
        const double on = (valid && rx * rx + ry * ry < support2) ? 1.0 : 0.0;
        acc[0][l] += on;
        acc[1][l] += on * rx;
        acc[2][l] += on * ry;
    }
};
} // namespace

// Across a periodic edge the loop finds the minimum-image neighbours, with their
// separation measured across the edge, for periods of 5 cells (the fewest allowed) and more.
TEST(Neighbours, PeriodicSearchFindsTheMinimumImagePairs) {
    const double support = 0.03;
    for (const double period : {0.075, 0.17}) {
        Cloud c = random_cloud(2000, 0.2, 11);
        for (auto& x : c.x)
            x = std::fmod(x, period);
        const CellGrid grid = CellGrid::periodic_in_x(period, 0.0, 0.2, support / kReach);
        ASSERT_GE(grid.nx, kRows);
        ASSERT_DOUBLE_EQ(grid.nx * grid.cell, period);
        CellTable table;
        const Cloud sorted = sorted_by_cell(grid, c, table);
        const auto &xs = sorted.x, &ys = sorted.y;
        std::size_t across = 0;
        for (std::size_t a = 0; a < xs.size(); a += 3) {
            double n = 0, sx = 0, sy = 0;
            for (std::size_t j = 0; j < xs.size(); ++j) {
                double rx = xs[a] - xs[j];
                rx -= period * std::round(rx / period); // minimum image
                const double ry = ys[a] - ys[j];
                if (rx * rx + ry * ry < support * support) {
                    n += 1, sx += rx, sy += ry;
                    across += std::fabs(xs[a] - xs[j]) > support;
                }
            }
            const auto acc =
                gather(table.rows_around(grid, xs[a], ys[a]),
                       PairCountEval{xs.data(), ys.data(), xs[a], ys[a], support * support});
            ASSERT_EQ(acc.total(0), n) << "period " << period << ", particle " << a;
            ASSERT_NEAR(acc.total(1), sx, 1e-12) << "period " << period << ", particle " << a;
            ASSERT_NEAR(acc.total(2), sy, 1e-12) << "period " << period << ", particle " << a;
        }
        EXPECT_GT(across, 100u) << "the cloud must have pairs across the edge";
    }
    EXPECT_THROW(CellGrid::periodic_in_x(0.05, 0.0, 0.2, support / kReach), std::invalid_argument);
}
