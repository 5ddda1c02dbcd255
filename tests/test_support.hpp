#pragma once
// Helpers shared by the C++ tests: load a shipped config with overrides, build its case.
#include "core/case_builder.hpp"
#include "core/simulation.hpp"
#include "io/case_config.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mixsph::test {

inline std::string source_path(const std::string& rel) {
    return std::string(MIXSPH_SOURCE_DIR) + "/" + rel;
}

inline io::CaseConfig shipped_config(const std::string& name,
                                     const std::vector<std::string>& overrides = {}) {
    return io::load_case_config(source_path("configs/" + name), overrides);
}

inline std::unique_ptr<Simulation> make_simulation(const SimulationParams& p) {
    auto sim = std::make_unique<Simulation>(p, build_case(p), domain_grid(p));
    sim->prepare();
    return sim;
}

} // namespace mixsph::test
