// os::run_child: the program and its arguments without a shell in between.
#include "os/child_process.hpp"

#include <gtest/gtest.h>

using mixsph::os::run_child;

// A path a user may well have (a quote, spaces, a `$`, a `;`) is one argument, passed on
// byte for byte: printf echoes it back between bars.
TEST(ChildProcess, ArgumentsArriveExactlyAsGiven) {
    const std::string odd = "run it's $HOME; `x` \"y\"";
    const auto r = run_child({"printf", "|%s|%s|", odd, ""}, true);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.output, "|" + odd + "||");
}

TEST(ChildProcess, ExitCodeAndBothStreamsAreReported) {
    const auto r = run_child({"sh", "-c", "echo out; echo err >&2; exit 3"}, true);
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.output, "out\nerr\n");
}

TEST(ChildProcess, AProgramThatCannotStartIs127WithTheReason) {
    const auto r = run_child({"/nonexistent/mixsph-no-such-program", "a"}, true);
    EXPECT_EQ(r.exit_code, 127);
    EXPECT_NE(r.output.find("/nonexistent/mixsph-no-such-program"), std::string::npos) << r.output;
}

TEST(ChildProcess, ASignalIs128PlusItsNumber) {
    const auto r = run_child({"sh", "-c", "kill -9 $$"}, true);
    EXPECT_EQ(r.exit_code, 128 + 9);
}
