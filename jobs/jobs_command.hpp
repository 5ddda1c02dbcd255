#pragma once
// `mixsph jobs run|status|slurm|worker MANIFEST` (docs/cli.md, docs/jobs.md).
#include <string>

namespace mixsph::jobs {

struct JobsOptions {
    std::string action; ///< run | status | slurm | worker
    std::string manifest;
    std::string root; ///< overrides the manifest's root
    int workers = 1;  ///< run: cases at once
    bool oversubscribe = false;
    double backoff_seconds = 10;
    bool json = false;            ///< status
    bool submit = false;          ///< slurm: also sbatch the script
    long index = -1;              ///< worker: which case
    std::string id;               ///< worker: the id the case at --index must still have
    bool follow_symlinks = false; ///< run, worker, slurm: allow links out of the root
};

int jobs_command(const JobsOptions& opt);

} // namespace mixsph::jobs
