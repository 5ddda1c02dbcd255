#include "io/case_config.hpp"

#include "core/case_builder.hpp"
#include "core/sph/cell_grid.hpp"
#include "core/stability.hpp"
#include "io/config_schema.hpp"
#include "io/config_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace mixsph::io {

namespace {
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
/// For a value whose fractional part is the point (a count that should be whole).
std::string precise(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.8g", v);
    return b;
}
/// The smallest limit rounded down to 3 significant digits: a dt a person can read and
/// type, inside every limit.
double largest_round_step(const std::vector<TimeStepLimit>& limits) {
    double limit = limits.front().limit;
    for (const auto& l : limits)
        limit = std::min(limit, l.limit);
    const double unit = std::pow(10.0, std::floor(std::log10(limit)) - 2);
    for (double digits = std::floor(limit / unit);; digits -= 1) {
        char b[32];
        std::snprintf(b, sizeof b, "%.3g", digits * unit);
        const double dt = std::strtod(b, nullptr);
        if (dt <= limit) return dt;
    }
}

/// Records the errors of the checks that involve several keys. A check involving a key
/// whose own value was invalid is skipped: its fallback value would only make a second,
/// confusing message. `other` is the second key a check involves: when `key` was left
/// at its default, the message points at the line that set `other`, which is what the
/// user wrote.
class CrossKeyErrors {
  public:
    CrossKeyErrors(const Config& config, std::vector<ConfigError>& errors)
        : config_(config), errors_(errors) {}
    void fail(const std::string& key, const std::string& message,
              const std::string& other = "") const {
        const Config& c = config_;
        if (!c.is_valid(key) || (!other.empty() && !c.is_valid(other))) return;
        const bool use_other =
            !other.empty() && c.values.at(key).is_default && !c.values.at(other).is_default;
        errors_.push_back({c.where(use_other ? other : key), key, message});
    }
    const Config& config() const { return config_; }

