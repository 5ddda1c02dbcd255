#pragma once
// Checkpoint files: the complete state needed to continue a run bit for bit
// (docs/restart.md, "What a checkpoint holds"). HDF5, versioned schema; every
// per-particle array of every phase through its field registry; checksummed datasets.
// The reader checks every name, type, rank, dimension and attribute before use and
// throws CheckpointError.
#include "core/simulation_state.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mixsph::io {

inline constexpr std::int64_t kCheckpointSchemaVersion = 1;
inline constexpr const char* kCheckpointSchemaName = "mixsph-checkpoint";

struct CheckpointError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Scalars a checkpoint carries besides the particle arrays.
struct CheckpointMeta {
    // integrator
    std::int64_t step = 0;
    double time = 0, dt = 0;
    bool rates_valid = false;
    // schedules and the outputs written so far (cut back to these on resume)
    double next_output_time = 0;
    std::int64_t frames_written = 0;
    double next_checkpoint_time = 0;
    std::int64_t series_bytes = 0, log_bytes = 0;
    std::int64_t restarts = 0;
    // provenance
    std::string config_yaml, config_sha256, version, git_revision;
};

using PhaseRef = PhaseView;

/// Writes `path` (not atomically: the caller's policy does tmp/verify/rename).
void write_checkpoint_file(const std::string& path, const CheckpointMeta& meta,
                           const std::vector<PhaseRef>& phases);

/// Reads the meta only (cheap: for listing and drift checks).
CheckpointMeta read_checkpoint_meta(const std::string& path);

/// Reads meta and fills the registries. `resize(name, n)` must size the phase's
/// columns for n particles; it is called before any column is read.
template <class Resize>
CheckpointMeta read_checkpoint_file(const std::string& path, std::vector<PhaseRef>& phases,
                                    Resize&& resize);

// implementation detail of the template above
struct CheckpointReader {
    explicit CheckpointReader(const std::string& path);
    ~CheckpointReader();
    CheckpointReader(const CheckpointReader&) = delete;
    CheckpointReader& operator=(const CheckpointReader&) = delete;
    CheckpointMeta meta() const;
    bool has_phase(const std::string& phase) const;
    std::size_t phase_count(const std::string& phase) const;
    void read_phase(const std::string& phase, const FieldRegistry& reg, std::size_t n) const;

  private:
    /// Throws CheckpointError when a dataset of the group (an hid_t) does not have n rows,
    /// or stores fewer bytes than its claimed size could compress to: checked before any
    /// allocation.
    void check_storage(long long group, const std::string& phase, std::size_t n) const;
    long long file_ = -1;
    std::string path_;
};

template <class Resize>
CheckpointMeta read_checkpoint_file(const std::string& path, std::vector<PhaseRef>& phases,
                                    Resize&& resize) {
    CheckpointReader r(path);
    CheckpointMeta m = r.meta();
    for (auto& p : phases) {
        if (p.optional && !r.has_phase(p.name)) {
            p.count = 0;
            resize(p.name, 0);
            continue;
        }
        p.count = r.phase_count(p.name);
        resize(p.name, p.count);
        r.read_phase(p.name, p.registry, p.count);
    }
    return m;
}

} // namespace mixsph::io
