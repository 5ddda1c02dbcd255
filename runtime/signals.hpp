#pragma once
// SIGINT, SIGTERM and SIGUSR1 (what SLURM sends before its time limit) only set a flag;
// the run loop looks at it between steps and does the logging and writing itself
// (spdlog and HDF5 are not async-signal-safe).
namespace mixsph::runtime {

void install_stop_signal_handlers();

/// The signal that asked us to stop, or 0.
int stop_requested();

/// Number of SIGINTs received (a second one means: stop now, no new checkpoint).
int interrupt_count();

/// For tests: forget any received signal.
void reset_stop_request();

} // namespace mixsph::runtime
