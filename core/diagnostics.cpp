#include "core/diagnostics.hpp"

#include <cmath>

namespace mixsph {

namespace {
template <class Phase> PhaseDiagnostics diagnostics_of(const Phase& w) {
    PhaseDiagnostics d;
    if (w.n == 0) return d;
    d.front = w.x[0];
    d.max_height = w.y[0];
    for (std::size_t a = 0; a < w.n; ++a) {
        const double v2 = w.vx[a] * w.vx[a] + w.vy[a] * w.vy[a];
        d.kinetic_energy += 0.5 * w.mass[a] * v2;
        d.max_speed = std::max(d.max_speed, std::sqrt(v2));
        d.front = std::max(d.front, w.x[a]);
        d.max_height = std::max(d.max_height, w.y[a]);
        d.mass += w.mass[a];
    }
    return d;
}
} // namespace

PhaseDiagnostics water_diagnostics(const WaterParticles& w) {
    return diagnostics_of(w);
}
PhaseDiagnostics soil_diagnostics(const SoilParticles& s) {
    return diagnostics_of(s);
}

} // namespace mixsph
