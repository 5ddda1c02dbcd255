#include "core/coupling/soil_water_pairs.hpp"

#include "core/sph/pair_loop.hpp"
#include "core/sph/region_guard.hpp"

#include <algorithm>
#include <omp.h>

namespace mixsph {

namespace {
template <class T, class U>
void copy_into(const std::vector<T>& from, std::size_t n, U& to, std::size_t at) {
    std::copy(from.begin(), from.begin() + static_cast<long>(n),
              to.begin() + static_cast<long>(at));
}

template <class Real> void resize_geometry(SoilWaterGeometry<Real>& g, std::size_t n) {
    for (auto* v : {&g.W, &g.F, &g.rx, &g.ry})
        v->resize(n);
}

/// The kernel values of n pairs from their double separations, stored from slot `at`
/// in Real: one vectorised loop.
template <class Real>
void store_geometry(const WendlandQuintic2D& kernel, const double* rx, const double* ry,
                    std::size_t n, SoilWaterGeometry<Real>& g, std::size_t at) {
    Real *pW = g.W.data() + at, *pF = g.F.data() + at;
    Real *px = g.rx.data() + at, *py = g.ry.data() + at;
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
        const PairGeometry e = pair_geometry(kernel, rx[k], ry[k], 0.0, 0.0, true);
        pW[k] = static_cast<Real>(e.W);
        pF[k] = static_cast<Real>(e.F);
        px[k] = static_cast<Real>(rx[k]);
        py[k] = static_cast<Real>(ry[k]);
    }
}
} // namespace

/// Appends the water of one row range inside the support (r^2 < (2h)^2), without a
/// branch per candidate: each is written, and the count moves on only if it is a pair.
/// Only the separation here; the kernel values follow for the whole list in one
/// vectorised loop (a scan that also evaluated them cost 1.6 times as much).
void SoilWaterPairs::Piece::scan(double support2, double xi, double yi, const double* wx,
                                 const double* wy, int begin, int end, int& n) {
    const std::size_t room = used + static_cast<std::size_t>(end - begin);
    if (room > water.size()) {
        const std::size_t grown = room + room / 4; // warm after a few steps; memory matters at 1M
        water.resize(grown), rx.resize(grown), ry.resize(grown);
    }
    std::size_t k = used;
    int* wi = water.data();
    double *rxk = rx.data(), *ryk = ry.data();
    for (int j = begin; j < end; ++j) {
        const double dx = xi - wx[j], dy = yi - wy[j];
        wi[k] = j, rxk[k] = dx, ryk[k] = dy;
        k += dx * dx + dy * dy < support2 ? 1 : 0;
    }
    n += static_cast<int>(k - used);
    used = k;
}

