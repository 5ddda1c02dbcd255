#pragma once
// Checks on option values shared by every subcommand.
#include <CLI/CLI.hpp>

namespace mixsph::app {

/// CLI11 reads an empty value ("--time ''") as 0 for a number; a script that meant "no
/// value" would get frame 0 or dt = 0 without a word. Every option that takes a value
/// refuses an empty one, in every subcommand: call once all are registered.
void refuse_empty_values(CLI::App& app);

/// A number of seconds above (or, with `zero_allowed`, at) zero. CLI11's own
/// PositiveNumber names its range's top, DBL_MAX, in 300 digits.
CLI::Validator seconds(bool zero_allowed);

} // namespace mixsph::app