  private:
    const Config& config_;
    std::vector<ConfigError>& errors_;
};

void check_water_fits_the_tank(const SimulationParams& p, const CrossKeyErrors& e) {
    if (p.tank.water_depth > p.tank.height)
        e.fail("tank.water_depth",
               "water depth " + num(p.tank.water_depth) + " m exceeds tank.height " +
                   num(p.tank.height) + " m",
               "tank.height");
}

void check_dam_break_column(const SimulationParams& p, const CrossKeyErrors& e) {
    const double dx = p.resolution.dx;
    if (p.column.length >= p.tank.length)
        e.fail("column.length",
               "column (" + num(p.column.length) + " m) does not fit in the tank (tank.length " +
                   num(p.tank.length) + " m)",
               "tank.length");
    if (p.column.height > p.tank.height)
        e.fail("column.height",
               "column (" + num(p.column.height) + " m) is taller than the tank (tank.height " +
                   num(p.tank.height) + " m)",
               "tank.height");
    if (p.column.length < 4 * dx || p.column.height < 4 * dx)
        e.fail("resolution.dx",
               "dx = " + num(dx) + " m leaves fewer than 4 particles across the column");
}

void check_soil_body(const SimulationParams& p, const CrossKeyErrors& e) {
    const double dx = p.resolution.dx;
    if (p.column.base + p.column.height > p.tank.height)
        e.fail("column.height",
               "soil (top at " + num(p.column.base + p.column.height) +
                   " m) is taller than the tank (tank.height " + num(p.tank.height) + " m)",
               "tank.height");
    if (p.column.base > 0 && p.kind != CaseKind::SoilLayer)
        e.fail("column.base", "only a soil_layer can be raised off the floor");
    if (p.kind == CaseKind::ColumnCollapse && p.column.length >= p.tank.length)
        e.fail("column.length",
               "column (" + num(p.column.length) + " m) does not fit in the tank (tank.length " +
                   num(p.tank.length) + " m)",
               "tank.length");
    if (p.column.height < 4 * dx ||
        (p.kind == CaseKind::ColumnCollapse && p.column.length < 4 * dx))
        e.fail("resolution.dx",
               "dx = " + num(dx) + " m leaves fewer than 4 particles across the soil");
    if (p.tank.water_depth > 0 && p.numerics.gravity == 0)
        e.fail("numerics.gravity",
               "the Darcy drag C = phi_f^2 rho~_f g / k is defined through gravity; a submerged "
               "case needs numerics.gravity > 0");
}

void check_flow_rule_and_dilatancy(const SoilParams& sp, const CrossKeyErrors& e) {
    const bool associated = sp.flow_rule == FlowRule::Associated;
    const bool critical_state = sp.dilatancy_model == DilatancyModel::CriticalState;
    if (critical_state && associated)
        e.fail("soil.dilatancy_model",
               "critical_state dilatancy sets psi of the non-associated flow rule; use "
               "soil.flow_rule: non_associated",
               "soil.flow_rule");
    if (!associated && !critical_state && sp.dilatancy_angle_deg > sp.friction_angle_deg)
        // the Mohr-Coulomb bound (Vermeer & de Borst 1984); in the paper's b = 3 sin psi
        // (Eqs. (13) to (16)) the associated rule's own b = alpha_theta is lower still
        // (2.61 deg at 25), and the paper's Fig. 2 goes past that to 5 deg, so only this
        // bound is enforced
        e.fail("soil.dilatancy_angle_deg",
               "psi = " + num(sp.dilatancy_angle_deg) +
                   " deg exceeds the friction angle theta = " + num(sp.friction_angle_deg) +
                   " deg; a soil's dilatancy angle is at most its friction angle",
               "soil.friction_angle_deg");
    if (associated && sp.dilatancy_angle_deg != 0 &&
        !e.config().values.at("soil.dilatancy_angle_deg").is_default)
        e.fail("soil.dilatancy_angle_deg",
               "the associated flow rule takes its dilatancy from the friction "
               "angle; remove this key or use flow_rule: non_associated");
}

/// A consolidation case is a soil_layer by another name, that says what it is for and
/// checks for it.
void check_consolidation(const SimulationParams& p, const CrossKeyErrors& e) {
    if (p.soil.surcharge <= 0)
        e.fail("soil.surcharge",
               "a consolidation case loads its soil layer: set soil.surcharge (Pa) > 0", "case");
    if (p.tank.water_depth <= p.column.base + p.column.height)
        e.fail("tank.water_depth",
               "a consolidation case drains its layer upwards: the water (" +
                   num(p.tank.water_depth) + " m) must stand above the soil's top (" +
                   num(p.column.base + p.column.height) + " m)",
               "case");
}

void check_platen(const SimulationParams& p, const CrossKeyErrors& e) {
    if (p.kind != CaseKind::SoilLayer)
        e.fail("soil.surcharge_mode",
               "a loading platen spans the tank; only a soil_layer can carry one", "case");
    if (p.soil.surcharge_rows != 1)
        e.fail("soil.surcharge_rows", "the platen carries the whole surcharge; surcharge_rows is "
                                      "for surcharge_mode: rows");
    const double top = p.column.base + p.column.height + p.platen_rows() * p.resolution.dx;
    if (top > p.tank.height)
        e.fail("soil.surcharge_mode",
               "the platen (" + std::to_string(p.platen_rows()) + " rows, top at " + num(top) +
                   " m) does not fit under tank.height " + num(p.tank.height) + " m",
               "tank.height");
}

void check_resolution_of_the_tank(const SimulationParams& p, const CrossKeyErrors& e) {
    const double dx = p.resolution.dx;
    if (p.kind == CaseKind::HydrostaticTank && p.tank.water_depth < 4 * dx)
        e.fail("tank.water_depth",
               "a hydrostatic tank needs water at least 4 dx deep (dx = " + num(dx) + " m)",
               "resolution.dx");
    if (p.tank.length < 4 * dx)
        e.fail("resolution.dx", "dx = " + num(dx) + " m is too coarse for the tank");
}

void check_periodic_tank(const SimulationParams& p, const CrossKeyErrors& e) {
    const double dx = p.resolution.dx;
    if (p.kind != CaseKind::SoilLayer && p.kind != CaseKind::HydrostaticTank)
        e.fail("tank.x_boundary",
               "a periodic tank has no side walls; only soil_layer and hydrostatic_tank, "
               "which fill the tank's length, can use it",
               "case");
    // the lattice must close across the edge at the same spacing dx
    const double columns = p.tank.length / dx;
    if (std::fabs(columns - std::round(columns)) > 1e-6 * columns)
        e.fail("tank.length",
               "a periodic tank must be a whole number of dx long (tank.length / dx = " +
                   precise(columns) + ")",
               "resolution.dx");
    const double min_cell = 2.0 * p.h() / kReach;
    if (p.tank.length < kRows * min_cell * (1 + 1e-12))
        e.fail("tank.length",
               "a periodic tank must be at least " + num(kRows * min_cell) + " m long (" +
                   std::to_string(kRows) + " cells of half the kernel support)",
               "resolution.dx");
}

void check_hydraulic_gradient(const SimulationParams& p, const CrossKeyErrors& e) {
    if (p.tank.hydraulic_gradient != 0 && p.tank.x_boundary != XBoundary::Periodic)
        e.fail("tank.hydraulic_gradient",
               "a hydraulic gradient drives flow only through a periodic tank; between walls it "
               "would only tilt the water; set tank.x_boundary: periodic",
               "tank.x_boundary");
}

/// The incline tilts gravity for the soil; the water's hydrostatic initial state, wall
/// pressure and volume-fraction coupling are written for a level tank, so a case with
/// water is refused rather than run half-tilted.
void check_incline(const SimulationParams& p, const CrossKeyErrors& e) {
    if (p.tank.incline_deg == 0) return;
    if (!has_soil(p.kind))
        e.fail("tank.incline_deg",
               "an incline tilts gravity for the soil; a " + e.config().text("case") +
                   " case has none",
               "case");
    else if (p.tank.water_depth > 0)
        e.fail("tank.incline_deg",
               "an incline tilts gravity for the soil only, and the water's hydrostatic state "
               "is for a level tank; an inclined case must be dry (tank.water_depth: 0)",
               "tank.water_depth");
}

void check_floor_friction(const SoilParams& sp, const CrossKeyErrors& e) {
    if (sp.floor_friction_angle_deg != SoilParams::kNoFloorFriction &&
        sp.floor == SoilFloor::Smooth)
        e.fail("soil.floor_friction_angle_deg",
               "a smooth floor has no friction; a Coulomb floor is soil.floor: rough with a "
               "friction angle",
               "soil.floor");
}

void check_single_precision_resolves_the_tank(const SimulationParams& p, const CrossKeyErrors& e) {
    // a float resolves a coordinate x to 2^-24 |x|; the single-precision pair passes are
    // argued (docs/performance.md, "Precision") for positions resolved to far below the
    // particles' own disorder: refuse a tank where it is coarser than 1e-3 dx (the
    // paper's tank: 1.4e-5 dx)
    const double dx = p.resolution.dx;
    const double extent = std::max(p.tank.length, p.tank.height) + 4.0 * p.h();
    const double resolution = std::ldexp(extent, -24);
    const std::pair<const char*, bool> single[] = {
        {"water.pair_precision", p.water.pair_precision == PairPrecision::Single},
        {"soil.pair_precision",
         has_soil(p.kind) && p.soil.pair_precision == PairPrecision::Single}};
    for (const auto& [key, is_single] : single)
        if (is_single && resolution > 1e-3 * dx)
            e.fail(key,
                   "single precision resolves positions in this tank to " + num(resolution) +
                       " m, more than 1e-3 dx (dx = " + num(dx) + " m); use double",
                   "resolution.dx");
}

/// Works out numerics.dt and numerics.substeps when they are `auto` (then the resolved
/// config holds the numbers) and checks the soil's step dt and the water's substeps dt
/// against their stability limits; adds the accuracy warnings. The limits are computed
/// from several keys: when one of them is already wrong, neither.
void resolve_and_check_time_step(CaseConfig& out, const CrossKeyErrors& e) {
    const Config& c = e.config();
    SimulationParams& p = out.sim;
    const char* limit_inputs[] = {
        "resolution.dx",       "resolution.h_over_dx", "numerics.cfl",  "numerics.gravity",
        "water.sound_speed",   "water.viscosity",      "water.density", "soil.sound_speed",
        "column.height",       "tank.water_depth",     "tank.height",   "tank.hydraulic_gradient",
        "soil.youngs_modulus", "soil.poisson_ratio",   "soil.density",  "soil.hourglass_viscosity"};
    const bool limits_known = std::all_of(std::begin(limit_inputs), std::end(limit_inputs),
                                          [&](const char* key) { return c.is_valid(key); });
    auto limits = limits_known ? time_step_limits(p) : std::vector<TimeStepLimit>{};
    const bool dt_auto = c.text("numerics.dt") == "auto";
    const bool substeps_auto = c.text("numerics.substeps") == "auto";
    int& substeps = p.numerics.substeps;
    if (substeps_auto) substeps = 1; // until the limits say more
    if (substeps > 1 && !p.coupled())
        e.fail("numerics.substeps",
               "sub-steps of the soil inside the water's step need both phases, and this case "
               "has " +
                   std::string(has_soil(p.kind) ? "no water" : "no soil") +
                   ": set numerics.dt instead");
    if (dt_auto && !limits.empty()) {
        // a given number of sub-steps: the water's limits bound substeps dt
        auto scaled = limits;
        for (auto& lim : scaled)
            if (!lim.soil) lim.limit /= std::max(substeps, 1);
        p.numerics.dt = largest_round_step(scaled);
        // config.yaml, the case id and a resume's comparison all see the number
        out.config.values["numerics.dt"].text = canonical_real(p.numerics.dt);
    }
    if (substeps_auto && !limits.empty()) {
        if (p.coupled()) substeps = largest_substeps(limits, p.numerics.dt);
        out.config.values["numerics.substeps"].text = std::to_string(substeps);
    }
    const double water_dt = p.numerics.water_dt();
    for (const auto& lim : limits) {
        const std::string why = " stability limit " + num(lim.limit) + " s (" + lim.why + ")";
        if (lim.soil || substeps == 1) {
            if (p.numerics.dt > lim.limit)
                e.fail("numerics.dt",
                       "dt = " + num(p.numerics.dt) + " s exceeds the " + lim.name + why);
        } else if (water_dt > lim.limit) {
            e.fail("numerics.substeps",
                   "the water's step substeps dt = " + std::to_string(substeps) + " x " +
                       num(p.numerics.dt) + " s = " + num(water_dt) + " s exceeds the " + lim.name +
                       why,
                   "numerics.dt");
        }
    }
    if (limits_known)
        for (const auto& w : accuracy_warnings(p))
            out.warnings.push_back({c.where(w.key), w.key, w.message});
}

void check_output_interval(CaseConfig& out, const CrossKeyErrors& e) {
    const Config& c = e.config();
    // a run that writes only its t = 0 frame is a day's computing with nothing to show
    if (c.is_valid("output.every") && c.is_valid("time.end") &&
        out.run.output_every > out.run.end_time)
        out.warnings.push_back(
            {c.where("output.every"), "output.every",
             "output interval " + num(out.run.output_every) +
                 " s is longer than the run (time.end = " + num(out.run.end_time) +
                 " s): only the frame at t = 0 will be written"});
    if (out.run.output_every < out.sim.numerics.water_dt())
        e.fail("output.every",
               "output interval " + num(out.run.output_every) + " s is shorter than " +
                   (out.sim.numerics.substeps > 1 ? "the water's step substeps dt" : "dt"),
               "numerics.dt");
}

/// The step count is an int64 and the time t = step dt a double: a run longer than 2^53
/// steps (9.0e15) cannot count its steps exactly, and one past 2^63 overflowed to a
/// negative count (a run that "finished" at step 0). Refused, naming time.end.
void check_step_count(const CaseConfig& out, const CrossKeyErrors& e) {
    const double dt = out.sim.numerics.water_dt(); // the step the run counts
    if (!(dt > 0)) return;
    const double steps = out.run.end_time / dt;
    if (steps <= kMaxSteps) return;
    char count[64], b[256];
    if (std::isinf(steps))
        std::snprintf(count, sizeof count, "more than 1e308");
    else
        std::snprintf(count, sizeof count, "%.3g", steps);
    std::snprintf(b, sizeof b,
                  "%.4g s is %s steps of dt = %.4g s; a run holds at most 2^53 = %.3g steps "
                  "(at this dt, time.end <= %.4g s)",
                  out.run.end_time, count, dt, kMaxSteps, kMaxSteps * dt);
    e.fail("time.end", b, "numerics.dt");
}

/// Particle indices, cell tables and sort orders are 32-bit: a case of more particles
/// than that cannot run, whatever the machine (resolution.dx = 1e-6 built 6.5e9 and
/// ended as std::bad_alloc).
void check_particle_count(const CaseConfig& out, const CrossKeyErrors& e) {
    const double n = estimated_particle_count(out.sim);
    const double most = 2147483647.0;
    if (!(n > most)) return;
    char b[320];
    std::snprintf(b, sizeof b,
                  "%.4g m makes about %.3g particles, more than the %.3g that mixsph indexes "
                  "(32-bit); they would need at least %.3g GB at %.0f bytes a particle "
                  "(docs/performance.md)",
                  out.sim.resolution.dx, n, most, n * kBytesPerParticle / 1e9, kBytesPerParticle);
    e.fail("resolution.dx", b);
}

} // namespace

