#include "core/stability.hpp"

#include "core/case_builder.hpp"
#include "core/soil/drucker_prager.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mixsph {

namespace {
std::string fmt(const char* f, double a, double b, double c, double d = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c, d);
    return buf;
}
} // namespace

double expected_max_speed(const SimulationParams& p) {
    // A collapsing body reaches about sqrt(2 g H) with H its initial height.
    return std::sqrt(2.0 * p.numerics.gravity * reference_water_surface(p));
}

std::vector<TimeStepLimit> time_step_limits(const SimulationParams& p) {
    const double h = p.h();
    std::vector<TimeStepLimit> out;
    const double c = p.water.sound_speed, v = expected_max_speed(p);
    out.push_back(
        {"acoustic", p.numerics.cfl * h / (c + v),
         fmt("cfl h / (c_f + v_max) = %.3g * %.3g m / (%.3g + %.3g m/s), v_max = sqrt(2 g H)",
             p.numerics.cfl, h, c, v)});
    if (p.water.viscosity > 0) {
        const double nu = p.water.viscosity / p.water.density;
        out.push_back({"viscous", 0.125 * h * h / nu,
                       fmt("0.125 h^2 / nu = 0.125 * (%.3g m)^2 / %.3g m^2/s%.0s", h, nu, 0)});
    }
    if (has_soil(p.kind)) {
        const double vs = std::sqrt(2.0 * p.numerics.gravity * p.column.height);
        out.push_back({"soil acoustic", p.numerics.cfl * h / (p.soil.sound_speed + vs),
                       fmt("cfl h / (c_s + v_max) = %.3g * %.3g m / (%.3g + %.3g m/s)",
                           p.numerics.cfl, h, p.soil.sound_speed, vs),
                       true});
        // The stress follows Hooke's law with E and nu whatever soil.sound_speed says: a
        // soil stiffer than c_s (the paper's c_s is sqrt(K / rho~_s) of Table 1's soil)
        // carries waves faster than c_s, and the step must resolve them too
        const double K = bulk_modulus(p.soil.youngs_modulus, p.soil.poisson_ratio);
        const double c_bulk = std::sqrt(K / p.soil.density);
        if (c_bulk > p.soil.sound_speed)
            out.push_back({"soil elastic", p.numerics.cfl * h / (c_bulk + vs),
                           fmt("cfl h / (sqrt(K / rho~_s) + v_max) = %.3g * %.3g m / (%.4g + "
                               "%.3g m/s), K = E / (3 (1 - 2 nu)); soil.sound_speed is below "
                               "this soil's bulk wave speed",
                               p.numerics.cfl, h, c_bulk, vs),
                           true});
        // the hourglass control is a viscosity nu = zeta c_s h (its mu over rho~_s phi_s0)
        if (p.soil.hourglass_viscosity > 0) {
            const double nu = p.soil.hourglass_viscosity * p.soil.sound_speed * h;
            out.push_back({"soil hourglass", 0.125 * h * h / nu,
                           fmt("0.125 h^2 / nu = 0.125 * (%.3g m)^2 / %.3g m^2/s, nu = "
                               "soil.hourglass_viscosity c_s h%.0s",
                               h, nu, 0),
                           true});
        }
    }
    // the body force per unit mass: gravity, and along x a hydraulic gradient's i g
    const double i = p.tank.hydraulic_gradient;
    const double f = p.numerics.gravity * std::sqrt(1.0 + i * i);
    out.push_back({"force", 0.25 * std::sqrt(h / f),
                   fmt("0.25 sqrt(h / f) = 0.25 sqrt(%.3g m / %.3g m/s^2), f = g sqrt(1 + i^2)%.0s",
                       h, f, 0)});
    return out;
}

int largest_substeps(const std::vector<TimeStepLimit>& limits, double dt) {
    double limit = std::numeric_limits<double>::infinity();
    for (const auto& l : limits)
        if (!l.soil) limit = std::min(limit, l.limit);
    if (!(dt > 0) || !(limit >= 2 * dt)) return 1;
    // at most 10^6 (the key's range); the product N dt as the run computes it
    int n = static_cast<int>(std::min(std::floor(limit / dt), 1e6));
    while (n > 1 && n * dt > limit)
        --n;
    return n;
}

std::vector<AccuracyWarning> accuracy_warnings(const SimulationParams& p) {
    std::vector<AccuracyWarning> out;
    // Weak compressibility holds while the flow's Mach number is small: the density then
    // varies by about (v / c_f)^2. The paper's c_f = 10 m/s is 8 times its tank's
    // sqrt(2 g H); below 5 times, the water's density moves by more than 4%
    const bool has_water = p.kind == CaseKind::DamBreak || p.tank.water_depth > 0;
    const double v = expected_max_speed(p), cf = p.water.sound_speed;
    if (has_water && cf < 5 * v)
        out.push_back({"water.sound_speed",
                       fmt("c_f = %.4g m/s is %.3g times the flow's expected top speed sqrt(2 g H) "
                           "= %.4g m/s: the weakly compressible water's density will vary by "
                           "about (v / c_f)^2 = %.2g%%; 10 times is the usual choice (the paper's "
                           "10 m/s is 8 times)",
                           cf, cf / v, v, 100 * (v / cf) * (v / cf))});
    return out;
}

} // namespace mixsph
