#pragma once
// `mixsph run`: validate, prepare the run directory, then the loop that steps the
// simulation and decides when to write output, report progress and stop. Knows no
// SPH formula: it calls core to step and io to write.
#include "runtime/exit_code.hpp"

#include <string>
#include <vector>

namespace mixsph::runtime {

struct RunOptions {
    std::string config_path;
    std::vector<std::string> overrides; ///< --set key=value
    std::string out_dir;                ///< default: runs/<name>
    int threads = 0;                    ///< 0 = all cores
    double max_wall_seconds = 0;        ///< 0 = no limit
    bool fresh = false;
    bool follow_symlinks = false; ///< allow links out of the run directory
};

int run_command(const RunOptions& opt);

} // namespace mixsph::runtime