CaseConfig to_case_config(const Config& c) {
    CaseConfig out{c, {}, {}, {}};
    for (const auto& row : config_table())
        row.read(c, out);
    const SimulationParams& p = out.sim;

    std::vector<ConfigError> errors = c.errors;
    const CrossKeyErrors e(c, errors);
    check_water_fits_the_tank(p, e);
    if (p.kind == CaseKind::DamBreak) check_dam_break_column(p, e);
    if (has_soil(p.kind)) {
        check_soil_body(p, e);
        check_flow_rule_and_dilatancy(p.soil, e);
        check_floor_friction(p.soil, e);
    }
    check_incline(p, e);
    if (c.text("case") == "consolidation") check_consolidation(p, e);
    if (p.soil.surcharge_mode == SurchargeMode::Platen) check_platen(p, e);
    check_resolution_of_the_tank(p, e);
    if (p.tank.x_boundary == XBoundary::Periodic) check_periodic_tank(p, e);
    check_hydraulic_gradient(p, e);
    check_single_precision_resolves_the_tank(p, e);
    resolve_and_check_time_step(out, e);
    check_step_count(out, e);
    check_particle_count(out, e);
    check_output_interval(out, e);
    if (!errors.empty()) {
        sort_errors(errors);
        throw ConfigErrors(std::move(errors));
    }
    out.config.errors.clear();
    return out;
}

