#pragma once
// `mixsph extract profile|runout|series|field|consolidation|pressure|probe RUN_DIR`
// (docs/cli.md, docs/tools.md).
#include <limits>
#include <string>
#include <vector>

namespace mixsph::extract {

struct ExtractOptions {
    std::string what; ///< profile, runout, series, field, consolidation, pressure, probe
    std::string run_dir;
    std::string campaign; ///< runout, series, pressure, probe: a manifest instead of one run
    std::string root;     ///< with campaign: the root `jobs run --root` used
    double time = std::numeric_limits<double>::quiet_NaN(); ///< NaN: the last frame
    bool json = false;                                      ///< runout as JSON
    /// runout: the front where the deposit is this fraction of H_i deep (NaN: dx deep)
    double front_height = std::numeric_limits<double>::quiet_NaN();
    std::string out;              ///< write here (atomically) instead of stdout
    std::string field;            ///< field, probe: which one (probe: NAME or PHASE/NAME)
    std::string png;              ///< field: the picture to write
    std::string box;              ///< pressure: "x0,x1,y0,y1" (m); empty: the initial column
    std::string relative_to;      ///< pressure: a reference box, or empty for none
    std::string points;           ///< probe: "x,y;x,y;..." (m)
    std::string line;             ///< probe: "x0,y0,x1,y1,N" instead of points
    bool follow_symlinks = false; ///< read through links leading out of the run (or root)
};

/// The extractions, in the order help lists them.
std::vector<std::string> extraction_names();
/// Those that --campaign gives for every case of a manifest.
std::vector<std::string> campaign_extraction_names();
/// "profile, runout, ..." with `last_separator` before the last name (", " or " or ").
std::string extraction_names_text(const std::string& last_separator);

/// 0 done, 2 bad input (message on stderr; nothing written). A run directory (or campaign
/// root) holding a symbolic link that leads out of it is bad input unless
/// `follow_symlinks`, as `mixsph run` (`jobs run`) refuses it.
int extract_command(const ExtractOptions& o);

} // namespace mixsph::extract
