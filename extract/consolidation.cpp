#include "extract/consolidation.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mixsph::extract {

namespace {
constexpr int kTerms = 200; // exp(-M^2 T_v) of the last term: below 1e-300 for T_v >= 0.005
}

TerzaghiColumn TerzaghiColumn::of(const SimulationParams& p) {
    const double nu = p.soil.poisson_ratio, phi_s = p.soil.volume_fraction;
    const double M = phi_s * p.soil.youngs_modulus * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    const double Kw = p.water.density * p.water.sound_speed * p.water.sound_speed;
    const double phi_f = 1 - phi_s;
    TerzaghiColumn c;
    c.height = p.column.height;
    c.surcharge = p.soil.surcharge;
    c.B = 1 / (1 + phi_f * M / Kw);
    c.cv = p.coupling.conductivity / (p.water.density * p.numerics.gravity) / (1 / M + phi_f / Kw);
    return c;
}

double TerzaghiColumn::excess(double z, double Tv) const {
    double sum = 0;
    for (int m = 0; m < kTerms; ++m) {
        const double M = M_PI * (2 * m + 1) / 2;
        sum += 2 / M * std::sin(M * z / height) * std::exp(-M * M * Tv);
    }
    return sum;
}

double TerzaghiColumn::degree_below(double z, double Tv) const {
    // the integral of sin(M z / H) from z to H is (H / M) cos(M z / H), as cos M = 0
    double sum = 0;
    for (int m = 0; m < kTerms; ++m) {
        const double M = M_PI * (2 * m + 1) / 2;
        sum += 2 / (M * M) * std::cos(M * z / height) * std::exp(-M * M * Tv);
    }
    return 1 - sum * height / (height - z);
}

std::string consolidation_csv(const RunFrames& r) {
    const auto& p = r.config.sim;
    if (!has_soil(p.kind) || p.soil.surcharge <= 0)
        throw ExtractError(r.dir + ": not a consolidation run (no soil surcharge)");
    const TerzaghiColumn c = TerzaghiColumn::of(p);
    const double dx = p.resolution.dx, Bq = c.B * c.surcharge;
    std::ostringstream o;
    o << "time,time_factor,base_excess,base_series,mean_excess,mean_series\n";
    char line[200];
    for (std::size_t k = 0; k < r.files.size(); ++k) {
        const auto f = r.read(k);
        const auto it = f.phases.find("water");
        if (it == f.phases.end()) throw ExtractError(r.files[k] + ": no water phase");
        const auto& w = it->second;
        const double Tv = c.time_factor(f.time);
        double base = 0, base_series = 0, mean = 0;
        int nb = 0, nm = 0;
        for (std::size_t a = 0; a < w.count; ++a) {
            const double y = w.at("position", a, 1), u = w.at("pressure_excess", a) / Bq;
            if (y < 2 * dx) base += u, base_series += c.excess(c.height - y, Tv), ++nb;
            if (y < c.height) mean += u, ++nm;
        }
        if (nb == 0 || nm == 0) throw ExtractError(r.files[k] + ": no water in the column");
        std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", f.time, Tv, base / nb,
                      base_series / nb, mean / nm, 1 - c.degree(Tv));
        o << line;
    }
    return o.str();
}

} // namespace mixsph::extract
