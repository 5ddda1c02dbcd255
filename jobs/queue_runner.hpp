#pragma once
// The queue: runs a manifest's cases as separate `mixsph run` processes, W at a time,
// through crashes, kills and restarts of itself. Everything it knows about a case is on
// disk (lock, job.json, the run directory), so stopping and starting it again, or a
// second runner on the same manifest, continues where things are.
#include "jobs/manifest.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace mixsph::jobs {

struct QueueOptions {
    int workers = 1;
    bool oversubscribe = false; ///< allow workers x threads above the cores
    /// Only these cases (indices into Manifest::cases); empty = all.
    std::vector<std::size_t> only;
    std::string holder = "local runner"; ///< recorded in locks and attempts
    double backoff_seconds = 10;         ///< first retry delay; doubles, at most 10 min
    /// Wait for cases another live runner holds (and take them over if it dies); a SLURM
    /// worker does not: the other runner will finish them.
    bool wait_for_others = true;
    bool follow_symlinks = false; ///< passed on to each `mixsph run`
};

/// This executable (the queue starts copies of itself as `mixsph run`).
std::string mixsph_binary();

/// Exit codes: 0 every case done, 3 stopped on a signal (resumable), 4 some case failed
/// (see `jobs status`), 2 bad options, 1 internal error.
int run_queue(const Manifest& m, const QueueOptions& opt);

} // namespace mixsph::jobs
