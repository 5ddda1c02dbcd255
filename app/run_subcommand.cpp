// `mixsph run CONFIG`: its options; the run itself is runtime's run_command.
#include "app/option_checks.hpp"
#include "app/subcommand.hpp"
#include "runtime/runner.hpp"

namespace mixsph::app {

namespace {

class RunSubcommand final : public Subcommand {
  public:
    explicit RunSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand("run", "run (or resume) a case")) {
        cli_->add_option("config", opt_.config_path, "case config (YAML)")->required();
        cli_->add_option("--out", opt_.out_dir, "run directory (default runs/<name>)");
        cli_->add_option("--set", opt_.overrides, "override a config key: section.key=value")
            ->take_all();
        cli_->add_option("--threads", opt_.threads, "OpenMP threads (default: all cores)")
            ->check(CLI::Range(1, 4096));
        cli_->add_option("--max-wall", opt_.max_wall_seconds,
                         "stop cleanly before this many wall seconds")
            ->check(seconds(false));
        cli_->add_flag("--fresh", opt_.fresh,
                       "start over; an existing run is kept as DIR.old-<timestamp>");
        cli_->add_flag("--follow-symlinks", opt_.follow_symlinks,
                       "allow symbolic links leading out of the run directory");
    }

    int run() const override { return runtime::run_command(opt_); }

  private:
    runtime::RunOptions opt_;
};

} // namespace

std::unique_ptr<Subcommand> add_run_subcommand(CLI::App& app) {
    return std::make_unique<RunSubcommand>(app);
}

} // namespace mixsph::app
