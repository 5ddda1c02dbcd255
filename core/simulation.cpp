// Simulation: the step and its order (FORMULATION.md §7), the cell sort, the start and
// the resume, the health check. The passes of each phase live beside it:
// simulation_water.cpp, simulation_soil.cpp, simulation_coupling.cpp, simulation_platen.cpp.
#include "core/simulation.hpp"

#include "core/case_builder.hpp"
#include "core/region_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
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
      eos_(params.water.density, params.water.sound_speed, params.water.gamma),
      gravity_(params.numerics.gravity), reference_surface_(reference_water_surface(params)) {
    auto& rc = rate_constants_;
    rc.kernel = kernel_;
    rc.h = kernel_.h;
    rc.eta2 = 0.01 * kernel_.h * kernel_.h;
    rc.artificial_viscosity_alpha = params.water.artificial_viscosity_alpha;
    rc.artificial_viscosity_beta = params.water.artificial_viscosity_beta;
    rc.sound_speed = params.water.sound_speed;
    rc.delta_coeff = 2.0 * params.water.delta * kernel_.h * params.water.sound_speed;
    rc.repulsion_D = params.walls.repulsion_strength;
    rc.repulsion_r0 = params.repulsion_radius();
    rc.viscosity = params.water.viscosity;
    const SoilParams& sp = params.soil;
    soil_model_ =
        DruckerPrager::from_material(sp.youngs_modulus, sp.poisson_ratio, sp.friction_angle_deg,
                                     sp.cohesion, sp.flow_rule, sp.dilatancy_angle_deg);
    soil_constants_ = {{kernel_, kernel_.h, 0.01 * kernel_.h * kernel_.h,
                        sp.artificial_viscosity_alpha, sp.artificial_viscosity_beta, sp.sound_speed,
                        rc.repulsion_D, rc.repulsion_r0}};
    soil_delta_coeff_ = 2.0 * sp.delta * kernel_.h * sp.sound_speed;
    // mu_hg = zeta rho~_s phi_s0 c_s h: a viscosity of the artificial viscosity's scale
    soil_constants_.hourglass_mu =
        2.0 * sp.hourglass_viscosity * sp.density * sp.volume_fraction * sp.sound_speed * kernel_.h;
    soil_constants_f_ = soil_constants_.as<float>();

    // Walls never move: sort them once. Their order is part of the built geometry.
    auto& w = state_.walls;
    sort_phase(grid_, w, RegistryColumns(w.registry()), wall_cells_, sorter_, permute_scratch_,
               permute_index_scratch_);
    water_columns_ = RegistryColumns(state_.water.registry());
    soil_columns_ = RegistryColumns(state_.soil.registry());
    platen_columns_ = RegistryColumns(state_.platen.registry());
    wall_free_cell_.resize(static_cast<std::size_t>(grid_.num_cells()));
    for (int cy = 0; cy < grid_.ny; ++cy)
        for (int cx = 0; cx < grid_.nx; ++cx) // the row ranges depend only on the cell
            wall_free_cell_[static_cast<std::size_t>(cy * grid_.nx + cx)] =
                !wall_cells_
                     .rows_around(grid_, grid_.x0 + (cx + 0.5) * grid_.cell,
                                  grid_.y0 + (cy + 0.5) * grid_.cell)
                     .any();
    wsc_.resize(state_.water.n);
    wlsc_.resize(w.n);
    ssc_.resize(state_.soil.n);
    wssc_.resize(w.n);
    psc_.resize(state_.platen.n);
    platen_fy_.assign(state_.soil.n + kLanes, 0.0);
    // a wall particle's volume is fixed (Adami et al. 2012), for both phases' views of
    // it; set here, not by the wall passes, because the drag that opens a step reads it
    // before any pass of the step has run
    for (auto* vol : {&wlsc_.vol, &wssc_.vol})
        std::fill(vol->begin(), vol->begin() + static_cast<long>(w.n),
                  params.wall_particle_volume());
    for (std::size_t k = 0; k < w.n; ++k) { // the fixed part of the walls' float mirrors
        wlsc_.xf[k] = static_cast<float>(w.x[k]);
        wlsc_.yf[k] = static_cast<float>(w.y[k]);
        wlsc_.volf[k] = static_cast<float>(wlsc_.vol[k]);
    }
    water_drag_.resize(state_.water.n);
    soil_drag_.resize(state_.soil.n);
    const CouplingParams& cp = params.coupling;
    conductivity_.kozeny_carman = cp.conductivity_model == ConductivityModel::KozenyCarman;
    conductivity_.k = cp.conductivity;
    conductivity_.kc_factor = cp.grain_diameter * cp.grain_diameter * params.water.density *
                              gravity_ / (150.0 * params.water.viscosity);
}

