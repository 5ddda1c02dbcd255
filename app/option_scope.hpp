#pragma once
// Options that mean something only for some choices of a subcommand's first positional
// (`extract runout --json`, `jobs slurm --submit`). Given with another choice they are
// refused rather than ignored: `jobs run --submit` would otherwise run the campaign here,
// and `extract profile --json` would print CSV to a script that parses JSON.
#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

namespace mixsph::app {

class OptionScope {
  public:
    /// `option` applies only when the positional is one of `choices`; returns `option`.
    CLI::Option* only_for(CLI::Option* option, std::vector<std::string> choices);

    /// Empty when every option given applies to `choice`; else what to tell the user, e.g.
    /// "--json does not apply to profile (only to runout)".
    std::string misuse(const std::string& choice) const;

  private:
    std::vector<std::pair<CLI::Option*, std::vector<std::string>>> scoped_;
};

} // namespace mixsph::app
