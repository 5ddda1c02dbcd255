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

} // namespace

std::vector<OutputGroup> output_groups(const Simulation& sim) {
    std::vector<OutputGroup> groups;
    const auto& w = sim.state().water;
    if (w.n > 0) {
        const auto order = id_order(w.id, w.n);
        OutputGroup g{"water", w.n, {}, {}};
        g.ids.resize(w.n);
        for (std::size_t k = 0; k < w.n; ++k)
            g.ids[k] = w.id[order[k]];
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
        groups.push_back(std::move(g));
    }
    const auto& s = sim.state().soil;
    if (s.n > 0) {
        const auto order = id_order(s.id, s.n);
        OutputGroup g{"soil", s.n, {}, {}};
        g.ids.resize(s.n);
        for (std::size_t k = 0; k < s.n; ++k)
            g.ids[k] = s.id[order[k]];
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
        groups.push_back(std::move(g));
    }
    const auto& pl = sim.state().platen;
    if (pl.n > 0) { // the loading platen: where the load sits, and how fast it settles
        const auto order = id_order(pl.id, pl.n);
        OutputGroup g{"platen", pl.n, {}, {}};
        g.ids.resize(pl.n);
        for (std::size_t k = 0; k < pl.n; ++k)
            g.ids[k] = pl.id[order[k]];
        g.fields.push_back(vector_field("position", "m", pl.x, pl.y, order));
        g.fields.push_back(vector_field("velocity", "m/s", pl.vx, pl.vy, order));
        groups.push_back(std::move(g));
    }
    return groups;
}

} // namespace mixsph
