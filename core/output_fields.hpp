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

/// A value that is one for every particle of a group (its smoothing length): an
/// attribute of the group, not a dataset.
struct GroupAttribute {
    std::string name;
    double value = 0;
};

struct OutputGroup {
    std::string name; ///< "water", "soil", ...
    std::size_t count = 0;
    std::vector<std::int64_t> ids;
    std::vector<OutputField> fields;
    std::vector<GroupAttribute> attributes;
};

std::vector<OutputGroup> output_groups(const Simulation& sim);

/// The fixed wall particles (position, outward normal, mass), written once per run: they
/// do not move. An empty group (count 0) for a case without walls.
OutputGroup wall_group(const Simulation& sim);

} // namespace mixsph
