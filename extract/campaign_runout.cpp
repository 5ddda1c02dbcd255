#include "extract/campaign_runout.hpp"

#include "extract/csv_format.hpp"
#include "extract/run_reader.hpp"
#include "extract/runout.hpp"
#include "io/campaign_layout.hpp"
#include "io/links_out.hpp"
#include "jobs/case_state.hpp"
#include "jobs/manifest.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <set>

namespace mixsph::extract {

std::string campaign_runout(const std::string& manifest_path, const std::string& root, double time,
                            double front_fraction, bool json, bool follow_symlinks) {
    const jobs::Manifest m = jobs::load_manifest(manifest_path, root);
    if (const auto links = io::links_out_of(m.root, io::kCampaignRootDepth);
        !links.empty() && !follow_symlinks)
        throw ExtractError(io::links_out_refusal(links, "campaign root", m.root));
    std::set<std::string> keys; // every parameter any case sets, as columns
    for (const auto& c : m.cases)
        for (const auto& kv : c.spec.parameters)
            keys.insert(kv.first);
    const double now = jobs::epoch_seconds();
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::string csv = "case,id,state";
    for (const auto& k : keys)
        csv += "," + k;
    csv += ",time,front,front_min_height,height,slope,initial_length,initial_height,aspect_ratio,"
           "runout,stopped,note\n";
    for (const auto& c : m.cases) {
        const std::string state = jobs::inspect_case(c, now).state;
        std::optional<Runout> r;
        std::string note;
        try {
            // the root was looked at for links leading out of it above
            const RunFrames run = open_run(jobs::case_run_dir(c), true);
            r = compute_runout(run, std::isnan(time) ? run.times.size() - 1 : run.nearest(time),
                               front_fraction);
        } catch (const std::exception& e) {
            note = e.what();
        }
        nlohmann::ordered_json row;
        row["case"] = c.spec.name;
        row["id"] = c.id;
        row["state"] = state;
        csv += csv_field(c.spec.name) + "," + c.id + "," + state;
        for (const auto& k : keys) {
            const auto it = c.spec.parameters.find(k);
            const std::string v = it == c.spec.parameters.end() ? "" : it->second;
            row["parameters"][k] = v;
            csv += "," + csv_field(v);
        }
        if (r) {
            const double aspect = r->initial_height / r->initial_length;
            for (const auto& [key, v] : std::initializer_list<std::pair<const char*, double>>{
                     {"time", r->time},
                     {"front", r->front},
                     {"front_min_height", r->front_min_height},
                     {"height", r->height},
                     {"slope", r->slope},
                     {"initial_length", r->initial_length},
                     {"initial_height", r->initial_height},
                     {"aspect_ratio", aspect},
                     {"runout", r->runout}}) {
                row[key] = v;
                csv += "," + csv_number(v, "");
            }
            row["stopped"] = r->stopped;
            csv += std::string(",") + (r->stopped ? "true" : "false");
        } else {
            csv += ",,,,,,,,,,";
        }
        row["note"] = note;
        csv += "," + csv_field(note) + "\n";
        rows.push_back(row);
    }
    if (!json) return csv;
    nlohmann::ordered_json j;
    j["campaign"] = m.campaign;
    j["cases"] = rows;
    return j.dump(2) + "\n";
}

} // namespace mixsph::extract
