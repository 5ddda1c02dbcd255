#include "extract/campaign_table.hpp"

#include "extract/csv_format.hpp"
#include "io/campaign_layout.hpp"
#include "io/links_out.hpp"
#include "jobs/case_state.hpp"
#include "jobs/manifest.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>

namespace mixsph::extract {

CampaignCases campaign_cases(const std::string& manifest, const std::string& root,
                             bool follow_symlinks) {
    const jobs::Manifest m = jobs::load_manifest(manifest, root);
    if (const auto links = io::links_out_of(m.root, io::kCampaignRootDepth);
        !links.empty() && !follow_symlinks)
        throw ExtractError(io::links_out_refusal(links, "campaign root", m.root));
    CampaignCases out;
    out.campaign = m.campaign;
    std::set<std::string> keys;
    for (const auto& c : m.cases)
        for (const auto& kv : c.spec.parameters)
            keys.insert(kv.first);
    out.keys.assign(keys.begin(), keys.end());
    const double now = jobs::epoch_seconds();
    for (const auto& c : m.cases)
        out.cases.push_back({c.spec.name,
                             c.id,
                             jobs::inspect_case(c, now).state,
                             {c.spec.parameters.begin(), c.spec.parameters.end()},
                             jobs::case_run_dir(c)});
    return out;
}

std::string CampaignCases::header() const {
    std::string h = "case,id,state";
    for (const auto& k : keys)
        h += "," + k;
    return h;
}

std::string CampaignCases::cells(const CampaignCase& c) const {
    std::string s = csv_field(c.name) + "," + c.id + "," + c.state;
    for (const auto& k : keys) {
        const auto it = c.parameters.find(k);
        s += "," + csv_field(it == c.parameters.end() ? "" : it->second);
    }
    return s;
}

namespace {

/// The lines of a CSV text (no line holds a newline: every cell is a number or a state).
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

std::size_t columns_of(const std::string& header) {
    return static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

} // namespace

std::string campaign_csv(const CampaignCases& cases,
                         const std::function<std::string(const RunFrames&)>& extraction) {
    struct Result {
        std::vector<std::string> lines; ///< the extraction's header and rows
        std::string note;
    };
    std::vector<Result> results;
    std::optional<std::string> header; // the extraction's, from the first case it worked for
    for (const auto& c : cases.cases) {
        Result res;
        try {
            // the root was looked at for links leading out of it by campaign_cases
            res.lines = lines_of(extraction(open_run(c.run_dir, true)));
            if (res.lines.empty()) throw ExtractError("no output");
            if (!header) header = res.lines.front();
            if (res.lines.front() != *header)
                throw ExtractError("its columns (" + res.lines.front() +
                                   ") are not the first case's");
        } catch (const std::exception& e) {
            res.lines.clear();
            res.note = e.what();
        }
        results.push_back(std::move(res));
    }
    std::string out = cases.header() + (header ? "," + *header : std::string()) + ",note\n";
    const std::string empty(header ? columns_of(*header) : 0, ',');
    for (std::size_t k = 0; k < results.size(); ++k) {
        const std::string prefix = cases.cells(cases.cases[k]);
        if (results[k].lines.empty()) {
            out += prefix + empty + "," + csv_field(results[k].note) + "\n";
            continue;
        }
        for (std::size_t i = 1; i < results[k].lines.size(); ++i)
            out += prefix + "," + results[k].lines[i] + ",\n";
    }
    return out;
}

} // namespace mixsph::extract
