#pragma once
// The exit codes of every mixsph subcommand (docs/cli.md): what a script or a queue
// decides by.
namespace mixsph::runtime {

/// 5: the run directory is in use by another process, nothing was changed; the same
/// command works once that process ends (a queue waits and retries instead of failing
/// the case).
enum ExitCode {
    kDone = 0,
    kInternalError = 1,
    kBadInput = 2,
    kStopped = 3,
    kPhysicsFailure = 4,
    kBusy = 5
};

} // namespace mixsph::runtime
