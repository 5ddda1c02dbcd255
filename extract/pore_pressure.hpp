#pragma once
// The water's excess pore pressure over a box, frame by frame: what a pressure sensor
// in or under the column reads (`mixsph extract pressure`, docs/tools.md), and, beside
// it, the same over a reference box of free water, since the weakly compressible water
// carries its own small offsets and waves (docs/validation.md).
#include "extract/run_reader.hpp"

#include <optional>
#include <string>

namespace mixsph::extract {

/// An axis-aligned box in m, x0 < x1 and y0 < y1; a point on its lower or left edge is in.
struct Box {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// "x0,x1,y0,y1" in m; ExtractError naming `option` if it is not four numbers with
/// x0 < x1 and y0 < y1.
Box parse_box(const std::string& text, const std::string& option);

/// The initial column's footprint: x in [0, L_i), y in [0, H_i).
Box column_box(const RunFrames& r);

/// CSV `time,count,mean,min,max` (Pa) of the water particles inside `box`, one row per
/// frame, or for frame `only`; with `reference` also
/// `reference_count,reference_mean,relative` (mean less reference_mean). A box that
/// holds no water at a frame has an empty mean, min and max there.
std::string pore_pressure_csv(const RunFrames& r, const Box& box,
                              const std::optional<Box>& reference, std::optional<std::size_t> only);

} // namespace mixsph::extract