double Simulation::hydrostatic_pressure(double y) const {
    return eos_.rho0 * gravity_ * (reference_surface_ - y);
}

double Simulation::hydrostatic_density(double y) const {
    return tait_density_fast(eos_, hydrostatic_pressure(y));
}

StepHealth Simulation::sort_particles() {
    const PassTimer pass(timings_, "sort_particles");
    soil_water_pairs_current_ = false; // the pairs hold indices, which the sort permutes
    StepHealth h;
    h.escaped = sort_phase(grid_, state_.water, water_columns_, water_cells_, sorter_,
                           permute_scratch_, permute_index_scratch_) +
                sort_phase(grid_, state_.soil, soil_columns_, soil_cells_, sorter_,
                           permute_scratch_, permute_index_scratch_);
    if (has_platen())
        h.escaped += sort_phase(grid_, state_.platen, platen_columns_, platen_cells_, sorter_,
                                permute_scratch_, permute_index_scratch_);
    if (h.escaped) h.first_escape = describe_first_escape();
    return h;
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
    if (has_platen()) look("platen", state_.platen);
    return text;
}

StepHealth Simulation::prepare() {
    drag_stiffness_current_ = false;
    StepHealth h = sort_particles();
    // A fresh coupled case: the water's volume fraction and partial density come from
    // the soil around it (P-19), which needs the cell sort.
    if (params_.coupled() && !state_.integrator.rates_valid && state_.integrator.step == 0)
        initial_mixture();
    predict(0.0);
    evaluate_rates();
    state_.integrator.rates_valid = true;
    if (h.escaped) return h;
    return health();
}

StepHealth Simulation::resume() {
    // The arrays were saved in the order of their last sort, which only the drift
    // changes; the stable sort therefore leaves them as they are.
    drag_stiffness_current_ = false;
    StepHealth h = sort_particles();
    // A checkpoint written before a lagged field (the viscous stress, the gradient form's
    // gradients) was carried reads it as NaN: the next rates evaluation derives it from
    // the state instead.
    auto& wp = state_.water;
    const auto carried = [&](std::initializer_list<RealColumn*> columns) {
        if (wp.n == 0 || !std::isnan((*columns.begin())->front())) return true;
        for (auto* c : columns)
            std::fill(c->begin(), c->end(), 0.0);
        return false;
    };
    viscous_stress_valid_ = carried({&wp.txx, &wp.txy, &wp.tyy});
    delta_gradient_valid_ = carried({&wp.Gx, &wp.Gy});
    if (h.escaped) return h;
    return health();
}

