#include "jobs/jobs_command.hpp"

#include "io/atomic_file.hpp"
#include "io/campaign_layout.hpp"
#include "io/links_out.hpp"
#include "jobs/manifest.hpp"
#include "jobs/queue_runner.hpp"
#include "jobs/slurm_script.hpp"
#include "jobs/status_report.hpp"
#include "os/child_process.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace mixsph::jobs {

namespace {

std::string slurm_holder() {
    const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    if (job && task) return std::string("slurm job ") + job + "_" + task;
    if (const char* j = std::getenv("SLURM_JOB_ID")) return std::string("slurm job ") + j;
    return "worker";
}

int slurm_command(const Manifest& m, const JobsOptions& opt) {
    const SlurmScript s = make_slurm_script(m, mixsph_binary(), opt.root, opt.follow_symlinks);
    if (s.indices.empty()) {
        std::cout << "nothing to submit: every case of " << m.campaign << " is done or failed\n";
        return 0;
    }
    fs::create_directories(fs::path(s.path).parent_path());
    io::write_file_atomically(s.path, s.text);
    // executable by whoever the umask lets read it (0755 made it wider than a umask of 077)
    struct stat st {};
    if (::stat(s.path.c_str(), &st) == 0)
        ::chmod(s.path.c_str(), (st.st_mode & 07777) | ((st.st_mode & 0444) >> 2));
    std::cout << s.path << ": " << s.indices.size() << " array task(s)\n";
    if (!opt.submit) return 0;
    // no shell: the campaign root may hold any character
    const os::ChildResult r = os::run_child({"sbatch", "--parsable", s.path}, true);
    if (r.exit_code != 0) {
        std::cerr << "mixsph jobs slurm: sbatch failed (exit " << r.exit_code << "): " << r.output
                  << (r.output.empty() || r.output.back() == '\n' ? "" : "\n");
        return 2;
    }
    std::cout << "submitted job " << r.output;
    return 0;
}

} // namespace

int jobs_command(const JobsOptions& opt) {
    Manifest m;
    try {
        m = load_manifest(opt.manifest, opt.root);
    } catch (const io::ConfigErrors& e) {
        std::cerr << e.format() << "mixsph jobs: " << e.errors.size() << " error(s) in "
                  << opt.manifest << "; nothing was run or changed\n";
        return 2;
    }
    if (opt.action == "status") {
        std::cout << (opt.json ? status_json(m) : status_table(m));
        return 0;
    }
    {
        // run, worker and slurm write below the root: a root that cannot be made is the
        // user's path (--root or the manifest's root), said before anything starts
        std::error_code ec;
        fs::create_directories(m.root, ec);
        if (ec || !fs::is_directory(m.root)) {
            std::cerr << "mixsph jobs: cannot create the campaign root " << m.root << ": "
                      << (ec ? ec.message() : "not a directory") << "\n";
            return 2;
        }
    }
    // a case directory, run/, queue.log (or anything below) linked out of the root would
    // put runs and logs outside it
    if (const auto links = io::links_out_of(m.root, io::kCampaignRootDepth);
        !links.empty() && !opt.follow_symlinks) {
        std::cerr << "mixsph jobs: " << io::links_out_refusal(links, "campaign root", m.root)
                  << "\n";
        return 2;
    }
    if (opt.action == "slurm") return slurm_command(m, opt);
    QueueOptions q;
    q.backoff_seconds = opt.backoff_seconds;
    q.follow_symlinks = opt.follow_symlinks;
    if (opt.action == "worker") {
        if (opt.index < 0) {
            std::cerr << "mixsph jobs worker: --index N (0 or more) is required: the case to run; "
                         "the sbatch script from `mixsph jobs slurm` passes it\n";
            return 2;
        }
        if (opt.index >= static_cast<long>(m.cases.size())) {
            std::cerr << "mixsph jobs worker: --index " << opt.index << " is not a case of "
                      << opt.manifest << " (0.." << m.cases.size() - 1 << ")\n";
            return 2;
        }
        const ResolvedCase& c = m.cases[static_cast<std::size_t>(opt.index)];
        if (!opt.id.empty() && c.id != opt.id) {
            // the manifest was edited after the script was written: indices moved
            std::cerr << "mixsph jobs worker: case " << opt.index << " of " << opt.manifest
                      << " is now " << c.spec.name << " (id " << c.id << "), not id " << opt.id
                      << ": the manifest changed since the sbatch script was written; run "
                         "`mixsph jobs slurm` again\n";
            return 2;
        }
        q.only = {static_cast<std::size_t>(opt.index)};
        q.holder = slurm_holder();
        q.oversubscribe = true; // the scheduler gave this task its CPUs
        q.wait_for_others = false;
        return run_queue(m, q);
    }
    q.workers = opt.workers;
    q.oversubscribe = opt.oversubscribe;
    return run_queue(m, q);
}

} // namespace mixsph::jobs
