#pragma once
// The one list of per-particle arrays a phase owns. Sorting, checkpoints, frames and
// the restart tests all walk this list, so a field added to a phase cannot be
// forgotten by any of them.
#include "core/column.hpp"

#include <string>
#include <vector>

namespace mixsph {

enum class FieldRole {
    State,      ///< evolved by the integrator; must survive a restart
    BetweenStep ///< integrator memory carried from one step to the next (rates)
};

struct RealField {
    std::string name;  ///< e.g. "position"
    std::string units; ///< SI units, e.g. "m"
    FieldRole role;
    std::vector<RealColumn*> columns; ///< one column per component (SoA)
    /// May be absent from a checkpoint written before the field existed: it then reads
    /// as NaN, which the simulation takes as "derive it again" (Simulation::resume).
    bool optional = false;
};

struct IndexField {
    std::string name;
    IndexColumn* column;
};

struct FieldRegistry {
    std::vector<RealField> real;
    std::vector<IndexField> index;

    const RealField* find(const std::string& name) const {
        for (const auto& f : real)
            if (f.name == name) return &f;
        return nullptr;
    }
};

/// Every column of a registry, gathered once: for the loops that walk a phase's arrays
/// every step (the sort's permutation, the health check), since building a registry is
/// heap work. The pointers stay valid as long as the particle arrays' owner does.
struct RegistryColumns {
    std::vector<RealColumn*> real;
    std::vector<const RealColumn*> state; ///< the real columns of role State
    std::vector<IndexColumn*> index;
    RegistryColumns() = default;
    explicit RegistryColumns(const FieldRegistry& r) {
        for (const auto& f : r.real) {
            real.insert(real.end(), f.columns.begin(), f.columns.end());
            if (f.role == FieldRole::State)
                state.insert(state.end(), f.columns.begin(), f.columns.end());
        }
        for (const auto& f : r.index)
            index.push_back(f.column);
    }
};

} // namespace mixsph
