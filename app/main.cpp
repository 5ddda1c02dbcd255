// mixsph: the one binary (docs/cli.md). Registers the subcommands, parses the command
// line and hands over to the one given; the exit codes are runtime/exit_code.hpp's.
#include "app/option_checks.hpp"
#include "app/subcommand.hpp"
#include "app/version_text.hpp"
#include "io/hdf5_handle.hpp"
#include "runtime/exit_code.hpp"

#include <iostream>
#include <vector>

using namespace mixsph;

int main(int argc, char** argv) {
    io::hdf5_init();
    CLI::App cli{"mixsph: two-fluid SPH for water-soil mixture flows"};
    cli.require_subcommand(0, 1);
    bool show_version = false;
    cli.add_flag("--version", show_version, "version, git revision, build type, library versions");
    // in the order help lists them
    std::vector<std::unique_ptr<app::Subcommand>> subcommands;
    for (auto add :
         {app::add_run_subcommand, app::add_check_subcommand, app::add_inspect_subcommand,
          app::add_extract_subcommand, app::add_bench_subcommand, app::add_jobs_subcommand})
        subcommands.push_back(add(cli));
    app::refuse_empty_values(cli);
    const auto given = [&]() -> const app::Subcommand* {
        for (const auto& s : subcommands)
            if (s->given()) return s.get();
        return nullptr;
    };

    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::RequiredError& e) {
        // a subcommand given alone: name its choices, not only that one is missing
        const std::string hint = given() ? given()->missing_choice_hint() : std::string();
        if (!hint.empty())
            std::cerr << hint << "\n";
        else
            cli.exit(e);
        return runtime::kBadInput;
    } catch (const CLI::ParseError& e) {
        cli.exit(e);
        return runtime::kBadInput;
    }
    const app::Subcommand* sub = given();
    if (sub) {
        if (const std::string m = sub->misuse(); !m.empty()) {
            std::cerr << "mixsph " << sub->name() << ": " << m << "\n";
            return runtime::kBadInput;
        }
    }
    try {
        if (show_version) {
            std::cout << app::version_text();
            return runtime::kDone;
        }
        if (sub) return sub->run();
        std::cout << cli.help();
        return runtime::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "mixsph: internal error: " << e.what() << "\n";
        return runtime::kInternalError;
    }
}
