// Simulation: the step and its order, the cell sort, the start and the resume, the
// health check. The passes are the phases': core/water/, core/soil/, core/coupling/.
#include "core/simulation.hpp"

#include "core/case_builder.hpp"
#include "core/sph/region_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <omp.h>
#include <string>
#include <utility>

namespace mixsph {

namespace {
/// Sorts one phase by cell, permuting every array of its registry together. The
/// columns are permuted in parallel, one whole column per thread at a time (a pure
/// copy: no result depends on which thread moves which column).
template <class Phase>
std::size_t sort_phase(const CellGrid& grid, Phase& p, const RegistryColumns& columns,
                       CellTable& table, CellSorter& sorter, std::vector<RealColumn>& scratch,
                       IndexColumn& index_scratch) {
    const std::size_t escaped = sorter.sort(grid, p.x.data(), p.y.data(), p.n, table);
    // No particle changed position (most steps of a slow flow): nothing to move
    if (sorter.identity()) return escaped;
    scratch.resize(static_cast<std::size_t>(omp_get_max_threads()));
    const long nc = static_cast<long>(columns.real.size());
    RegionGuard guard; // a scratch column may grow: no exception may leave the region
#pragma omp parallel for schedule(dynamic, 1)
    for (long k = 0; k < nc; ++k)
        guard.run([&] {
            sorter.apply(*columns.real[static_cast<std::size_t>(k)],
                         scratch[static_cast<std::size_t>(omp_get_thread_num())]);
        });
    guard.rethrow();
    for (IndexColumn* c : columns.index)
        sorter.apply(*c, index_scratch);
    return escaped;
}
} // namespace

Simulation::Simulation(const SimulationParams& params, SimulationState state, const CellGrid& grid)
    : params_(params), state_(std::move(state)), grid_(grid), kernel_(params.h()),
      wall_cells_(sorted_walls()), water_columns_(state_.water.registry()),
      soil_columns_(state_.soil.registry()), platen_columns_(state_.platen.registry()),
      water_(params_, grid_, kernel_, state_.water, water_cells_, state_.walls, wall_cells_,
             timings_),
      soil_(params_, grid_, kernel_, state_.soil, soil_cells_, state_.platen, platen_cells_,
            state_.walls, wall_cells_, timings_),
      coupling_(params_, grid_, kernel_, state_.water.n, state_.soil.n, state_.walls, wall_cells_,
                timings_) {}

CellTable Simulation::sorted_walls() {
    CellTable table;
    auto& w = state_.walls;
    sort_phase(grid_, w, RegistryColumns(w.registry()), table, sorter_, permute_scratch_,
               permute_index_scratch_);
    return table;
}

StepHealth Simulation::sort_particles() {
    const PassTimer pass(timings_, "sort_particles");
    coupling_.particles_sorted();
    StepHealth h;
    h.escaped = sort_phase(grid_, state_.water, water_columns_, water_cells_, sorter_,
                           permute_scratch_, permute_index_scratch_) +
                sort_phase(grid_, state_.soil, soil_columns_, soil_cells_, sorter_,
                           permute_scratch_, permute_index_scratch_);
    if (soil_.has_platen())
        h.escaped += sort_phase(grid_, state_.platen, platen_columns_, platen_cells_, sorter_,
                                permute_scratch_, permute_index_scratch_);
    if (h.escaped) h.first_escape = describe_first_escape();
    return h;
}

std::size_t Simulation::sort_soil_within_water_step() {
    const PassTimer pass(timings_, "sort_particles");
    std::size_t escaped = sort_phase(grid_, state_.soil, soil_columns_, soil_cells_, sorter_,
                                     permute_scratch_, permute_index_scratch_);
    bool reordered = !sorter_.identity();
    if (soil_.has_platen()) {
        escaped += sort_phase(grid_, state_.platen, platen_columns_, platen_cells_, sorter_,
                              permute_scratch_, permute_index_scratch_);
        reordered = reordered || !sorter_.identity();
    }
    // the coupling's pairs name soil particles by index: listed again only when an index
    // changed (the soil's neighbours are always found in the cells just sorted)
    if (reordered) coupling_.particles_sorted();
    return escaped;
}

std::string Simulation::describe_first_escape() const {
    // the failure path only: which particle, where, how fast, so the message says
    // whether it splashed over a wall, fell through the floor or was shot out
    std::string text;
    std::int64_t lowest = -1;
    const auto look = [&](const char* phase, const auto& p) {
        for (std::size_t i = 0; i < p.n; ++i) {
            if (grid_.contains(p.x[i], p.y[i]) || (lowest >= 0 && p.id[i] >= lowest)) continue;
            lowest = p.id[i];
            char b[256];
            std::snprintf(b, sizeof b,
                          "first: %s particle id %lld at (%.6g, %.6g) m moving (%.3g, %.3g) m/s; "
                          "the domain is x in [%.6g, %.6g), y in [%.6g, %.6g) m",
                          phase, static_cast<long long>(p.id[i]), p.x[i], p.y[i], p.vx[i], p.vy[i],
                          grid_.x0, grid_.xmax(), grid_.y0, grid_.ymax());
            text = b;
        }
    };
    look("water", state_.water);
    look("soil", state_.soil);
    if (soil_.has_platen()) look("platen", state_.platen);
    return text;
}

StepHealth Simulation::prepare() {
    StepHealth h = sort_particles();
    // A fresh coupled case: the water's volume fraction and partial density come from
    // the soil around it, which needs the cell sort.
    if (params_.coupled() && !state_.integrator.rates_valid && state_.integrator.step == 0) {
        coupling_.reinitialise_volume_fraction(water_.for_coupling(), soil_.for_coupling());
        water_.start_hydrostatic_mixture();
    }
    predict(0.0);
    evaluate_rates();
    state_.integrator.rates_valid = true;
    if (h.escaped) return h;
    return health();
}

StepHealth Simulation::resume() {
    // The arrays were saved in the order of their last sort, which only the drift
    // changes; the stable sort therefore leaves them as they are.
    StepHealth h = sort_particles();
    water_.resumed();
    // A checkpoint from before the soil carried its pore-pressure gradient reads it as
    // NaN; it was single-rate, whose rates compute the gradient before reading it (and
    // a dry soil's is zero)
    auto& s = state_.soil;
    if (s.n > 0 && std::isnan(s.gpx.front()))
        for (RealColumn* c : {&s.gpx, &s.gpy})
            std::fill(c->begin(), c->end(), 0.0);
    if (h.escaped) return h;
    return health();
}

void Simulation::evaluate_rates() {
    water_and_coupling_rates();
    // the rates are evaluated at t_{n+1}
    if (state_.soil.n > 0) soil_rates(state_.integrator.step + 1);
}

void Simulation::water_and_coupling_rates() {
    const WaterForCoupling water = water_.for_coupling();
    const SoilForCoupling soil = soil_.for_coupling();
    if (state_.water.n > 0) {
        {
            PartTimer t(timings_, StepPart::Water);
            water_.rates();
        }
        PartTimer t(timings_, StepPart::Coupling);
        if (coupled()) coupling_.volume_fraction_rate(water, soil);
    }
    if (state_.soil.n > 0 && coupled()) {
        // reads only the water and the soil's positions: no soil pass before it
        // changes what it reads, or reads what it writes
        PartTimer t(timings_, StepPart::Coupling);
        coupling_.pore_pressure_gradient(water, soil);
    }
}

void Simulation::soil_rates(std::int64_t soil_step_end) {
    PartTimer t(timings_, StepPart::Soil);
    const auto& s = state_.soil;
    soil_.rates({{s.gpx, s.gpy}, static_cast<double>(soil_step_end) * params_.numerics.dt});
}

void Simulation::smooth_stress_on_schedule(std::int64_t soil_step_end) {
    // stress regularisation on a fixed schedule of soil steps (a function of the step
    // count only, so a restart reproduces it)
    const int every = params_.soil.stress_smoothing_every;
    if (state_.soil.n > 0 && every > 0 && soil_step_end % every == 0) {
        PartTimer t(timings_, StepPart::Soil);
        soil_.smooth_stress();
    }
}

StepHealth Simulation::health() const {
    // every state field of every moving phase, through the registry: a field a phase
    // adds is checked without code here. A vectorised count over all of them in one
    // parallel region (|x| <= max is false for NaN and infinity; an integer sum, the
    // same on any thread count); only when something is bad, the first bad particle and
    // field are looked for.
    StepHealth h;
    // the moving phases (the walls are fixed geometry)
    const std::pair<const RegistryColumns*, long> moving[] = {
        {&water_columns_, static_cast<long>(state_.water.n)},
        {&soil_columns_, static_cast<long>(state_.soil.n)},
        {&platen_columns_, static_cast<long>(state_.platen.n)}};
    std::size_t bad = 0;
#pragma omp parallel reduction(+ : bad)
    for (const auto& [columns, n] : moving)
        for (const RealColumn* c : columns->state) {
            const double* x = c->data();
#pragma omp for schedule(static) nowait
            for (long i = 0; i < n; ++i)
                bad += std::fabs(x[i]) <= std::numeric_limits<double>::max() ? 0 : 1;
        }
    if (bad == 0) return h;
    for (const auto& ph : const_cast<SimulationState&>(state_).phases()) {
        if (ph.name == "walls") continue;
        const long n = static_cast<long>(ph.count);
        // a particle counts once however many of its values are bad
        std::size_t particles = 0;
        for (long i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            std::string field;
            for (const auto& f : ph.registry.real) {
                if (f.role != FieldRole::State) continue;
                for (const auto* c : f.columns)
                    if (!std::isfinite((*c)[k]) && field.empty()) field = f.name;
            }
            if (field.empty()) continue;
            if (h.non_finite == 0 && particles == 0) {
                h.first_bad_id = (*ph.registry.index.front().column)[k];
                h.first_bad_field = ph.name + " " + field;
            }
            ++particles;
        }
        h.non_finite += particles;
    }
    return h;
}

void Simulation::predict(double half_dt) {
    const PassTimer pass(timings_, "predict");
#pragma omp parallel
    {
        water_.predict(half_dt);
        soil_.predict(half_dt);
    }
}

void Simulation::drag_step(double tau, Coupling::DragPlacement placement) {
    coupling_.drag_step(tau, placement, water_.for_coupling(), soil_.for_coupling());
}

StepHealth Simulation::step() {
    water_.reserve_threads(omp_get_max_threads());
    soil_.reserve_threads(omp_get_max_threads());
    coupling_.reserve_threads(omp_get_max_threads());
    auto& it = state_.integrator;
    const StepHealth escaped =
        params_.numerics.substeps > 1 ? multi_rate_step() : single_rate_step();
    it.time = static_cast<double>(it.step + 1) * params_.numerics.water_dt();
    ++it.step;
    PartTimer t(timings_, StepPart::Update);
    StepHealth h;
    {
        const PassTimer pass(timings_, "health"); // health() is const
        h = health();
    }
    h.escaped = escaped.escaped;
    h.first_escape = escaped.first_escape;
    return h;
}

void Simulation::kick_and_drift(double dt) {
    // Kick (half) and drift of both phases: v, rho (and stress) hold their half-step
    // values until the closing kick
    PartTimer t(timings_, StepPart::Update);
    const PassTimer pass(timings_, "kick_and_drift");
    // one parallel region for the streaming loops (each region is a barrier, and on
    // these VMs a barrier waits for the slower vCPU)
#pragma omp parallel
    {
        water_.kick(0.5 * dt);
        water_.drift(dt);
        soil_.kick(0.5 * dt);
        soil_.drift(dt);
    }
}

void Simulation::closing_kick(double dt) {
    PartTimer t(timings_, StepPart::Update);
    const PassTimer pass(timings_, "closing_kick");
#pragma omp parallel
    {
        water_.kick(0.5 * dt);
        soil_.kick(0.5 * dt);
    }
}

StepHealth Simulation::single_rate_step() {
    auto& it = state_.integrator;
    const double dt = params_.numerics.dt;
    const bool coupled = this->coupled();
    // The drag is split off (Strang): half a step of implicit drag on either side of
    // the kick-drift-kick, so that it is stable for any conductivity (docs/coupling.md).
    if (coupled) {
        PartTimer t(timings_, StepPart::Coupling);
        drag_step(0.5 * dt, Coupling::DragPlacement::BeforeKick);
    }
    kick_and_drift(dt);
    StepHealth escaped;
    {
        PartTimer t(timings_, StepPart::Sort);
        escaped = sort_particles();
    }
    {
        // Rates are evaluated at x_{n+1} with velocity, density and stress predicted to n+1.
        PartTimer t(timings_, StepPart::Update);
        predict(0.5 * dt);
    }
    if (coupled) {
        // The predicted velocities must carry the drag too: without it the continuity
        // and the soil's strain rate see the kick's slip a dt / 2 between the phases,
        // a drainage the positions never make (docs/coupling.md). The stiffness is
        // computed again at the end of the step, from the state a restart also has.
        PartTimer t(timings_, StepPart::Coupling);
        drag_step(0.5 * dt, Coupling::DragPlacement::OnPrediction);
    }
    evaluate_rates();
    closing_kick(dt); // with the new rates
    smooth_stress_on_schedule(it.step + 1);
    const int reinit = params_.coupling.volume_fraction_reinit_every;
    {
        PartTimer t(timings_, StepPart::Coupling);
        if (coupled && reinit > 0 && (it.step + 1) % reinit == 0)
            coupling_.reinitialise_volume_fraction(water_.for_coupling(), soil_.for_coupling());
        if (coupled) {
            // the stiffness it leaves holds for the next step's first drag: positions, phi
            // and rho stay until the next drift
            drag_step(0.5 * dt, Coupling::DragPlacement::AfterKick);
        }
    }
    return escaped;
}

StepHealth Simulation::multi_rate_step() {
    // N steps of dt of the soil and its platen inside one water step of N dt. The water
    // is kicked alongside the soil at every soil step with its acceleration held from the
    // last rates (a^n), so that the implicit drag balances the water's forces at the
    // soil's rate; its rates are evaluated once, at the end, where the half of the step's
    // a^n impulse that a kick-drift-kick of N dt would have taken from a^{n+1} is
    // exchanged for it: positions and velocities are then those of a water
    // kick-drift-kick of N dt (docs/coupling.md, "Multi-rate stepping").
    auto& it = state_.integrator;
    const int substeps = params_.numerics.substeps;
    const double water_dt = params_.numerics.water_dt();
    std::size_t escaped_inside = 0;
    for (int k = 0; k < substeps; ++k)
        escaped_inside = std::max(escaped_inside, soil_step(it.step * substeps + k + 1));
    StepHealth escaped;
    {
        PartTimer t(timings_, StepPart::Sort);
        escaped = sort_particles();
        if (escaped_inside > escaped.escaped) {
            escaped.escaped = escaped_inside;
            escaped.first_escape = describe_first_escape();
        }
    }
    {
        // the state is the prediction to n+1 (v^n + N dt a^n with the drag): the rates'
        // inputs; then back to the half step, whose closing kick takes the new rates
        PartTimer t(timings_, StepPart::Update);
        const PassTimer pass(timings_, "predict");
#pragma omp parallel
        {
            water_.predict(0.0);
            soil_.predict(0.0);
            water_.kick(-0.5 * water_dt);
        }
    }
    water_and_coupling_rates();
    {
        PartTimer t(timings_, StepPart::Update);
        const PassTimer pass(timings_, "closing_kick");
#pragma omp parallel
        water_.kick(0.5 * water_dt);
    }
    // phi is re-initialised on the soil's clock, as often per simulated second as
    // single-rate: at the end of each water step in which the soil's step count passed a
    // multiple of the schedule (between two, the held rate's drift builds up N times
    // longer, and its correction is a pressure jump K_w dphi / phi_f)
    const std::int64_t reinit = params_.coupling.volume_fraction_reinit_every;
    const std::int64_t soil_steps = (it.step + 1) * substeps;
    if (coupled() && reinit > 0 && soil_steps / reinit > (soil_steps - substeps) / reinit) {
        PartTimer t(timings_, StepPart::Coupling);
        coupling_.reinitialise_volume_fraction(water_.for_coupling(), soil_.for_coupling());
    }
    return escaped;
}

std::size_t Simulation::soil_step(std::int64_t soil_step_end) {
    // one soil step of dt inside a water step: drag, kick, drift (the water's too), sort
    // (the soil's), predict, drag on the prediction, rates, kick, drag (SoilPhase;
    // docs/coupling.md)
    const double dt = params_.numerics.dt;
    const bool coupled = this->coupled();
    const auto drag = [&](Coupling::DragPlacement placement) {
        if (!coupled) return;
        PartTimer t(timings_, StepPart::Coupling);
        coupling_.drag_step(0.5 * dt, placement, water_.for_coupling(), soil_.for_coupling(), true);
    };
    drag(Coupling::DragPlacement::BeforeKick);
    kick_and_drift(dt);
    std::size_t escaped;
    {
        PartTimer t(timings_, StepPart::Sort);
        escaped = sort_soil_within_water_step();
    }
    {
        PartTimer t(timings_, StepPart::Update);
        const PassTimer pass(timings_, "predict");
#pragma omp parallel
        {
            soil_.predict(0.5 * dt);
            if (coupled) water_.predict(0.5 * dt);
        }
    }
    drag(Coupling::DragPlacement::OnPrediction);
    soil_rates(soil_step_end);
    closing_kick(dt);
    smooth_stress_on_schedule(soil_step_end);
    drag(Coupling::DragPlacement::AfterKick);
    return escaped;
}

} // namespace mixsph
