// core/step_timings.hpp: the per-pass timings `mixsph bench --passes` prints. A pass
// that runs several times a step sums into one entry, entries keep the order in which
// the passes first ran, and with timings off a timer records nothing.
#include "core/step_timings.hpp"

#include <gtest/gtest.h>

using namespace mixsph;

TEST(StepTimings, PassesSumByNameInTheOrderTheyFirstRan) {
    StepTimings t;
    t.enabled = true;
    t.add_pass("drag_step", 1.0);
    t.add_pass("water_rates", 5.0);
    // the same name from another string: matched by its text, not its address
    const std::string again = "drag_step";
    t.add_pass(again.c_str(), 0.5);
    ASSERT_EQ(t.pass_seconds.size(), 2u);
    EXPECT_EQ(t.pass_seconds[0].first, "drag_step");
    EXPECT_EQ(t.pass_seconds[0].second, 1.5);
    EXPECT_EQ(t.pass_seconds[1].first, "water_rates");
    EXPECT_EQ(t.pass_seconds[1].second, 5.0);
    t.seconds[static_cast<int>(StepPart::Water)] = 2.0;
    t.reset();
    EXPECT_TRUE(t.pass_seconds.empty());
    EXPECT_EQ(t.seconds[static_cast<int>(StepPart::Water)], 0.0);
}

TEST(StepTimings, TimersRecordOnlyWhenEnabled) {
    StepTimings t;
    { const PassTimer p(t, "off"); }
    EXPECT_TRUE(t.pass_seconds.empty());
    t.enabled = true;
    { const PassTimer p(t, "on"); }
    ASSERT_EQ(t.pass_seconds.size(), 1u);
    EXPECT_EQ(t.pass_seconds[0].first, "on");
    EXPECT_GE(t.pass_seconds[0].second, 0.0);
}
