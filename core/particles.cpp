#include "core/particles.hpp"

namespace mixsph {

namespace {
// Padding values: far away (so pairs are masked out by distance too) but finite, so
// a masked lane never produces inf * 0 = NaN.
constexpr double kFarAway = 1.0e15;

double pad_value(const std::string& name) {
    if (name == "position") return kFarAway;
    if (name == "partial_density" || name == "mass" || name == "volume_fraction") return 1.0;
    return 0.0;
}
} // namespace

void resize_registry(FieldRegistry reg, std::size_t count) {
    for (auto& f : reg.real)
        for (auto* c : f.columns) {
            c->resize(count + kLanes);
            for (std::size_t i = count; i < c->size(); ++i)
                (*c)[i] = pad_value(f.name);
        }
    for (auto& f : reg.index) {
        f.column->resize(count + kLanes);
        for (std::size_t i = count; i < f.column->size(); ++i)
            (*f.column)[i] = -1;
    }
}

FieldRegistry WaterParticles::registry() {
    FieldRegistry r;
    r.real = {
        {"position", "m", FieldRole::State, {&x, &y}},
        {"velocity", "m/s", FieldRole::State, {&vx, &vy}},
        {"mass", "kg", FieldRole::State, {&mass}},
        {"partial_density", "kg/m^3", FieldRole::State, {&rho}},
        {"volume_fraction", "1", FieldRole::State, {&phi}},
        {"acceleration", "m/s^2", FieldRole::BetweenStep, {&ax, &ay}},
        {"partial_density_rate", "kg/m^3/s", FieldRole::BetweenStep, {&drho}},
        {"volume_fraction_rate", "1/s", FieldRole::BetweenStep, {&dphi}},
        // optional: a checkpoint from before it existed resumes with it recomputed
        {"viscous_stress", "Pa", FieldRole::BetweenStep, {&txx, &txy, &tyy}, true},
        {"delta_gradient", "kg/m^4", FieldRole::BetweenStep, {&Gx, &Gy}, true},
    };
    r.index = {{"id", &id}};
    return r;
}

void WaterParticles::resize(std::size_t count) {
    n = count;
    resize_registry(registry(), count);
}

FieldRegistry PlatenParticles::registry() {
    FieldRegistry r;
    r.real = {
        {"position", "m", FieldRole::State, {&x, &y}},
        {"velocity", "m/s", FieldRole::State, {&vx, &vy}},
        {"mass", "kg", FieldRole::State, {&mass}},
        {"acceleration", "m/s^2", FieldRole::BetweenStep, {&ax, &ay}},
    };
    r.index = {{"id", &id}};
    return r;
}

void PlatenParticles::resize(std::size_t count) {
    n = count;
    resize_registry(registry(), count);
}

FieldRegistry SoilParticles::registry() {
    FieldRegistry r;
    r.real = {
        {"position", "m", FieldRole::State, {&x, &y}},
        {"velocity", "m/s", FieldRole::State, {&vx, &vy}},
        {"mass", "kg", FieldRole::State, {&mass}},
        {"partial_density", "kg/m^3", FieldRole::State, {&rho}},
        {"stress", "Pa", FieldRole::State, {&sxx, &syy, &sxy, &szz}},
        {"plastic_strain", "1", FieldRole::State, {&eps_p}},
        {"external_load", "m/s^2", FieldRole::State, {&load_ay}},
        {"acceleration", "m/s^2", FieldRole::BetweenStep, {&ax, &ay}},
        {"partial_density_rate", "kg/m^3/s", FieldRole::BetweenStep, {&drho}},
        {"stress_rate", "Pa/s", FieldRole::BetweenStep, {&dsxx, &dsyy, &dsxy, &dszz}},
        {"plastic_strain_rate", "1/s", FieldRole::BetweenStep, {&deps_p}},
        // optional: a checkpoint from before it existed is single-rate, whose rates
        // compute it again before they read it
        {"pore_pressure_gradient", "Pa/m", FieldRole::BetweenStep, {&gpx, &gpy}, true},
    };
    r.index = {{"id", &id}};
    return r;
}

void SoilParticles::resize(std::size_t count) {
    n = count;
    resize_registry(registry(), count);
}

FieldRegistry WallParticles::registry() {
    FieldRegistry r;
    r.real = {
        {"position", "m", FieldRole::State, {&x, &y}},
        {"mass", "kg", FieldRole::State, {&mass}},
        {"normal", "1", FieldRole::State, {&nx_out, &ny_out}},
    };
    r.index = {{"id", &id}};
    return r;
}

void WallParticles::resize(std::size_t count) {
    n = count;
    resize_registry(registry(), count);
}

} // namespace mixsph
