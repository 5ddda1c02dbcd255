// The loading platen of Simulation (soil.surcharge_mode: platen; docs/coupling.md):
// a rigid, frictionless, permeable plate of particles resting on a soil layer's top.
//
// Why: a surcharge spread as body forces over the top rows makes those rows far
// heavier than the soil below them (70 g in the Terzaghi case); they sink into it as
// the consolidation proceeds, and the top row, a free surface under a large stress, is
// pushed out of the layer by its own truncated kernel sum. The platen instead completes
// the top rows' kernel support with particles that carry the prescribed stress, so the
// load enters the soil as a traction, through the same pair terms as the stress inside.
//
// What the soil sees of a platen particle: the stress -q (sigma_yy; K0 times it in and
// out of the plane, no shear: frictionless), the density phi_s0 rho~_s, the platen's
// velocity vertically, and horizontally the soil's own, Shepard-extrapolated (free
// slip). The water does not see it: it takes no part in the volume fraction, the drag
// or the water's passes. The platen moves as one body, vertically only:
//   M dv/dt = F_soil - q L,
// with F_soil the sum of the soil pairs' forces on it and M the mass of its particles
// (each a soil particle's); no gravity acts on it, so the load is exactly q.
#include "core/simulation.hpp"

#include <cmath>

namespace mixsph {

double Simulation::surcharge_factor_at_rates() const {
    // rates are evaluated at t_{n+1}
    const auto& it = state_.integrator;
    return params_.soil.surcharge_factor(static_cast<double>(it.step + 1) * params_.numerics.dt);
}

double Simulation::surcharge_at_rates() const {
    return params_.soil.surcharge * surcharge_factor_at_rates();
}

void Simulation::platen_kick(double half_dt) {
    auto& pl = state_.platen;
    for (std::size_t k = 0; k < pl.n; ++k)
        pl.vy[k] += half_dt * pl.ay[k];
}

void Simulation::platen_predict(double half_dt) {
    const auto& pl = state_.platen;
    for (std::size_t k = 0; k < pl.n; ++k)
        psc_.vy[k] = pl.vy[k] + half_dt * pl.ay[k];
}

void Simulation::platen_sources() {
    const PassTimer pass(timings_, "platen_sources");
    const auto& pl = state_.platen;
    const SoilParams& sp = params_.soil;
    const double rho = sp.volume_fraction * sp.density;
    // intrinsic stress whose partial part phi_s0 sigma~ is the load
    const double syy = -surcharge_at_rates() / sp.volume_fraction;
    const double sxx = sp.lateral_coefficient() * syy;
    const double f = 1.0 / (sp.density * rho); // phi / rho^2 with phi = rho / rho~_s
    const long n = static_cast<long>(pl.n);
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) {
        const auto ev = soil_extrapolation_at(pl.x[k], pl.y[k]);
        const auto acc = gather(soil_cells_.rows_around(grid_, pl.x[k], pl.y[k]), ev);
        const double sw = acc.total(0);
        psc_.vx[k] = sw > 1e-12 * kernel_.alpha_d ? acc.total(6) / sw : 0.0;
        psc_.rho[k] = rho;
        psc_.mass[k] = pl.mass[k];
        psc_.vol[k] = pl.mass[k] / rho;
        psc_.sxx[k] = psc_.szz[k] = sxx;
        psc_.syy[k] = syy;
        psc_.sxy[k] = 0.0;
        psc_.Sxx[k] = f * sxx;
        psc_.Syy[k] = f * syy;
        psc_.Sxy[k] = 0.0;
    }
}

void Simulation::platen_acceleration() {
    const PassTimer pass(timings_, "platen_acceleration");
    auto& pl = state_.platen;
    const auto& s = state_.soil;
    // the soil's pair forces on the platen, summed in particle order: the same sum on
    // any thread count
    double force = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < s.n; ++i)
        force -= platen_fy_[i];
    for (std::size_t k = 0; k < pl.n; ++k)
        mass += pl.mass[k];
    // the load on the platen's span: its columns of particles, one dx each
    const double columns = static_cast<double>(pl.n) / params_.platen_rows();
    const double a = (force - surcharge_at_rates() * columns * params_.resolution.dx) / mass;
    for (std::size_t k = 0; k < pl.n; ++k) {
        pl.ax[k] = 0.0;
        pl.ay[k] = a;
    }
}

} // namespace mixsph
