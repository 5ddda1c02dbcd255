#pragma once
// `mixsph check CONFIG`: the config validated and printed resolved, every default and
// override in place (valid YAML to save and run), and on stderr its warnings and what a
// run of it will be (case_plan).
#include <string>
#include <vector>

namespace mixsph::runtime {

/// 0, or 2 with every error on stderr.
int check_command(const std::string& config_path, const std::vector<std::string>& overrides);

} // namespace mixsph::runtime
