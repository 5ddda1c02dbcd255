// The loading platen of the soil phase (soil.surcharge_mode: platen; docs/coupling.md):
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
#include "core/soil/soil_phase.hpp"
#include "core/sph/drift.hpp"

#include <cmath>

namespace mixsph {

double SoilPhase::surcharge_factor(double time) const {
    return params_.soil.surcharge_factor(time);
}

double SoilPhase::surcharge(double time) const {
    return params_.soil.surcharge * surcharge_factor(time);
}

void SoilPhase::platen_kick(double half_dt) {
    auto& pl = platen_;
    for (std::size_t k = 0; k < pl.n; ++k)
        pl.vy[k] += half_dt * pl.ay[k];
}

void SoilPhase::platen_drift(double dt) {
    drift_range(platen_, dt, grid_.period_x, {0, static_cast<long>(platen_.n)});
}

void SoilPhase::platen_predict(double half_dt) {
    const auto& pl = platen_;
    for (std::size_t k = 0; k < pl.n; ++k)
        platen_scratch_.vy[k] = pl.vy[k] + half_dt * pl.ay[k];
}

void SoilPhase::platen_sources(double time) {
    const PassTimer pass(timings_, "platen_sources");
    const auto& pl = platen_;
    const SoilParams& sp = params_.soil;
    const double rho = sp.volume_fraction * sp.density;
    // intrinsic stress whose partial part phi_s0 sigma~ is the load
    const double syy = -surcharge(time) / sp.volume_fraction;
    const double sxx = sp.lateral_coefficient() * syy;
    const double f = 1.0 / (sp.density * rho); // phi / rho^2 with phi = rho / rho~_s
    const long n = static_cast<long>(pl.n);
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) {
        const auto ev = extrapolation_at(pl.x[k], pl.y[k]);
        const auto acc = gather(cells_.rows_around(grid_, pl.x[k], pl.y[k]), ev);
        using Sum = WallSoilExtrapolationSum;
        const double sw = acc.total(Sum::Weight);
        platen_scratch_.vx[k] = sw > 1e-12 * kernel_.alpha_d ? acc.total(Sum::VelocityX) / sw : 0.0;
        platen_scratch_.rho[k] = rho;
        platen_scratch_.mass[k] = pl.mass[k];
        platen_scratch_.vol[k] = pl.mass[k] / rho;
        platen_scratch_.sxx[k] = platen_scratch_.szz[k] = sxx;
        platen_scratch_.syy[k] = syy;
        platen_scratch_.sxy[k] = 0.0;
        platen_scratch_.Sxx[k] = f * sxx;
        platen_scratch_.Syy[k] = f * syy;
        platen_scratch_.Sxy[k] = 0.0;
    }
}

void SoilPhase::platen_acceleration(double time) {
    const PassTimer pass(timings_, "platen_acceleration");
    auto& pl = platen_;
    const auto& s = particles_;
    // the soil's pair forces on the platen, summed in particle order: the same sum on
    // any thread count
    double force = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < s.n; ++i)
        force -= platen_force_y_[i];
    for (std::size_t k = 0; k < pl.n; ++k)
        mass += pl.mass[k];
    // the load on the platen's span: its columns of particles, one dx each
    const double columns = static_cast<double>(pl.n) / params_.platen_rows();
    const double a = (force - surcharge(time) * columns * params_.resolution.dx) / mass;
    for (std::size_t k = 0; k < pl.n; ++k) {
        pl.ax[k] = 0.0;
        pl.ay[k] = a;
    }
}

} // namespace mixsph
