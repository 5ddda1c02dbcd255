#pragma once
// Contiguous per-thread ranges of a loop, sized by each thread's measured speed.
//
// Static halves keep a particle's cache lines on the core that wrote them (kick, EOS,
// rates, kick again: docs/performance.md), but on a VM whose vCPUs run at
// different speeds (30% apart for hours here) the fast core then waits at every barrier.
// The split keeps the ranges contiguous and moves their boundaries toward the slower
// thread, from the busy time each thread reports for one timed loop a step.
//
// No result depends on the split: every loop that uses it writes each index's result
// whole, from inputs no other index of the loop writes (docs/formulation.md "Determinism").
#include <algorithm>
#include <omp.h>
#include <vector>

namespace mixsph {

class ThreadSplit {
  public:
    /// [first, last), iterable: `#pragma omp parallel` over `for (long i : split.range(n))`
    /// gives each thread of the region its own part.
    struct Range {
        long first, last;
        struct Iterator {
            long i;
            long operator*() const { return i; }
            Iterator& operator++() {
                ++i;
                return *this;
            }
            bool operator!=(const Iterator& o) const { return i != o.i; }
        };
        Iterator begin() const { return {first}; }
        Iterator end() const { return {last}; }
    };
    /// Boundaries fall on multiples of this (64 bytes of float, two lines of double): no
    /// line written by two threads, and the vector loops keep their alignment.
    static constexpr long kGrain = 16;

    /// This thread's part of [0, n); call inside a parallel region. Equal parts until
    /// the split has been measured for this team size.
    Range range(long n) const { return range_of(n, omp_get_thread_num(), omp_get_num_threads()); }

    /// Thread t's part of [0, n) in a team of T.
    Range range_of(long n, int t, int T) const {
        const auto at = [&](int k) {
            if (k >= T) return n;
            const double f =
                measured(T) ? bound_[static_cast<std::size_t>(k)] : static_cast<double>(k) / T;
            return std::min(n,
                            static_cast<long>(f * static_cast<double>(n) / kGrain + 0.5) * kGrain);
        };
        return {at(t), at(t + 1)};
    }

    /// Times the enclosing scope for the split: construct it inside the region, before
    /// this thread's part of the timed loop.
    class Busy {
      public:
        explicit Busy(ThreadSplit& split) : split_(split), start_(omp_get_wtime()) {}
        ~Busy() { split_.record(omp_get_wtime() - start_); }
        Busy(const Busy&) = delete;
        Busy& operator=(const Busy&) = delete;

      private:
        ThreadSplit& split_;
        double start_;
    };

    /// This thread's busy time over its range of the timed loop (inside the region).
    void record(double seconds) {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        if (t < busy_.size()) busy_[t] = seconds;
        if (t == 0) team_ = omp_get_num_threads(); // one writer: no race on it
    }

    /// Outside the region, after the timed loop: each thread's new share in proportion
    /// to its speed (share / time), blended with the old so that one preempted step
    /// moves the boundary only part of the way.
    void rebalance() {
        const int T = team_;
        const auto nt = static_cast<std::size_t>(T);
        if (T < 2 || busy_.size() < nt) return;
        if (!measured(T)) {
            bound_.assign(nt + 1, 0.0);
            for (std::size_t k = 0; k <= nt; ++k)
                bound_[k] = static_cast<double>(k) / T;
        }
        speed_.resize(nt); // a member: no allocation in the four rebalances a step
        double total = 0;
        for (std::size_t k = 0; k < nt; ++k) {
            if (busy_[k] <= 0) return; // a thread without work: nothing learned
            speed_[k] = (bound_[k + 1] - bound_[k]) / busy_[k];
            total += speed_[k];
        }
        double at = 0;
        for (std::size_t k = 0; k + 1 < nt; ++k) {
            const double share = bound_[k + 1] - bound_[k];
            const double target = speed_[k] / total;
            // no thread below a quarter of an equal share (a stalled step is not a speed)
            at += std::max(share + kBlend * (target - share), 0.25 / T);
            bound_[k + 1] = std::min(at, 1.0 - 0.25 * static_cast<double>(nt - k - 1) / T);
        }
        std::fill(busy_.begin(), busy_.end(), 0.0);
    }

    /// Room for up to `threads` threads' reports (outside any region).
    void reserve(int threads) {
        if (busy_.size() < static_cast<std::size_t>(threads))
            busy_.resize(static_cast<std::size_t>(threads), 0.0);
    }

    /// The share of thread k of a team of T (equal until measured); for reports.
    double share(int k, int T) const {
        if (!measured(T)) return 1.0 / T;
        return bound_[static_cast<std::size_t>(k) + 1] - bound_[static_cast<std::size_t>(k)];
    }

  private:
    static constexpr double kBlend = 0.25;
    bool measured(int T) const { return bound_.size() == static_cast<std::size_t>(T) + 1; }
    std::vector<double> bound_; ///< cumulative shares of the last measured team
    std::vector<double> busy_;  ///< per thread, the timed loop's seconds
    std::vector<double> speed_; ///< rebalance's scratch: items per second per thread
    int team_ = 1;
};

} // namespace mixsph
