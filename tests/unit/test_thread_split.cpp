// The per-thread ranges of core/sph/thread_split.hpp: they tile [0, n) in thread order on
// grain boundaries, and they move toward the thread that reports the shorter time.
#include "core/sph/thread_split.hpp"

#include <gtest/gtest.h>

#include <omp.h>
#include <vector>

using namespace mixsph;

namespace {
/// Each thread's range of n for a team of `threads`.
std::vector<ThreadSplit::Range> ranges(const ThreadSplit& split, long n, int threads) {
    std::vector<ThreadSplit::Range> r(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    r[static_cast<std::size_t>(omp_get_thread_num())] = split.range(n);
    return r;
}

/// One timed loop in which thread k takes `seconds_per_item[k]` per item of its range.
void report(ThreadSplit& split, long n, const std::vector<double>& seconds_per_item) {
    const int threads = static_cast<int>(seconds_per_item.size());
#pragma omp parallel num_threads(threads)
    {
        const auto r = split.range(n);
        const auto k = static_cast<std::size_t>(omp_get_thread_num());
        split.record(seconds_per_item[k] * static_cast<double>(r.last - r.first));
    }
    split.rebalance();
}
} // namespace

TEST(ThreadSplit, RangesTileTheLoopInThreadOrderOnGrainBoundaries) {
    omp_set_dynamic(0);
    ThreadSplit split;
    split.reserve(3);
    for (long n : {0L, 5L, 16L, 1000L, 17184L}) {
        const auto r = ranges(split, n, 3);
        EXPECT_EQ(r.front().first, 0);
        EXPECT_EQ(r.back().last, n);
        for (std::size_t k = 0; k + 1 < r.size(); ++k) {
            EXPECT_EQ(r[k].last, r[k + 1].first) << "n " << n << " thread " << k;
            EXPECT_EQ(r[k].last % ThreadSplit::kGrain == 0 || r[k].last == n, true);
        }
    }
}

TEST(ThreadSplit, MovesWorkToTheFasterThreadUntilTheTimesAgree) {
    omp_set_dynamic(0);
    ThreadSplit split;
    split.reserve(2);
    const long n = 16000;
    const auto before = ranges(split, n, 2);
    EXPECT_EQ(before[0].last, n / 2); // equal parts before any report
    // thread 1 takes twice as long per item: equal times need 2/3 of the items on thread 0
    for (int step = 0; step < 60; ++step)
        report(split, n, {1e-6, 2e-6});
    EXPECT_NEAR(split.share(0, 2), 2.0 / 3.0, 0.01);
    const auto after = ranges(split, n, 2);
    EXPECT_NEAR(static_cast<double>(after[0].last), 2.0 / 3.0 * n, 0.01 * n);
    // one report moves the boundary only part of the way (a single preempted step is
    // not a speed): equal costs per item aim at 1/2, and the share moves a quarter of
    // the way there
    const double s = split.share(0, 2);
    report(split, n, {1e-6, 1e-6});
    EXPECT_NEAR(split.share(0, 2), s + 0.25 * (0.5 - s), 2e-3); // 2e-3: the grain's rounding
}

TEST(ThreadSplit, AStalledThreadKeepsAQuarterOfAnEqualShare) {
    omp_set_dynamic(0);
    ThreadSplit split;
    split.reserve(2);
    for (int step = 0; step < 100; ++step)
        report(split, 16000, {1e-3, 1e-9});
    EXPECT_NEAR(split.share(0, 2), 0.125, 1e-9);
}
