#pragma once
// One subcommand of the mixsph binary (docs/cli.md): it registers its options on the
// parser and, once the command line is parsed, does its work through the library that
// owns it. main() only registers them in help order, parses and hands over.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace mixsph::app {

class Subcommand {
  public:
    explicit Subcommand(CLI::App* cli) : cli_(cli) {}
    Subcommand(const Subcommand&) = delete; // the parser holds pointers to its options
    Subcommand& operator=(const Subcommand&) = delete;
    virtual ~Subcommand() = default;

    /// Whether the command line named this subcommand.
    bool given() const { return static_cast<bool>(*cli_); }
    std::string name() const { return cli_->get_name(); }

    /// Given without the positional that chooses what it does: what to say instead of
    /// CLI11's "... is required", or "" to let CLI11 say its own.
    virtual std::string missing_choice_hint() const { return {}; }
    /// An option given that does not apply to the choice made (OptionScope), or "".
    virtual std::string misuse() const { return {}; }
    /// Does the work; returns the exit code (runtime/exit_code.hpp).
    virtual int run() const = 0;

  protected:
    CLI::App* cli_;
};

std::unique_ptr<Subcommand> add_run_subcommand(CLI::App& app);
std::unique_ptr<Subcommand> add_check_subcommand(CLI::App& app);
std::unique_ptr<Subcommand> add_inspect_subcommand(CLI::App& app);
std::unique_ptr<Subcommand> add_extract_subcommand(CLI::App& app);
std::unique_ptr<Subcommand> add_bench_subcommand(CLI::App& app);
std::unique_ptr<Subcommand> add_jobs_subcommand(CLI::App& app);

} // namespace mixsph::app
