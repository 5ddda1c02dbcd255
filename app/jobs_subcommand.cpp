// `mixsph jobs ACTION MANIFEST`: its options, each refused for the actions it means
// nothing for; the queue is jobs' jobs_command.
#include "app/option_checks.hpp"
#include "app/option_scope.hpp"
#include "app/subcommand.hpp"
#include "jobs/jobs_command.hpp"

namespace mixsph::app {

namespace {

class JobsSubcommand final : public Subcommand {
  public:
    explicit JobsSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand(
              "jobs", "campaigns of cases as a queue, locally or on SLURM (docs/jobs.md)")) {
        cli_->add_option("action", opt_.action, "run, status, slurm or worker")
            ->required()
            ->check(CLI::IsMember({"run", "status", "slurm", "worker"}));
        cli_->add_option("manifest", opt_.manifest, "campaign manifest (YAML)")->required();
        scope_.only_for(cli_->add_option("--workers", opt_.workers, "run: cases at once")
                            ->check(CLI::Range(1, 4096)),
                        {"run"});
        scope_.only_for(cli_->add_flag("--oversubscribe", opt_.oversubscribe,
                                       "run: allow workers x threads above the number of cores"),
                        {"run"});
        scope_.only_for(
            cli_->add_option("--backoff", opt_.backoff_seconds,
                             "run: seconds before the first retry of a failed case (doubles)")
                ->check(seconds(true)),
            {"run", "worker"});
        cli_->add_option("--root", opt_.root, "campaign root instead of the manifest's");
        scope_.only_for(cli_->add_flag("--follow-symlinks", opt_.follow_symlinks,
                                       "run, worker, slurm: allow symbolic links leading out "
                                       "of the campaign root (and its cases' run directories)"),
                        {"run", "worker", "slurm"});
        scope_.only_for(cli_->add_flag("--json", opt_.json, "status: as JSON"), {"status"});
        scope_.only_for(
            cli_->add_flag("--submit", opt_.submit, "slurm: submit the script with sbatch"),
            {"slurm"});
        scope_.only_for(
            cli_->add_option("--index", opt_.index, "worker: the case to run (0-based)"),
            {"worker"});
        scope_.only_for(
            cli_->add_option("--id", opt_.id, "worker: refuse unless case --index has this id"),
            {"worker"});
    }

    std::string missing_choice_hint() const override {
        if (!opt_.action.empty()) return {};
        return "mixsph jobs: say what to do: run, status, slurm or worker, then the manifest "
               "(e.g. mixsph jobs status MANIFEST.yaml)";
    }
    std::string misuse() const override { return scope_.misuse(opt_.action); }
    int run() const override { return jobs::jobs_command(opt_); }

  private:
    jobs::JobsOptions opt_;
    OptionScope scope_; ///< which actions each option means something for
};

} // namespace

std::unique_ptr<Subcommand> add_jobs_subcommand(CLI::App& app) {
    return std::make_unique<JobsSubcommand>(app);
}

} // namespace mixsph::app
