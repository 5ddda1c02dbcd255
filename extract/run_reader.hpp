#pragma once
// A finished or running run directory as extraction sees it (docs/cli.md): its resolved
// config, its frames and their times, its series.csv.
#include "io/case_config.hpp"
#include "io/frame_reader.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mixsph::extract {

/// Bad input to an extraction (not a run, time outside it, damaged frame): exit 2.
struct ExtractError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RunFrames {
    std::string dir;
    io::CaseConfig config;
    std::vector<std::string> files; ///< frame paths in time order
    std::vector<double> times;

    /// The frame nearest t; ExtractError when t is outside the frames' span by more
    /// than half an output interval.
    std::size_t nearest(double t) const;
    io::FrameData read(std::size_t k) const;
};

/// ExtractError for a directory that is not a run (a campaign's case or root named as
/// such), and, unless `follow_symlinks`, for one holding a symbolic link that leads out of
/// it where a run reads (config.yaml, frames/ and each frame, series.csv), as `mixsph
/// run` refuses it (runtime/run_directory.hpp).
RunFrames open_run(const std::string& dir, bool follow_symlinks);

/// series.csv as columns by header name (empty if the file is absent).
std::map<std::string, std::vector<double>> read_series(const std::string& dir);

} // namespace mixsph::extract
