#pragma once
// A campaign's cases as extraction sees them (docs/jobs.md): each case's name, id, state
// and swept parameters, and its run; and one table of an extraction over every case,
// the case's columns before the extraction's own.
#include "extract/run_reader.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mixsph::extract {

struct CampaignCase {
    std::string name, id, state; ///< state as `jobs status` judges it now
    std::map<std::string, std::string> parameters;
    std::string run_dir;
};

struct CampaignCases {
    std::string campaign;
    std::vector<std::string> keys; ///< every parameter any case sets, in order
    std::vector<CampaignCase> cases;

    /// "case,id,state,<keys>" and, for one case, its cells in those columns.
    std::string header() const;
    std::string cells(const CampaignCase& c) const;
};

/// The manifest's cases; throws io::ConfigErrors for a bad manifest. `root` (if
/// non-empty) replaces the manifest's, as `jobs run --root` did. A root holding a symbolic
/// link that leads out of it (as `jobs run` checks it) is an ExtractError unless
/// `follow_symlinks`: the cases' runs are then read as they are.
CampaignCases campaign_cases(const std::string& manifest, const std::string& root,
                             bool follow_symlinks);

/// CSV: `case,id,state,<parameters>,<the extraction's columns>,note`, each row of a
/// case's extraction (a CSV with a header) after the case's cells. A case the
/// extraction fails for (no run yet, no frame, ...) is one row with empty numbers and
/// the reason as its note.
std::string campaign_csv(const CampaignCases& cases,
                         const std::function<std::string(const RunFrames&)>& extraction);

} // namespace mixsph::extract
