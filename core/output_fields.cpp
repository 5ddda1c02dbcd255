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
    return groups;
}

} // namespace mixsph
