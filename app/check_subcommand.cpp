// `mixsph check CONFIG` and `mixsph check --reference`: their options; the check itself
// is runtime's check_command, the reference io's config schema.
#include "app/subcommand.hpp"
#include "io/config_schema.hpp"
#include "runtime/check_command.hpp"
#include "runtime/exit_code.hpp"

#include <iostream>
#include <vector>

namespace mixsph::app {

namespace {

class CheckSubcommand final : public Subcommand {
  public:
    explicit CheckSubcommand(CLI::App& app)
        : Subcommand(app.add_subcommand("check", "validate a config and print it resolved")) {
        cli_->add_option("config", path_, "case config (YAML)");
        cli_->add_option("--set", overrides_, "override a config key")->take_all();
        cli_->add_flag("--reference", reference_,
                       "print the reference of every config key (Markdown)")
            ->excludes(cli_->get_option("config"))
            ->excludes(cli_->get_option("--set"));
    }

    int run() const override {
        if (reference_) {
            std::cout << io::config_reference_markdown();
            return runtime::kDone;
        }
        if (path_.empty()) {
            std::cerr << "mixsph check: a config path is required\n";
            return runtime::kBadInput;
        }
        return runtime::check_command(path_, overrides_);
    }

  private:
    std::string path_;
    std::vector<std::string> overrides_;
    bool reference_ = false;
};

} // namespace

std::unique_ptr<Subcommand> add_check_subcommand(CLI::App& app) {
    return std::make_unique<CheckSubcommand>(app);
}

} // namespace mixsph::app
