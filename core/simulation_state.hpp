#pragma once
// Everything a checkpoint must hold to continue a run bit-for-bit: the particle
// arrays of every phase (through their registries) and the scalar integrator state.
#include "core/particles.hpp"

#include <cstdint>

namespace mixsph {

struct IntegratorState {
    double time = 0;
    std::int64_t step = 0;
    double dt = 0;
    bool rates_valid = false; ///< the between-step rates hold the rates at `time`
};

struct SimulationState {
    WaterParticles water;
    WallParticles walls;
    IntegratorState integrator;
};

} // namespace mixsph
