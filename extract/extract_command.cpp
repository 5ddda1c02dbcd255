#include "extract/extract_command.hpp"
#include "extract/campaign_runout.hpp"
#include "extract/campaign_table.hpp"
#include "extract/consolidation.hpp"
#include "extract/csv_format.hpp"
#include "extract/pore_pressure.hpp"
#include "extract/probe.hpp"
#include "extract/runout.hpp"

#include "extract/deposit.hpp"
#include "extract/run_reader.hpp"
#include "io/atomic_file.hpp"
#include "io/text_list.hpp"
#include "os/child_process.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

namespace mixsph::extract {

namespace {

std::size_t pick(const RunFrames& r, double t) {
    return std::isnan(t) ? r.times.size() - 1 : r.nearest(t);
}

std::string num(double v) {
    return csv_number(v);
}

void emit(const ExtractOptions& o, const std::string& text) {
    if (o.out.empty())
        std::cout << text;
    else
        try {
            io::write_file_atomically(o.out, text); // all or nothing
        } catch (const std::runtime_error& e) {
            // the user's path (no such directory, no permission, a full disk): bad input
            throw ExtractError(std::string("--out: ") + e.what());
        }
}

std::string profile_csv(const RunFrames& r, std::size_t k) {
    const auto f = r.read(k);
    const auto s = soil_positions(f, r.files[k], r.config.sim);
    std::ostringstream o;
    o << "time,x,height\n";
    for (const auto& p : surface_profile(grid_of(r), s.x, s.y))
        o << num(f.time) << "," << num(p.x) << "," << num(p.height) << "\n";
    return o.str();
}

std::string runout_text(const RunFrames& r, std::size_t k, double front_fraction, bool json) {
    const Runout d = compute_runout(r, k, front_fraction);
    std::ostringstream o;
    const auto row = [&](const char* key, const std::string& v, bool last = false) {
        if (json)
            o << "  \"" << key << "\": " << v << (last ? "\n" : ",\n");
        else
            o << key << ": " << v << "\n";
    };
    if (json) o << "{\n";
    row("time", num(d.time));
    row("front", num(d.front));
    row("front_min_height", num(d.front_min_height));
    row("height", num(d.height));
    row("slope", num(d.slope));
    row("initial_length", num(d.initial_length));
    row("runout", num(d.runout));
    row("kinetic_energy_soil", std::isnan(d.kinetic_energy_soil) ? (json ? "null" : "unknown")
                                                                 : num(d.kinetic_energy_soil));
    row("stopped", d.stopped ? "true" : "false", true);
    if (json) o << "}\n";
    return o.str();
}

std::string series_csv(const RunFrames& r) {
    const auto series = read_series(r.dir);
    const auto value_at = [&](const std::string& col, double t) {
        if (!series.count(col) || !series.count("time")) return std::nan("");
        const auto& ts = series.at("time");
        for (std::size_t i = 0; i < ts.size(); ++i)
            if (std::abs(ts[i] - t) < 1e-9) return series.at(col)[i];
        return std::nan("");
    };
    const DepositGrid g = grid_of(r);
    std::ostringstream o;
    o << "time,step,front,height,kinetic_energy_water,kinetic_energy_soil,"
         "max_excess_pore_pressure\n";
    for (std::size_t k = 0; k < r.files.size(); ++k) {
        const auto f = r.read(k);
        DepositShape d{std::nan(""), std::nan("")}; // empty cells for a run without soil
        if (f.phases.count("soil")) {
            const auto s = soil_positions(f, r.files[k], r.config.sim);
            d = deposit_shape(g, surface_profile(g, s.x, s.y), g.dx);
        }
        double pmax = std::nan("");
        if (f.phases.count("water") && f.phases.at("water").has("pressure_excess")) {
            const auto& w = f.phases.at("water");
            pmax = -1e300;
            for (std::size_t i = 0; i < w.count; ++i)
                pmax = std::max(pmax, w.at("pressure_excess", i));
        }
        // an empty cell where the run has no such quantity, as the other CSVs have
        const auto cell = [](double v) { return csv_number(v, ""); };
        o << num(f.time) << "," << f.step << "," << cell(d.front) << "," << cell(d.height) << ","
          << cell(value_at("kinetic_energy_water", f.time)) << ","
          << cell(value_at("kinetic_energy_soil", f.time)) << "," << cell(pmax) << "\n";
    }
    return o.str();
}

int field_png(const ExtractOptions& o, const RunFrames& r, std::size_t k) {
    // the fields are plot_field.py's (its FIELDS table): it refuses one it does not know,
    // exit 2 with the list, and that is passed on as this command's bad input
    if (o.field.empty()) throw ExtractError("field needs --field NAME");
    if (o.png.empty()) throw ExtractError("field needs --png FILE");
    r.read(k); // validates the frame before Python sees it
    // no shell: a quote or a space in a path is part of the path
    const std::vector<std::string> cmd = {"/usr/bin/python3",
                                          std::string(MIXSPH_TOOLS_DIR) + "/plot_field.py",
                                          r.files[k], o.field, o.png};
    const os::ChildResult rc = os::run_child(cmd, true);
    if (rc.exit_code == 2) { // the script's own refusal: its one line says why
        std::string why = rc.output;
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r'))
            why.pop_back();
        throw ExtractError(why);
    }
    if (rc.exit_code != 0)
        throw ExtractError("plotting failed: " + os::describe_command(cmd) + " exited with " +
                           std::to_string(rc.exit_code) +
                           (rc.output.empty() ? "" : " (" + rc.output + ")"));
    std::cout << o.png << "\n";
    return 0;
}

std::string pressure_csv(const ExtractOptions& o, const RunFrames& r) {
    const Box box = o.box.empty() ? column_box(r) : parse_box(o.box, "--box");
    std::optional<Box> reference;
    if (!o.relative_to.empty()) reference = parse_box(o.relative_to, "--relative-to");
    std::optional<std::size_t> only;
    if (!std::isnan(o.time)) only = r.nearest(o.time);
    return pore_pressure_csv(r, box, reference, only);
}

std::string probe_text(const ExtractOptions& o, const RunFrames& r) {
    if (o.points.empty() == o.line.empty())
        throw ExtractError(
            "probe needs --points x,y;x,y;... or --line x0,y0,x1,y1,N (one of them)");
    const auto points = o.line.empty() ? parse_points(o.points) : parse_line(o.line);
    std::optional<std::size_t> only;
    if (!std::isnan(o.time)) only = r.nearest(o.time);
    return probe_csv(r, o.field, points, only);
}

/// Every extraction, once: the CLI's choices, its help and the unknown-name message all read
/// this table, so a new extraction is one row here. `text` is the CSV of one run for those
/// that --campaign gives for every case.
struct Extraction {
    const char* name;
    int (*run)(const ExtractOptions&, const RunFrames&);
    std::string (*text)(const ExtractOptions&, const RunFrames&) = nullptr;
};

const Extraction kExtractions[] = {
    {"profile",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, profile_csv(r, pick(r, o.time)));
         return 0;
     }},
    {"runout",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, runout_text(r, pick(r, o.time), o.front_height, o.json));
         return 0;
     }},
    {"series",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, series_csv(r));
         return 0;
     },
     [](const ExtractOptions&, const RunFrames& r) { return series_csv(r); }},
    {"field",
     [](const ExtractOptions& o, const RunFrames& r) { return field_png(o, r, pick(r, o.time)); }},
    {"consolidation",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, consolidation_csv(r));
         return 0;
     }},
    {"pressure",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, pressure_csv(o, r));
         return 0;
     },
     pressure_csv},
    {"probe",
     [](const ExtractOptions& o, const RunFrames& r) {
         emit(o, probe_text(o, r));
         return 0;
     },
     probe_text},
};

