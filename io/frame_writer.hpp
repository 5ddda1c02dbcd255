#pragma once
// Output frames in the HDF5 schema of docs/outputs.md ("Frame schema"), and the XDMF
// index ParaView opens.
#include "core/output_fields.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mixsph::io {

inline constexpr std::int64_t kFrameSchemaVersion = 1;

/// The wall particles' file in the run directory, written once per run (they do not move).
inline constexpr const char* kWallsFile = "walls.h5";

/// What every frame says of the run that wrote it, as root attributes (docs/outputs.md,
/// "Frame schema"), so that a frame read alone can be interpreted.
struct FrameProvenance {
    std::string version;      ///< mixsph's version
    std::string git_revision; ///< of the source it was built from
    std::string config_yaml;  ///< the resolved config, as config.yaml holds it
    std::string config_sha256;
    double dx = 0; ///< initial particle spacing, m
    double h = 0;  ///< smoothing length, m
    std::int64_t dimension = 2;
};

/// Writes one frame atomically (tmp + fsync + rename).
void write_frame(const std::string& path, double time, std::int64_t step,
                 const std::vector<OutputGroup>& groups, const FrameProvenance& about);

/// Writes the wall particles' file (group /walls, the frame's root attributes but time
/// and step) atomically.
void write_walls(const std::string& path, const OutputGroup& walls, const FrameProvenance& about);

struct FrameRecord {
    std::string file; ///< relative to the run directory, e.g. "frames/frame_000003.h5"
    double time = 0;
    std::vector<OutputGroup> layout; ///< groups with names/fields/counts (data not needed)
};

/// Rewrites DIR/frames.xdmf (atomically) listing every frame so far, each with the
/// walls of kWallsFile where `walls` has particles (its layout: data not needed).
void write_xdmf(const std::string& path, const std::vector<FrameRecord>& frames,
                const OutputGroup& walls);

/// The `time` attribute of a frame file (throws std::runtime_error if unreadable).
double read_frame_time(const std::string& path);

/// Frame file name for index k: "frame_NNNNNN.h5".
std::string frame_name(std::int64_t index);

} // namespace mixsph::io
