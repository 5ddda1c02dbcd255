#pragma once
// The stop signals only set a flag; the run loop looks at it between steps and does the
// logging and writing itself (spdlog and HDF5 are not async-signal-safe).
#include <string>
#include <vector>

namespace mixsph::os {

/// SIGINT, SIGTERM, SIGUSR1 (what SLURM sends before its time limit), SIGHUP (the
/// terminal or ssh connection of a run started without nohup went away) and SIGXCPU (a
/// CPU-time limit's soft end, before the kill at its hard end): each stops the run
/// with a checkpoint, resumable, instead of killing it.
const std::vector<int>& stop_signals();

void install_stop_signal_handlers();

/// The signal that asked us to stop, or 0.
int stop_requested();

/// Number of SIGINTs received (a second one means: stop now, no new checkpoint).
int interrupt_count();

/// "SIGTERM (signal 15)": how a log, status.json or the queue names a signal.
std::string signal_name(int sig);

/// For tests: forget any received signal.
void reset_stop_request();

} // namespace mixsph::os
