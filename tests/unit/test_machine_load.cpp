// When a run warns that its threads will not fit the machine (os/machine_load.hpp).
#include "os/machine_load.hpp"

#include <gtest/gtest.h>

using mixsph::os::busy_machine_warning;
using mixsph::os::MachineLoad;
using mixsph::os::oversubscription_warning;

// Before the start: the other work (by the minute's average and by the moment, the
// smaller) plus the new threads against the cores, with one core of slack.
TEST(MachineLoad, AStartWarnsOnlyWhenTheThreadsDoNotFit) {
    EXPECT_EQ(oversubscription_warning({0.0, 1, 2}, 2), ""); // an idle machine
    EXPECT_EQ(oversubscription_warning({2.0, 1, 2}, 2), ""); // a 2-thread job just ended
    EXPECT_EQ(oversubscription_warning({2.0, 2, 2}, 1), ""); // a queue, 2 workers x 1 thread
    EXPECT_EQ(oversubscription_warning({0.1, 4, 2}, 2), ""); // a compiler's second
    EXPECT_EQ(oversubscription_warning({1.0, 2, 4}, 2), ""); // two free cores for two threads
    const std::string w = oversubscription_warning({2.0, 3, 2}, 2); // a 2-thread run going
    EXPECT_NE(w.find("load of 2.0 (3 runnable now) on 2 core(s)"), std::string::npos) << w;
    EXPECT_NE(w.find("--threads"), std::string::npos) << w;
    EXPECT_NE(w.find("OMP_WAIT_POLICY=passive"), std::string::npos) << w;
    const std::string many = oversubscription_warning({0.0, 1, 2}, 3); // an idle machine
    EXPECT_NE(many.find("3 threads are more than the 2 usable core(s)"), std::string::npos) << many;
}

// During the run its own threads are in both counts: only an excess over the cores
// counts.
TEST(MachineLoad, ARunningRunWarnsWhenTheLoadExceedsTheCores) {
    EXPECT_EQ(busy_machine_warning({2.0, 2, 2}, 2), "");        // itself alone
    EXPECT_EQ(busy_machine_warning({2.9, 3, 2}, 2), "");        // and a short job
    EXPECT_EQ(busy_machine_warning({4.0, 2, 2}, 2), "");        // a second run has just ended
    const std::string w = busy_machine_warning({4.0, 4, 2}, 2); // a second 2-thread run
    EXPECT_NE(w.find("has become busy"), std::string::npos) << w;
}

TEST(MachineLoad, ThisMachineIsRead) {
    const auto m = mixsph::os::read_machine_load();
    ASSERT_TRUE(m.has_value()); // Linux: /proc/loadavg
    EXPECT_GE(m->load_1min, 0.0);
    EXPECT_GE(m->runnable, 1); // this thread
    EXPECT_GE(m->cores, 1);
}