const Extraction* find_extraction(const std::string& name) {
    const auto* e = std::find_if(std::begin(kExtractions), std::end(kExtractions),
                                 [&](const Extraction& x) { return name == x.name; });
    if (e == std::end(kExtractions))
        throw ExtractError("unknown extraction '" + name + "' (" + extraction_names_text(", ") +
                           ")");
    return e;
}

/// One table over a campaign's cases: runout's own (and its JSON), the others' CSV
/// after each case's columns.
std::string campaign_text(const ExtractOptions& o) {
    if (o.what == "runout")
        return campaign_runout(o.campaign, o.root, o.time, o.front_height, o.json,
                               o.follow_symlinks);
    const Extraction* e = find_extraction(o.what);
    return campaign_csv(campaign_cases(o.campaign, o.root, o.follow_symlinks),
                        [&](const RunFrames& r) { return e->text(o, r); });
}

} // namespace

std::vector<std::string> extraction_names() {
    std::vector<std::string> names;
    for (const auto& e : kExtractions)
        names.emplace_back(e.name);
    return names;
}

std::vector<std::string> campaign_extraction_names() {
    std::vector<std::string> names = {"runout"};
    for (const auto& e : kExtractions)
        if (e.text) names.emplace_back(e.name);
    return names;
}

std::string extraction_names_text(const std::string& last_separator) {
    return io::joined(extraction_names(), ", ", last_separator);
}

int extract_command(const ExtractOptions& o) {
    if (!o.campaign.empty()) {
        const auto names = campaign_extraction_names();
        if (std::find(names.begin(), names.end(), o.what) == names.end() || !o.run_dir.empty()) {
            std::cerr << "mixsph extract: --campaign goes with " << io::joined(names, ", ", " or ")
                      << " and no run directory\n";
            return 2;
        }
        try {
            emit(o, campaign_text(o));
            return 0;
        } catch (const io::ConfigErrors& e) {
            std::cerr << e.format() << "mixsph extract: " << e.errors.size() << " error(s) in "
                      << o.campaign << "\n";
            return 2;
        } catch (const ExtractError& e) {
            std::cerr << "mixsph extract: " << e.what() << "\n";
            return 2;
        }
    }
    if (o.run_dir.empty()) {
        std::cerr
            << "mixsph extract: a run directory (or runout --campaign MANIFEST) is required\n";
        return 2;
    }
    try {
        return find_extraction(o.what)->run(o, open_run(o.run_dir, o.follow_symlinks));
    } catch (const ExtractError& e) {
        std::cerr << "mixsph extract: " << e.what() << "\n";
        return 2;
    }
}

} // namespace mixsph::extract
