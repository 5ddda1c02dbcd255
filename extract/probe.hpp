#pragma once
// A field at chosen points, frame by frame (`mixsph extract probe`, docs/tools.md): the
// SPH interpolation of one phase's particle values with the run's kernel, Shepard
// normalised, as a pressure sensor or a velocity probe in an experiment reads it.
#include "extract/run_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixsph::extract {

struct ProbePoint {
    double x = 0, y = 0;
};

/// "x,y;x,y;..." in m; ExtractError naming --points if a point is not two finite numbers.
std::vector<ProbePoint> parse_points(const std::string& text);

/// "x0,y0,x1,y1,N": N >= 2 points evenly from (x0, y0) to (x1, y1), both ends included.
std::vector<ProbePoint> parse_line(const std::string& text);

/// CSV `time,point,x,y,kernel_sum,<field columns>`, one row per point per frame (or for
/// frame `only`). `field` is a dataset of one phase, named alone where one phase has it
/// (`pressure_excess`) or as `phase/name` (`soil/stress`); a field of several components
/// gives one column each (`velocity_x`, `stress_xx`, ...). At x, with the run's Wendland
/// kernel W and h, each particle j of the phase weighs V_j W(|x - x_j|), V_j its volume
/// m_j / (density_j volume_fraction_j) (dx^2 in a frame written before `mass`); the value
/// is sum_j V_j W f_j over kernel_sum = sum_j V_j W, which is about 1 inside the phase
/// and falls to 0 beyond its edge, where the value is empty.
std::string probe_csv(const RunFrames& r, const std::string& field,
                      const std::vector<ProbePoint>& points, std::optional<std::size_t> only);

} // namespace mixsph::extract