void Simulation::evaluate_rates() {
    const bool coupled = state_.water.n > 0 && state_.soil.n > 0;
    if (state_.water.n > 0) {
        {
            PartTimer t(timings_, StepPart::Water);
            water_equation_of_state();
            // the gradient form's gradients: from the previous rates pass, or (the first
            // step, an older checkpoint) from a pass of their own
            if (params_.water.delta_correction == DeltaCorrection::Gradient) {
                if (delta_gradient_valid_)
                    delta_gradient_mirrors();
                else
                    delta_gradient();
            }
            wall_extrapolation();
            // the Morris form sums its viscous term in the rates pass itself; lagged, the
            // water's stress is the one the previous rates pass computed
            if (params_.water.viscous_form == ViscousForm::VelocityGradient)
                viscous_stresses(!lagged_viscous_stress() || !viscous_stress_valid_);
            water_rates();
        }
        PartTimer t(timings_, StepPart::Coupling);
        if (coupled) volume_fraction_rate();
    }
    if (state_.soil.n > 0) {
        {
            PartTimer t(timings_, StepPart::Soil);
            if (soil_pairs_single()) soil_mirrors();
            soil_wall_extrapolation();
            if (has_platen()) platen_sources();
            soil_velocity_gradient();
            soil_stress_rates();
        }
        if (coupled) {
            PartTimer t(timings_, StepPart::Coupling);
            pore_pressure_gradient();
        }
        PartTimer t(timings_, StepPart::Soil);
        soil_rates();
        if (has_platen()) platen_acceleration();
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

namespace {
/// x += dt v for every particle of a phase (velocities already at the half step); in a
/// periodic grid x is brought back into [0, period). An orphaned loop: inside the
/// caller's parallel region, without a barrier, so that it meets each particle on the
/// thread that kicked it (the same split of the same count).
template <class Phase> void drift(Phase& p, double dt, double period, const ThreadSplit& split) {
    const ThreadSplit::Range part = split.range(static_cast<long>(p.n));
    double *x = p.x.data(), *y = p.y.data();
    const double *vx = p.vx.data(), *vy = p.vy.data();
    if (period > 0) {
#pragma omp simd
        for (long i = part.first; i < part.last; ++i) {
            double xi = x[i] + dt * vx[i];
            xi = xi < 0 ? xi + period : xi;
            x[i] = xi >= period ? xi - period : xi; // also catches x + period rounding up to it
            y[i] += dt * vy[i];
        }
        return;
    }
#pragma omp simd
    for (long i = part.first; i < part.last; ++i) {
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
    }
}
} // namespace

void Simulation::predict(double half_dt) {
    const PassTimer pass(timings_, "predict");
#pragma omp parallel
    {
        water_predict(half_dt);
        soil_predict(half_dt);
    }
    platen_predict(half_dt); // serial: a few particles
}

StepHealth Simulation::step() {
    for (ThreadSplit* split : {&water_split_, &soil_split_, &pair_split_, &contact_split_})
        split->reserve(omp_get_max_threads());
    auto& it = state_.integrator;
    const double dt = params_.numerics.dt;
    const bool coupled = state_.water.n > 0 && state_.soil.n > 0;
    // The drag is split off (Strang): half a step of implicit drag on either side of
    // the kick-drift-kick, so that it is stable for any conductivity (docs/coupling.md).
    if (coupled) {
        PartTimer t(timings_, StepPart::Coupling);
        drag_step(0.5 * dt, DragPlacement::BeforeKick);
    }
    drag_stiffness_current_ = false; // the drift moves the particles
    // Kick (half) and drift. v, rho (and stress) hold their half-step values until the
    // closing kick.
    {
        PartTimer t(timings_, StepPart::Update);
        const PassTimer pass(timings_, "kick_and_drift");
        // one parallel region for the streaming loops (each region is a barrier, and on
        // these VMs a barrier waits for the slower vCPU)
#pragma omp parallel
        {
            water_kick(0.5 * dt);
            drift(state_.water, dt, grid_.period_x, water_split_);
            soil_kick(0.5 * dt);
            drift(state_.soil, dt, grid_.period_x, soil_split_);
        }
        // serial (an orphaned loop outside a region): a platen is a few particles
        platen_kick(0.5 * dt);
        drift(state_.platen, dt, grid_.period_x, water_split_);
    }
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
        drag_step(0.5 * dt, DragPlacement::OnPrediction);
        drag_stiffness_current_ = false;
    }
    evaluate_rates();
    {
        // Closing kick with the new rates.
        PartTimer t(timings_, StepPart::Update);
        const PassTimer pass(timings_, "closing_kick");
#pragma omp parallel
        {
            water_kick(0.5 * dt);
            soil_kick(0.5 * dt);
        }
        platen_kick(0.5 * dt);
    }
    // stress regularisation on a fixed step schedule (a function of the step count only,
    // so a restart reproduces it)
    const int every = params_.soil.stress_smoothing_every;
    if (state_.soil.n > 0 && every > 0 && (it.step + 1) % every == 0) {
        PartTimer t(timings_, StepPart::Soil);
        soil_smooth_stress();
    }
    const int reinit = params_.coupling.volume_fraction_reinit_every;
    {
        PartTimer t(timings_, StepPart::Coupling);
        if (coupled && reinit > 0 && (it.step + 1) % reinit == 0) reinitialise_volume_fraction();
        if (coupled) {
            drag_step(0.5 * dt, DragPlacement::AfterKick);
            drag_stiffness_current_ = true; // positions, phi and rho stay until the next drift
        }
    }
    it.time = static_cast<double>(it.step + 1) * dt;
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

} // namespace mixsph
