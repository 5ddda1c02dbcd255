#pragma once
// Running another program without a shell (the plotting script, sbatch): each argument
// reaches it exactly as given, so a path with a quote, a space or a `$` in it is one
// argument and never a command.
#include <string>
#include <vector>

namespace mixsph::os {

struct ChildResult {
    /// The program's exit status; 128 + N when signal N ended it; 127 when it could not
    /// be started (then `output` says why).
    int exit_code = 127;
    std::string output; ///< its stdout and stderr together, when captured
};

/// Runs argv[0] (looked up on PATH when it holds no '/') with the arguments argv and
/// waits for it. With `capture` its stdout and stderr are collected into `output`;
/// otherwise it writes to this process's.
ChildResult run_child(const std::vector<std::string>& argv, bool capture);

/// The arguments as one line for a message (not for a shell).
std::string describe_command(const std::vector<std::string>& argv);

} // namespace mixsph::os
