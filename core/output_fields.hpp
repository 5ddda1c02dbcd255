#pragma once
// The fields a frame shows, per phase, in particle-id order (stable across frames, so
// ParaView and the tools can follow a particle). Derived quantities that need physics
// (pressure from the EOS, excess over hydrostatic) are computed here, not in io/.
#include "core/simulation.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mixsph {

struct OutputField {
    std::string name;
    std::string units;
    int components = 1;
    std::vector<double> data; ///< row-major count x components
};

struct OutputGroup {
    std::string name; ///< "water", "soil", ...
    std::size_t count = 0;
    std::vector<std::int64_t> ids;
    std::vector<OutputField> fields;
};

std::vector<OutputGroup> output_groups(const Simulation& sim);

} // namespace mixsph
