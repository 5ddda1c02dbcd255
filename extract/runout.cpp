#include "extract/runout.hpp"

#include "core/case_builder.hpp"
#include "extract/csv_format.hpp"

#include <algorithm>
#include <cmath>

namespace mixsph::extract {

DepositGrid grid_of(const RunFrames& r) {
    const auto& p = r.config.sim;
    const double dx = p.resolution.dx;
    return {dx, p.h(), p.tank.length, p.soil.volume_fraction * dx * dx, p.soil.volume_fraction};
}

SoilXY soil_positions(const io::FrameData& f, const std::string& file, const SimulationParams& p) {
    const auto it = f.phases.find("soil");
    if (it == f.phases.end()) throw ExtractError(file + ": the run has no soil phase");
    if (it->second.components.at("position") != 2)
        throw ExtractError(file + ": /soil/position: not N x 2");
    // A frame is data from outside: the solver writes only finite positions inside its
    // domain grid (a particle leaving it stops the run), so anything else is refused here,
    // before the surface search, whose loops then stay bounded by the tank.
    const CellGrid domain = domain_grid(p);
    SoilXY s;
    for (std::size_t i = 0; i < it->second.count; ++i) {
        const double x = it->second.at("position", i, 0), y = it->second.at("position", i, 1);
        const auto bad = [&](const std::string& why) {
            throw ExtractError(file + ": /soil/position row " + std::to_string(i) + ": (x, y) = (" +
                               csv_number(x) + ", " + csv_number(y) + ") " + why);
        };
        if (!std::isfinite(x) || !std::isfinite(y)) bad("is not finite");
        if (!domain.contains(x, y))
            bad("lies outside the run's domain, x in [" + csv_number(domain.x0) + ", " +
                csv_number(domain.xmax()) + "), y in [" + csv_number(domain.y0) + ", " +
                csv_number(domain.ymax()) + ")");
        s.x.push_back(x);
        s.y.push_back(y);
    }
    return s;
}

Runout compute_runout(const RunFrames& r, std::size_t k, double front_fraction) {
    const auto f = r.read(k);
    const auto s = soil_positions(f, r.files[k], r.config.sim);
    const DepositGrid g = grid_of(r);
    Runout o;
    o.front_min_height =
        std::isnan(front_fraction) ? g.dx : front_fraction * r.config.sim.column.height;
    const DepositShape d = deposit_shape(g, surface_profile(g, s.x, s.y), o.front_min_height);
    o.time = f.time;
    o.front = d.front;
    o.height = d.height;
    o.slope = d.front > 0 ? d.height / d.front : 0;
    o.initial_length = r.config.sim.column.length;
    o.initial_height = r.config.sim.column.height;
    o.runout = (d.front - o.initial_length) / o.initial_length;
    const auto series = read_series(r.dir);
    double peak = 0;
    if (series.count("kinetic_energy_soil") && series.count("time")) {
        const auto& t = series.at("time");
        const auto& e = series.at("kinetic_energy_soil");
        for (std::size_t i = 0; i < t.size() && t[i] <= f.time + 1e-12; ++i) {
            peak = std::max(peak, e[i]);
            o.kinetic_energy_soil = e[i];
        }
    }
    o.stopped =
        !std::isnan(o.kinetic_energy_soil) && peak > 0 && o.kinetic_energy_soil < 1e-4 * peak;
    return o;
}

} // namespace mixsph::extract