void SoilWaterPairs::build(const WendlandQuintic2D& kernel, const CellGrid& grid,
                           const double* soil_x, const double* soil_y, const int* soil_cell,
                           long num_soil, const double* water_x, const double* water_y,
                           long num_water, const CellTable& water_cells, const ThreadSplit& split,
                           PairPrecision precision) {
    const bool single = precision == PairPrecision::Single;
    pieces_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    soil_begin.assign(static_cast<std::size_t>(num_soil) + 1, 0);
    RegionGuard guard; // the pieces grow inside the region (out of memory: a message)
#pragma omp parallel
    {
        // each thread's pairs are one contiguous piece of the list; the pieces join in order
        const int nt = omp_get_num_threads(), t = omp_get_thread_num();
        const ThreadSplit::Range mine = split.range(num_soil);
        Piece& f = pieces_[static_cast<std::size_t>(t)];
        guard.run([&] {
            f.used = 0;
            f.count.assign(static_cast<std::size_t>(mine.last - mine.first), 0);
            RowRangesByCell water_rows(water_cells, grid);
            for (long i = mine.first; i < mine.last; ++i) {
                const double xi = soil_x[i], yi = soil_y[i];
                const RowRanges& rr = water_rows.around(soil_cell[i], xi, yi);
                int& n = f.count[static_cast<std::size_t>(i - mine.first)];
                for (int k = 0; k < kRows; ++k)
                    f.scan(kernel.support2, xi, yi, water_x, water_y, rr.begin[k], rr.end[k], n);
                if (rr.wrap_shift != 0) // across a periodic edge: the soil one period away
                    for (int k = 0; k < kRows; ++k)
                        f.scan(kernel.support2, xi + rr.wrap_shift, yi, water_x, water_y,
                               rr.wrap_begin[k], rr.wrap_end[k], n);
            }
        });
#pragma omp barrier
#pragma omp single
        guard.run([&] {
            if (!guard.ok()) return;
            long offset = 0;
            for (int u = 0; u < nt; ++u) {
                const Piece& g = pieces_[static_cast<std::size_t>(u)];
                const auto first = static_cast<std::size_t>(split.range_of(num_soil, u, nt).first);
                for (std::size_t q = 0; q < g.count.size(); ++q) {
                    soil_begin[first + q] = static_cast<int>(offset);
                    offset += g.count[q];
                }
            }
            soil_begin[static_cast<std::size_t>(num_soil)] = static_cast<int>(offset);
            const auto np = static_cast<std::size_t>(offset);
            water.resize(np), soil.resize(np);
            single ? resize_geometry(single_, np) : resize_geometry(double_, np);
        });
        // (the single's end is a barrier: every thread sees the same ok())
        if (guard.ok()) {
            const auto at =
                static_cast<std::size_t>(soil_begin[static_cast<std::size_t>(mine.first)]);
            copy_into(f.water, f.used, water, at);
            for (long i = mine.first; i < mine.last; ++i)
                std::fill(soil.begin() + soil_begin[static_cast<std::size_t>(i)],
                          soil.begin() + soil_begin[static_cast<std::size_t>(i) + 1],
                          static_cast<int>(i));
            // the kernel values of the pairs just copied (each thread its own piece)
            if (single)
                store_geometry(kernel, f.rx.data(), f.ry.data(), f.used, single_, at);
            else
                store_geometry(kernel, f.rx.data(), f.ry.data(), f.used, double_, at);
        }
    }
    guard.rethrow();
    build_water_major(num_water, split);
}

void SoilWaterPairs::build_water_major(long num_water, const ThreadSplit& split) {
    // A stable counting sort of the pairs by water particle, in parallel over the parts
    // of the list. Each thread counts its part, the counts are summed water by water in
    // thread order, and each thread then fills from where the earlier parts end: the
    // serial sort's result on any thread count.
    const long np = static_cast<long>(water.size());
    water_begin.assign(static_cast<std::size_t>(num_water) + 1, 0);
    by_water.resize(water.size());
    fill_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    RegionGuard guard;
#pragma omp parallel
    {
        const long nt = omp_get_num_threads(), t = omp_get_thread_num();
        const ThreadSplit::Range mine = split.range(np);
        std::vector<int>& next = fill_[static_cast<std::size_t>(t)];
        guard.run([&] {
            next.assign(static_cast<std::size_t>(num_water), 0);
            for (long p = mine.first; p < mine.last; ++p)
                ++next[static_cast<std::size_t>(water[static_cast<std::size_t>(p)])];
        });
#pragma omp barrier
#pragma omp single
        guard.run([&] {
            if (!guard.ok()) return;
            int offset = 0;
            contact.clear();
            for (long a = 0; a < num_water; ++a) {
                water_begin[static_cast<std::size_t>(a)] = offset;
                const int before = offset;
                for (long u = 0; u < nt; ++u) { // counts -> each half's first slot
                    int& c = fill_[static_cast<std::size_t>(u)][static_cast<std::size_t>(a)];
                    const int n = c;
                    c = offset;
                    offset += n;
                }
                if (offset > before) contact.push_back(static_cast<int>(a));
            }
            water_begin[static_cast<std::size_t>(num_water)] = offset;
        });
        if (guard.ok())
            for (long p = mine.first; p < mine.last; ++p) {
                const auto a = static_cast<std::size_t>(water[static_cast<std::size_t>(p)]);
                by_water[static_cast<std::size_t>(next[a]++)] = static_cast<int>(p);
            }
    }
    guard.rethrow();
}

} // namespace mixsph
