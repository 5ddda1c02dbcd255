#pragma once
// Whether a run's threads fit the machine as it is now (docs/performance.md, "Shared
// machines"). An OpenMP thread that reaches a barrier spins for a while before it sleeps;
// when more threads want the cores than there are, the spinning ones take the cores from
// the ones with work, and every step gets several times slower (two 2-thread runs on 2
// cores: 5 times each), far worse than the factor 2 of sharing. The run cannot fix that
// (the wait policy is fixed when the OpenMP runtime starts); it can say so, and how to.
#include <optional>
#include <string>

namespace mixsph::os {

/// Both the average and the moment must say busy: the average alone still counts, for a
/// minute, a job that has just ended (the case before this one in a queue); the moment
/// alone counts a compiler that runs for a second.
struct MachineLoad {
    double load_1min = 0; ///< runnable tasks, averaged over a minute (/proc/loadavg)
    int runnable = 1;     ///< runnable tasks now, the reading thread included
    int cores = 1;        ///< the cores this process may run on (its affinity mask)
    /// the other work that wants a core, by both measures (the reader not counted)
    double others() const;
};

/// The cores this process may run on: its affinity mask (taskset, cgroups, a batch
/// system's allocation), not all the machine has.
int usable_cores();

/// The machine's load now, or nothing where /proc/loadavg cannot be read.
std::optional<MachineLoad> read_machine_load();

/// Before a run starts: a warning when the other work and `threads` more want more
/// cores than there are, by at least one whole core; empty otherwise.
std::string oversubscription_warning(const MachineLoad& m, int threads);

/// The machine as it is now and oversubscription_warning for `threads` more: what a run,
/// a benchmark or a queue says before it starts (empty: it fits, or the load is unknown).
std::string start_warning(int threads);

/// While a run goes (its own threads are in the load, as runnable as ever when they spin):
/// a warning when the load exceeds the cores by at least one whole core; empty otherwise.
std::string busy_machine_warning(const MachineLoad& m, int threads);

} // namespace mixsph::os
