#include "runtime/check_command.hpp"

#include "io/case_config.hpp"
#include "runtime/case_plan.hpp"
#include "runtime/exit_code.hpp"

#include <iostream>

namespace mixsph::runtime {

int check_command(const std::string& config_path, const std::vector<std::string>& overrides) {
    try {
        const auto cc = io::load_case_config(config_path, overrides);
        // before case_plan builds the case: one too large for the machine would fail there
        if (const auto e = memory_refusal(cc)) throw io::ConfigErrors({*e});
        std::cout << cc.config.canonical_yaml();
        // on stderr: stdout stays the resolved config, valid YAML to save and run
        for (const auto& w : cc.warnings)
            std::cerr << "mixsph check: warning: " << w.format() << "\n";
        std::cerr << "mixsph check: " << config_path << ": " << case_plan(cc) << "\n";
        return kDone;
    } catch (const io::ConfigErrors& e) {
        std::cerr << e.format() << "mixsph: " << e.errors.size() << " error(s) in " << config_path
                  << "\n";
        return kBadInput;
    }
}

} // namespace mixsph::runtime
