#pragma once
// Everything a checkpoint must hold to continue a run bit-for-bit: the particle
// arrays of every phase (through their registries) and the scalar integrator state.
#include "core/particles.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mixsph {

struct IntegratorState {
    double time = 0;
    std::int64_t step = 0;
    bool rates_valid = false; ///< the between-step rates hold the rates at `time`
};

/// One phase as checkpoints, frames and restart tests see it.
struct PhaseView {
    std::string name; ///< "water", "soil", "walls", "platen"
    FieldRegistry registry;
    std::size_t count;
    /// Absent from checkpoints written before the phase existed: read as empty.
    bool optional = false;
};

struct SimulationState {
    WaterParticles water;
    SoilParticles soil;
    WallParticles walls;
    PlatenParticles platen; ///< empty unless soil.surcharge_mode is platen
    IntegratorState integrator;

    /// Every phase, in a fixed order. The one list checkpoint code walks.
    std::vector<PhaseView> phases() {
        return {{"water", water.registry(), water.n},
                {"soil", soil.registry(), soil.n},
                {"walls", walls.registry(), walls.n},
                {"platen", platen.registry(), platen.n, true}};
    }
    void resize_phase(const std::string& name, std::size_t n) {
        if (name == "water") water.resize(n);
        if (name == "soil") soil.resize(n);
        if (name == "walls") walls.resize(n);
        if (name == "platen") platen.resize(n);
    }
};

} // namespace mixsph
