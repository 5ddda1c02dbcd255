#pragma once
// Output frames in the HDF5 schema of docs/outputs.md ("Frame schema"), and the XDMF
// index ParaView opens.
#include "core/output_fields.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mixsph::io {

inline constexpr std::int64_t kFrameSchemaVersion = 1;

/// Writes one frame atomically (tmp + fsync + rename).
void write_frame(const std::string& path, double time, std::int64_t step,
                 const std::vector<OutputGroup>& groups);

struct FrameRecord {
    std::string file; ///< relative to the run directory, e.g. "frames/frame_000003.h5"
    double time = 0;
    std::vector<OutputGroup> layout; ///< groups with names/fields/counts (data not needed)
};

/// Rewrites DIR/frames.xdmf (atomically) listing every frame so far.
void write_xdmf(const std::string& path, const std::vector<FrameRecord>& frames);

/// The `time` attribute of a frame file (throws std::runtime_error if unreadable).
double read_frame_time(const std::string& path);

/// Frame file name for index k: "frame_NNNNNN.h5".
std::string frame_name(std::int64_t index);

} // namespace mixsph::io
