#pragma once
// `mixsph extract runout --campaign MANIFEST`: the runout of every case of a campaign,
// one row per case with the case's swept parameters as columns (Fig. 7 / Fig. 10 input).
#include <string>

namespace mixsph::extract {

/// CSV (or JSON) text. Cases with no frame yet, or not reaching `time`, get empty
/// numbers and a note. Throws io::ConfigErrors for a bad manifest.
/// `root` (if non-empty) replaces the manifest's, as `jobs run --root` did.
/// `front_fraction` as compute_runout's; `follow_symlinks` as campaign_cases's.
std::string campaign_runout(const std::string& manifest, const std::string& root, double time,
                            double front_fraction, bool json, bool follow_symlinks);

} // namespace mixsph::extract
