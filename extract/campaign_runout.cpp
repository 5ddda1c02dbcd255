#include "extract/campaign_runout.hpp"

#include "extract/campaign_table.hpp"
#include "extract/csv_format.hpp"
#include "extract/runout.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

namespace mixsph::extract {

std::string campaign_runout(const std::string& manifest_path, const std::string& root, double time,
                            double front_fraction, bool json, bool follow_symlinks) {
    const CampaignCases m = campaign_cases(manifest_path, root, follow_symlinks);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::string csv = m.header() +
                      ",time,front,front_min_height,height,slope,initial_length,initial_height,"
                      "aspect_ratio,runout,stopped,note\n";
    for (const auto& c : m.cases) {
        std::optional<Runout> r;
        std::string note;
        try {
            // the root was looked at for links leading out of it by campaign_cases
            const RunFrames run = open_run(c.run_dir, true);
            r = compute_runout(run, std::isnan(time) ? run.times.size() - 1 : run.nearest(time),
                               front_fraction);
        } catch (const std::exception& e) {
            note = e.what();
        }
        nlohmann::ordered_json row;
        row["case"] = c.name;
        row["id"] = c.id;
        row["state"] = c.state;
        csv += m.cells(c);
        for (const auto& k : m.keys) {
            const auto it = c.parameters.find(k);
            row["parameters"][k] = it == c.parameters.end() ? "" : it->second;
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
