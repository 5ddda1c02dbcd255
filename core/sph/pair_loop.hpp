#pragma once
// The neighbour loop, written once (after HOOMD-blue's evaluator pattern). A pass is
// an evaluator struct whose pair(j, valid, acc, lane) adds one source particle's terms
// to per-lane sums of ONE target particle (gather only, docs/formulation.md "Determinism"). The
// loop walks the contiguous row ranges in fixed-width lane blocks; lane sums are reduced in a fixed
// order, so results do not depend on threads or alignment.
#include "core/column.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/sph/kernel.hpp"

#include <cmath>
#include <type_traits>
#include <utility>

namespace mixsph {

/// A pass's sums for one target, each reduced over the lanes in lane order.
template <int K, class Real = double> struct PairSums {
    Real v[K] = {};
    Real total(int k) const { return v[k]; }
};

/// Geometry of one (target a, source b) pair, masked: every kernel quantity is 0 when
/// the pair is invalid (past the range end) or outside the support. Real is double, or
/// float in the single-precision passes (docs/performance.md, "Precision").
template <class Real> struct PairGeometryT {
    Real rx, ry, r2, r;
    Real on; ///< 1 inside the support, else 0
    Real F;  ///< (dW/dr)/r, so grad_a W_ab = (rx, ry) F
    Real W;
};
using PairGeometry = PairGeometryT<double>;

/// K is the kernel (WendlandQuintic2D) or its constants in the pass's type (KernelScalars).
template <class K, class Real>
inline PairGeometryT<Real> pair_geometry(const K& k, Real xa, Real ya, Real xb, Real yb,
                                         bool valid) {
    PairGeometryT<Real> g;
    g.rx = xa - xb;
    g.ry = ya - yb;
    g.r2 = g.rx * g.rx + g.ry * g.ry;
    g.on = (valid && g.r2 < k.support2) ? Real(1) : Real(0);
    g.r = std::sqrt(g.r2);
    Real q = g.r * k.inv_h;
    q = q < Real(2) ? q : Real(2);
    const Real t = Real(1) - Real(0.5) * q;
    const Real t3 = t * t * t;
    g.F = Real(-5) * k.alpha_d * k.inv_h * k.inv_h * t3 * g.on;
    g.W = k.alpha_d * t3 * t * (Real(2) * q + Real(1)) * g.on;
    return g;
}

/// Whether source (xb, yb) lies beyond the support of (xa, ya): an evaluator's
/// `outside(j)`, with which the loop skips blocks of sources that add only zeros.
template <class K, class Real>
inline bool beyond_support(const K& k, Real xa, Real ya, Real xb, Real yb) {
    const Real rx = xa - xb, ry = ya - yb;
    return rx * rx + ry * ry >= k.support2;
}

/// The arithmetic type of an evaluator: its `Real` if it declares one, else double.
template <class E, class = void> struct real_of { using type = double; };
template <class E> struct real_of<E, std::void_t<typename E::Real>> {
    using type = typename E::Real;
};

/// Whether an evaluator offers `bool outside(int j) const` (source j beyond the support),
/// opting in to the block skip. Worth it where many blocks lie wholly outside, as in the
/// water-water rates pass (-10% on it); the drag passes, whose blocks nearly all hold
/// pairs, ran 15% slower with it (docs/performance.md).
template <class E, class = void> struct has_outside : std::false_type {};
template <class E>
struct has_outside<E, std::void_t<decltype(std::declval<const E&>().outside(0))>> : std::true_type {
};

namespace detail {
/// Out of line on purpose: inlined, GCC 12 no longer vectorises the lane loop after it.
template <class Eval> [[gnu::noinline]] bool any_inside(const Eval& e, int jb, int rem) {
    int in = 0;
    for (int l = 0; l < kLanes; ++l)
        in |= (l < rem) & !e.outside(jb + l);
    return in != 0;
}

template <class Eval, class Real, int K>
inline void accumulate_rows(const int* begin, const int* end_of, const Eval& e,
                            Real (&acc)[K][kLanes]) {
    for (int k = 0; k < kRows; ++k) {
        const int end = end_of[k];
        for (int jb = begin[k]; jb < end; jb += kLanes) {
            const int rem = end - jb;
            if constexpr (has_outside<Eval>::value) {
                // a block with no lane inside the support adds only zeros: skip it. Only
                // the outer rows have such blocks (their row ends); in the inner rows
                // nearly every block holds a pair, and the test would cost more than it saves
                if ((k == 0 || k == kRows - 1) && !any_inside(e, jb, rem)) continue;
            }
            // the evaluator adds into acc[.][l] itself: a per-lane `out` array is not
            // kept in registers by GCC past 8 or 9 sums, and the loop then stays scalar
#pragma omp simd
            for (int l = 0; l < kLanes; ++l)
                e.pair(jb + l, l < rem, acc, l);
        }
    }
}
} // namespace detail

/// Runs a pair evaluator over the kRows row ranges and returns its lane-reduced sums.
/// Eval provides `static constexpr int kSums`, a const
/// `void pair(int j, bool valid, Real (&acc)[kSums][kLanes], int l)` that adds one pair's
/// terms to lane l's sums (an invalid lane adds zeros),
/// and `target_x()`, the target's x, which the loop moves by one period for the
/// sources across a periodic edge (the pair terms see only x_a - x_b).
/// The sums live in a local array so the compiler can prove they alias nothing (and so
/// that the evaluator's members are loop invariants without a copy of it).
template <class Eval>
inline PairSums<Eval::kSums, typename real_of<Eval>::type> gather(const RowRanges& rr,
                                                                  const Eval& e) {
    constexpr int K = Eval::kSums;
    using Real = typename real_of<Eval>::type;
    PairSums<K, Real> result;
    // No candidates (a water particle far from the walls, in the wall pass): zeros, as
    // the loop would give, without the lane sums
    if (!rr.any()) return result;
    Real acc[K][kLanes] = {}; // local, not the return slot: provably unaliased
    detail::accumulate_rows(rr.begin, rr.end, e, acc);
    if (rr.wrap_shift != 0) [[unlikely]] {
        // the rows' parts across a periodic edge, seen from the target one period away
        Eval across = e;
        across.target_x() += static_cast<Real>(rr.wrap_shift);
        detail::accumulate_rows(rr.wrap_begin, rr.wrap_end, across, acc);
    }
    for (int q = 0; q < K; ++q) {
        Real t = 0;
        for (int l = 0; l < kLanes; ++l)
            t += acc[q][l];
        result.v[q] = t;
    }
    return result;
}

} // namespace mixsph