ConfigDrift config_drift(const Config& stored, const Config& now) {
    ConfigDrift d;
    const auto kind = stored.values.find("case");
    const bool stored_has_soil =
        kind != stored.values.end() && has_soil(case_kind(kind->second.text));
    for (const auto& k : config_schema()) {
        const auto a = stored.values.find(k.key), b = now.values.find(k.key);
        std::string was = a == stored.values.end() ? "(absent)" : a->second.text, note;
        // a key the stored config predates: the run had the old behaviour (a soil or
        // coupling key's only where there was soil)
        const bool soil_only = k.key.rfind("soil.", 0) == 0 || k.key.rfind("coupling.", 0) == 0;
        const bool applies = stored_has_soil || !soil_only;
        if (a != stored.values.end() && a->second.is_default && !k.legacy_value.empty() &&
            applies) {
            was = k.legacy_value;
            note = " (the run directory predates this key; --set " + k.key + "=" + was +
                   " continues it as it was)";
        }
        const std::string is = b == now.values.end() ? "(absent)" : b->second.text;
        if (was == is) continue;
        (k.changeable_on_restart ? d.allowed : d.refused)
            .push_back(k.key + ": was " + was + ", now " + is + note);
    }
    return d;
}

CaseConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides) {
    return to_case_config(read_config(path, overrides));
}

} // namespace mixsph::io
