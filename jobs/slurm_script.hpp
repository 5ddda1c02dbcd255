#pragma once
// `mixsph jobs slurm`: an sbatch job-array script with one task per unfinished case.
// Each task runs `mixsph jobs worker MANIFEST --index I`; SLURM's warning signal before
// the time limit (--signal=B:USR1@S) reaches the batch shell, which forwards it; the case
// checkpoints, and the task requeues itself to resume from that checkpoint.
#include "jobs/manifest.hpp"

#include <string>
#include <vector>

namespace mixsph::jobs {

struct SlurmScript {
    std::string path; ///< ROOT/slurm/<campaign>.sbatch
    std::string text;
    std::vector<std::size_t> indices; ///< the cases it runs (unfinished ones)
};

/// `binary` is the mixsph executable the tasks call; `root_override` and
/// `follow_symlinks` are passed on to them.
SlurmScript make_slurm_script(const Manifest& m, const std::string& binary,
                              const std::string& root_override, bool follow_symlinks);

} // namespace mixsph::jobs
