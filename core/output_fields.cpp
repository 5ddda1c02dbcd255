#include "core/output_fields.hpp"

namespace mixsph {

namespace {

/// order[k] = storage index of the k-th smallest id (ids are 0..n-1 by construction).
std::vector<std::size_t> id_order(const IndexColumn& id, std::size_t n) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[static_cast<std::size_t>(id[i])] = i;
    return order;
}

OutputField vector_field(const std::string& name, const std::string& units, const RealColumn& x,
                         const RealColumn& y, const std::vector<std::size_t>& order) {
    OutputField f{name, units, 2, std::vector<double>(2 * order.size())};
    for (std::size_t k = 0; k < order.size(); ++k) {
        f.data[2 * k] = x[order[k]];
        f.data[2 * k + 1] = y[order[k]];
    }
    return f;
}

template <class Fn>
OutputField scalar_field(const std::string& name, const std::string& units,
                         const std::vector<std::size_t>& order, Fn&& value) {
    OutputField f{name, units, 1, std::vector<double>(order.size())};
    for (std::size_t k = 0; k < order.size(); ++k)
        f.data[k] = value(order[k]);
    return f;
}

/// id order, ids and the attributes every group carries.
OutputGroup group_of(const Simulation& sim, const char* name, const IndexColumn& id, std::size_t n,
                     std::vector<std::size_t>& order) {
    order = id_order(id, n);
    OutputGroup g{
        name, n, std::vector<std::int64_t>(n), {}, {{"smoothing_length", sim.params().h()}}};
    for (std::size_t k = 0; k < n; ++k)
        g.ids[k] = id[order[k]];
    return g;
}

OutputField mass_field(const RealColumn& mass, const std::vector<std::size_t>& order) {
    // per unit depth in plane strain: the volume m / (density volume_fraction) is an area
    return scalar_field("mass", "kg/m", order, [&](std::size_t i) { return mass[i]; });
}

} // namespace

std::vector<OutputGroup> output_groups(const Simulation& sim) {
    std::vector<OutputGroup> groups;
    const auto& w = sim.state().water;
    if (w.n > 0) {
        std::vector<std::size_t> order;
        OutputGroup g = group_of(sim, "water", w.id, w.n, order);
        const auto& eos = sim.eos();
        auto pressure = [&](std::size_t i) { return eos.pressure(w.rho[i] / w.phi[i]); };
        g.fields.push_back(vector_field("position", "m", w.x, w.y, order));
        g.fields.push_back(vector_field("velocity", "m/s", w.vx, w.vy, order));
        g.fields.push_back(scalar_field("pressure", "Pa", order, pressure));
        g.fields.push_back(scalar_field("pressure_excess", "Pa", order, [&](std::size_t i) {
            return pressure(i) - sim.hydrostatic_pressure(w.y[i]);
        }));
        g.fields.push_back(scalar_field("density", "kg/m^3", order,
                                        [&](std::size_t i) { return w.rho[i] / w.phi[i]; }));
        g.fields.push_back(
            scalar_field("volume_fraction", "1", order, [&](std::size_t i) { return w.phi[i]; }));
        g.fields.push_back(mass_field(w.mass, order));
        groups.push_back(std::move(g));
    }
    const auto& s = sim.state().soil;
    if (s.n > 0) {
        std::vector<std::size_t> order;
        OutputGroup g = group_of(sim, "soil", s.id, s.n, order);
        g.fields.push_back(vector_field("position", "m", s.x, s.y, order));
        g.fields.push_back(vector_field("velocity", "m/s", s.vx, s.vy, order));
        OutputField stress{"stress", "Pa", 4, std::vector<double>(4 * s.n)};
        for (std::size_t k = 0; k < s.n; ++k) {
            const std::size_t i = order[k];
            stress.data[4 * k] = s.sxx[i];
            stress.data[4 * k + 1] = s.syy[i];
            stress.data[4 * k + 2] = s.sxy[i];
            stress.data[4 * k + 3] = s.szz[i];
        }
        g.fields.push_back(std::move(stress));
        const double inv = 1.0 / sim.params().soil.density;
        g.fields.push_back(scalar_field("volume_fraction", "1", order,
                                        [&](std::size_t i) { return s.rho[i] * inv; }));
        g.fields.push_back(
            scalar_field("plastic_strain", "1", order, [&](std::size_t i) { return s.eps_p[i]; }));
        g.fields.push_back(mass_field(s.mass, order));
        // the grains' intrinsic density, as the water's `density` is the water's: the
        // partial density is density x volume_fraction for both phases
        const double rho_s = sim.params().soil.density;
        g.fields.push_back(
            scalar_field("density", "kg/m^3", order, [&](std::size_t) { return rho_s; }));
        groups.push_back(std::move(g));
    }
    const auto& pl = sim.state().platen;
    if (pl.n > 0) { // the loading platen: where the load sits, and how fast it settles
        std::vector<std::size_t> order;
        OutputGroup g = group_of(sim, "platen", pl.id, pl.n, order);
        g.fields.push_back(vector_field("position", "m", pl.x, pl.y, order));
        g.fields.push_back(vector_field("velocity", "m/s", pl.vx, pl.vy, order));
        g.fields.push_back(mass_field(pl.mass, order));
        groups.push_back(std::move(g));
    }
    return groups;
}

OutputGroup wall_group(const Simulation& sim) {
    const auto& wl = sim.state().walls;
    std::vector<std::size_t> order;
    OutputGroup g = group_of(sim, "walls", wl.id, wl.n, order);
    g.fields.push_back(vector_field("position", "m", wl.x, wl.y, order));
    g.fields.push_back(vector_field("normal", "1", wl.nx_out, wl.ny_out, order));
    g.fields.push_back(mass_field(wl.mass, order));
    return g;
}

} // namespace mixsph
