// `mixsph bench CONFIG`: its options; the measurement is runtime's bench_command.
#include "app/subcommand.hpp"
#include "runtime/bench_command.hpp"

namespace mixsph::app {

namespace {

class BenchSubcommand final : public Subcommand {
  public:
    explicit BenchSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand("bench", "ns per particle-step of a case, per part and "
                                                 "thread count (docs/performance.md)")) {
        cli_->add_option("config", opt_.config_path, "case config (YAML)")->required();
        cli_->add_option("--set", opt_.overrides, "override a config key")->take_all();
        cli_->add_option("--particles", opt_.particles,
                         "scale dx (and dt) to about this many particles")
            ->check(CLI::Range(100L, 100000000L));
        cli_->add_option("--steps", opt_.steps, "timed steps")->check(CLI::Range(1L, 100000000L));
        cli_->add_option("--warmup", opt_.warmup, "untimed steps first")
            ->check(CLI::Range(0L, 100000000L));
        cli_->add_option("--threads", opt_.threads, "thread counts, e.g. --threads 1 2")
            ->check(CLI::Range(1, 4096));
        cli_->add_option("--substeps", opt_.substeps,
                         "numerics.substeps values to time the case with in this run, e.g. "
                         "--substeps 1 auto")
            ->take_all();
        cli_->add_flag("--json", opt_.json, "as JSON");
        cli_->add_flag("--passes", opt_.passes,
                       "also each pass's time and speed-up (which loops the parts are)");
        cli_->add_flag("--side-by-side", opt_.side_by_side,
                       "also time N one-thread copies at once for each N > 1 asked: the "
                       "ceiling of an N-thread speed-up on this machine");
    }

    int run() const override { return runtime::bench_command(opt_); }

  private:
    runtime::BenchOptions opt_;
};

} // namespace

std::unique_ptr<Subcommand> add_bench_subcommand(CLI::App& app) {
    return std::make_unique<BenchSubcommand>(app);
}

} // namespace mixsph::app
