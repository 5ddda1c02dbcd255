#pragma once
// The deposit of one frame of a run: its grid, its soil positions, and the runout
// numbers (front, height, slope, stopped) that `extract runout` prints for one run and
// `extract runout --campaign` for every case of a campaign.
#include "extract/deposit.hpp"
#include "extract/run_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace mixsph::extract {

/// The surface grid of a run (spacing dx, support h, the soil's bulk fraction).
DepositGrid grid_of(const RunFrames& r);

struct SoilXY {
    std::vector<double> x, y;
};
/// ExtractError if the frame has no soil, or a soil position that is not finite or lies
/// outside the run's domain grid (the tank, its walls and a margin of 2 h): the solver never
/// writes such a frame.
SoilXY soil_positions(const io::FrameData& f, const std::string& file, const SimulationParams& p);

struct Runout {
    double time = 0;
    double front = 0, height = 0, slope = 0; ///< L_f, H_f, H_f/L_f
    double front_min_height = 0;             ///< how deep the deposit is at L_f, m
    double initial_length = 0, initial_height = 0;
    double runout = 0;                         ///< (L_f - L_i) / L_i
    double kinetic_energy_soil = std::nan(""); ///< at that frame, from series.csv
    bool stopped = false; ///< soil kinetic energy below 1e-4 of its peak so far
};

/// front_fraction: the front is where the deposit is at least this fraction of H_i
/// deep; NaN: at least dx (the default of extract runout).
Runout compute_runout(const RunFrames& r, std::size_t frame, double front_fraction);

} // namespace mixsph::extract
