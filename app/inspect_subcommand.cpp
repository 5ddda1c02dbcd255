// `mixsph inspect FILE`: its options; the inspection is runtime's inspect_command.
#include "app/subcommand.hpp"
#include "runtime/inspect.hpp"

namespace mixsph::app {

namespace {

class InspectSubcommand final : public Subcommand {
  public:
    explicit InspectSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand("inspect", "what a checkpoint or frame holds (verified)")) {
        cli_->add_option("file", path_,
                         "checkpoint or frame (.h5), or a run directory (its newest checkpoint)")
            ->required();
        cli_->add_flag("--follow-symlinks", follow_symlinks_,
                       "read through symbolic links leading out of the directory given");
    }

    int run() const override { return runtime::inspect_command(path_, follow_symlinks_); }

  private:
    std::string path_;
    bool follow_symlinks_ = false;
};

} // namespace

std::unique_ptr<Subcommand> add_inspect_subcommand(CLI::App& app) {
    return std::make_unique<InspectSubcommand>(app);
}

} // namespace mixsph::app
