#include "io/case_config.hpp"

#include "core/cell_grid.hpp"
#include "core/stability.hpp"
#include "io/config_schema.hpp"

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

/// The geometry builder a `case` names; consolidation is a soil_layer with checks of
/// its own (below).
CaseKind case_kind(const std::string& name) {
    return name == "hydrostatic_tank"                        ? CaseKind::HydrostaticTank
           : name == "column_collapse"                       ? CaseKind::ColumnCollapse
           : name == "soil_layer" || name == "consolidation" ? CaseKind::SoilLayer
                                                             : CaseKind::DamBreak;
}

} // namespace

CaseConfig to_case_config(const Config& c) {
    CaseConfig out{c, {}, {}, {}};
    SimulationParams& p = out.sim;
    const std::string& kind = c.text("case");
    p.kind = case_kind(kind);
    SoilParams& sp = p.soil;
    sp.density = c.real("soil.density");
    sp.youngs_modulus = c.real("soil.youngs_modulus");
    sp.poisson_ratio = c.real("soil.poisson_ratio");
    sp.friction_angle_deg = c.real("soil.friction_angle_deg");
    sp.dilatancy_angle_deg = c.real("soil.dilatancy_angle_deg");
    sp.cohesion = c.real("soil.cohesion");
    sp.flow_rule =
        (c.text("soil.flow_rule") == "associated") ? FlowRule::Associated : FlowRule::NonAssociated;
    sp.volume_fraction = c.real("soil.volume_fraction");
    sp.sound_speed = c.real("soil.sound_speed");
    sp.artificial_viscosity_alpha = c.real("soil.artificial_viscosity_alpha");
    sp.artificial_viscosity_beta = c.real("soil.artificial_viscosity_beta");
    sp.delta = c.real("soil.delta");
    sp.k0 = c.real("soil.k0");
    sp.stress_smoothing_every = static_cast<int>(c.integer("soil.stress_smoothing_every"));
    sp.stress_smoothing = c.text("soil.stress_smoothing") == "shepard" ? SmoothingForm::Shepard
                                                                       : SmoothingForm::Linear;
    sp.surcharge = c.real("soil.surcharge");
    sp.surcharge_ramp = c.real("soil.surcharge_ramp");
    sp.surcharge_rows = static_cast<int>(c.integer("soil.surcharge_rows"));
    sp.surcharge_mode =
        c.text("soil.surcharge_mode") == "platen" ? SurchargeMode::Platen : SurchargeMode::Rows;
    sp.initial_stress = (c.text("soil.initial_stress") == "geostatic") ? InitialStress::Geostatic
                                                                       : InitialStress::Zero;
    sp.dilatancy_model = (c.text("soil.dilatancy_model") == "critical_state")
                             ? DilatancyModel::CriticalState
                             : DilatancyModel::Constant;
    sp.critical_state_k3 = c.real("soil.critical_state_k3");
    sp.critical_state_phi_eq = c.real("soil.critical_state_phi_eq");
    sp.hourglass_viscosity = c.real("soil.hourglass_viscosity");
    CouplingParams& cp = p.coupling;
    cp.volume_fraction_reinit_every =
        static_cast<int>(c.integer("coupling.volume_fraction_reinit_every"));
    cp.volume_fraction_form = c.text("coupling.volume_fraction_form") == "normalised"
                                  ? VolumeFractionForm::Normalised
                                  : VolumeFractionForm::Summation;
    cp.volume_fraction_min = c.real("coupling.volume_fraction_min");
    cp.conductivity_model = c.text("coupling.conductivity_model") == "kozeny_carman"
                                ? ConductivityModel::KozenyCarman
                                : ConductivityModel::Constant;
    cp.conductivity = c.real("coupling.conductivity");
    cp.grain_diameter = c.real("coupling.grain_diameter");
    cp.pair_precision = c.text("coupling.pair_precision") == "double" ? PairPrecision::Double
                                                                      : PairPrecision::Single;
    sp.floor = c.text("soil.floor") == "rough" ? SoilFloor::Rough : SoilFloor::Smooth;
    sp.side_walls = c.text("soil.side_walls") == "no_slip" ? WallSlip::NoSlip : WallSlip::FreeSlip;
    sp.pair_precision =
        c.text("soil.pair_precision") == "double" ? PairPrecision::Double : PairPrecision::Single;
    p.tank = {c.real("tank.length"), c.real("tank.height"), c.real("tank.water_depth"),
              c.text("tank.x_boundary") == "periodic" ? XBoundary::Periodic : XBoundary::Walls,
              c.real("tank.hydraulic_gradient")};
    p.column = {c.real("column.length"), c.real("column.height"), c.real("column.base")};
    p.resolution = {c.real("resolution.dx"), c.real("resolution.h_over_dx"),
                    static_cast<int>(c.integer("resolution.wall_layers"))};
    p.water = {c.real("water.density"),
               c.real("water.viscosity"),
               c.real("water.sound_speed"),
               c.real("water.gamma"),
               c.real("water.artificial_viscosity_alpha"),
               c.real("water.artificial_viscosity_beta"),
               c.real("water.delta"),
               c.text("water.viscous_form") == "morris" ? ViscousForm::Morris
                                                        : ViscousForm::VelocityGradient,
               c.text("water.viscous_stress_time") == "current" ? ViscousStressTime::Current
                                                                : ViscousStressTime::Lagged,
               c.text("water.pair_precision") == "double" ? PairPrecision::Double
                                                          : PairPrecision::Single,
               c.text("water.delta_correction") == "gradient" ? DeltaCorrection::Gradient
                                                              : DeltaCorrection::Hydrostatic};
    p.walls = {c.real("walls.repulsion_strength"), c.real("walls.repulsion_radius"),
               c.text("walls.water_slip") == "free_slip" ? WallSlip::FreeSlip : WallSlip::NoSlip};
    const bool dt_auto = c.text("numerics.dt") == "auto"; // resolved below, from the limits
    p.numerics = {dt_auto ? 0.0 : c.real("numerics.dt"), c.real("numerics.cfl"),
                  c.real("numerics.gravity")};
    out.run.name = c.text("name");
    out.run.end_time = c.real("time.end");
    out.run.output_every = c.real("output.every");
    out.run.progress_every = c.real("output.progress_every");
    out.run.checkpoint_every = c.real("checkpoint.every");
    out.run.checkpoint_every_steps = c.integer("checkpoint.every_steps");
    out.run.checkpoint_every_wall_minutes = c.real("checkpoint.every_wall_minutes");
    out.run.checkpoint_keep = static_cast<int>(c.integer("checkpoint.keep"));
    out.run.max_wall_seconds = c.real("limits.max_wall_seconds");

    std::vector<ConfigError> errors = c.errors;
    // `other` is the second key a check involves: when `key` was left at its default,
    // the message points at the line that set `other`, which is what the user wrote.
    auto fail = [&](const std::string& key, const std::string& msg, const std::string& other = "") {
        if (!c.is_valid(key) || (!other.empty() && !c.is_valid(other))) return;
        const bool use_other =
            !other.empty() && c.values.at(key).is_default && !c.values.at(other).is_default;
        errors.push_back({c.where(use_other ? other : key), key, msg});
    };
    const double dx = p.resolution.dx;
    if (p.tank.water_depth > p.tank.height)
        fail("tank.water_depth",
             "water depth " + num(p.tank.water_depth) + " m exceeds tank.height " +
                 num(p.tank.height) + " m",
             "tank.height");
    if (p.kind == CaseKind::DamBreak) {
        if (p.column.length >= p.tank.length)
            fail("column.length",
                 "column (" + num(p.column.length) + " m) does not fit in the tank (tank.length " +
                     num(p.tank.length) + " m)",
                 "tank.length");
        if (p.column.height > p.tank.height)
            fail("column.height",
                 "column (" + num(p.column.height) + " m) is taller than the tank (tank.height " +
                     num(p.tank.height) + " m)",
                 "tank.height");
        if (p.column.length < 4 * dx || p.column.height < 4 * dx)
            fail("resolution.dx",
                 "dx = " + num(dx) + " m leaves fewer than 4 particles across the column");
    }
    if (has_soil(p.kind)) {
        if (p.column.base + p.column.height > p.tank.height)
            fail("column.height",
                 "soil (top at " + num(p.column.base + p.column.height) +
                     " m) is taller than the tank (tank.height " + num(p.tank.height) + " m)",
                 "tank.height");
        if (p.column.base > 0 && p.kind != CaseKind::SoilLayer)
            fail("column.base", "only a soil_layer can be raised off the floor");
        if (p.kind == CaseKind::ColumnCollapse && p.column.length >= p.tank.length)
            fail("column.length",
                 "column (" + num(p.column.length) + " m) does not fit in the tank (tank.length " +
                     num(p.tank.length) + " m)",
                 "tank.length");
        if (p.column.height < 4 * dx ||
            (p.kind == CaseKind::ColumnCollapse && p.column.length < 4 * dx))
            fail("resolution.dx",
                 "dx = " + num(dx) + " m leaves fewer than 4 particles across the soil");
        if (p.tank.water_depth > 0 && p.numerics.gravity == 0)
            fail("numerics.gravity",
                 "the Darcy drag C = phi_f^2 rho~_f g / k is defined through gravity; a submerged "
                 "case needs numerics.gravity > 0");
        if (sp.dilatancy_model == DilatancyModel::CriticalState &&
            sp.flow_rule == FlowRule::Associated)
            fail("soil.dilatancy_model",
                 "critical_state dilatancy sets psi of the non-associated flow rule; use "
                 "soil.flow_rule: non_associated",
                 "soil.flow_rule");
        if (sp.flow_rule != FlowRule::Associated &&
            sp.dilatancy_model != DilatancyModel::CriticalState &&
            sp.dilatancy_angle_deg > sp.friction_angle_deg)
            // the Mohr-Coulomb bound (Vermeer & de Borst 1984); in P-11's b = 3 sin psi the
            // associated rule's own b = alpha_theta is lower still (2.61 deg at 25), and the
            // paper's Fig. 2 goes past that to 5 deg, so only this bound is enforced
            fail("soil.dilatancy_angle_deg",
                 "psi = " + num(sp.dilatancy_angle_deg) +
                     " deg exceeds the friction angle theta = " + num(sp.friction_angle_deg) +
                     " deg; a soil's dilatancy angle is at most its friction angle",
                 "soil.friction_angle_deg");
        if (sp.flow_rule == FlowRule::Associated && sp.dilatancy_angle_deg != 0 &&
            !c.values.at("soil.dilatancy_angle_deg").is_default)
            fail("soil.dilatancy_angle_deg",
                 "the associated flow rule takes its dilatancy from the friction "
                 "angle; remove this key or use flow_rule: non_associated");
    }
    if (kind == "consolidation") {
        // a soil_layer by another name, that says what it is for and checks for it
        if (sp.surcharge <= 0)
            fail("soil.surcharge",
                 "a consolidation case loads its soil layer: set soil.surcharge (Pa) > 0", "case");
        if (p.tank.water_depth <= p.column.base + p.column.height)
            fail("tank.water_depth",
                 "a consolidation case drains its layer upwards: the water (" +
                     num(p.tank.water_depth) + " m) must stand above the soil's top (" +
                     num(p.column.base + p.column.height) + " m)",
                 "case");
    }
    if (sp.surcharge_mode == SurchargeMode::Platen) {
        if (p.kind != CaseKind::SoilLayer)
            fail("soil.surcharge_mode",
                 "a loading platen spans the tank; only a soil_layer can carry one", "case");
        if (sp.surcharge_rows != 1)
            fail("soil.surcharge_rows",
                 "the platen carries the whole surcharge; surcharge_rows is for "
                 "surcharge_mode: rows");
        const double top = p.column.base + p.column.height + p.platen_rows() * dx;
        if (top > p.tank.height)
            fail("soil.surcharge_mode",
                 "the platen (" + std::to_string(p.platen_rows()) + " rows, top at " + num(top) +
                     " m) does not fit under tank.height " + num(p.tank.height) + " m",
                 "tank.height");
    }
    if (p.kind == CaseKind::HydrostaticTank && p.tank.water_depth < 4 * dx)
        fail("tank.water_depth",
             "a hydrostatic tank needs water at least 4 dx deep (dx = " + num(dx) + " m)",
             "resolution.dx");
    if (p.tank.length < 4 * dx)
        fail("resolution.dx", "dx = " + num(dx) + " m is too coarse for the tank");
    if (p.tank.x_boundary == XBoundary::Periodic) {
        if (p.kind != CaseKind::SoilLayer && p.kind != CaseKind::HydrostaticTank)
            fail("tank.x_boundary",
                 "a periodic tank has no side walls; only soil_layer and hydrostatic_tank, "
                 "which fill the tank's length, can use it",
                 "case");
        // the lattice must close across the edge at the same spacing dx
        const double columns = p.tank.length / dx;
        if (std::fabs(columns - std::round(columns)) > 1e-6 * columns)
            fail("tank.length",
                 "a periodic tank must be a whole number of dx long (tank.length / dx = " +
                     precise(columns) + ")",
                 "resolution.dx");
        const double min_cell = 2.0 * p.h() / kReach;
        if (p.tank.length < kRows * min_cell * (1 + 1e-12))
            fail("tank.length",
                 "a periodic tank must be at least " + num(kRows * min_cell) + " m long (" +
                     std::to_string(kRows) + " cells of half the kernel support)",
                 "resolution.dx");
    }
    if (p.tank.hydraulic_gradient != 0 && p.tank.x_boundary != XBoundary::Periodic)
        fail("tank.hydraulic_gradient",
             "a hydraulic gradient drives flow only through a periodic tank; between walls it "
             "would only tilt the water; set tank.x_boundary: periodic",
             "tank.x_boundary");
    {
        // a float resolves a coordinate x to 2^-24 |x|; the single-precision pair passes
        // are argued (docs/performance.md, "Precision") for positions resolved to far
        // below the particles' own disorder: refuse a tank where it is coarser than
        // 1e-3 dx (the paper's tank: 1.4e-5 dx)
        const double extent = std::max(p.tank.length, p.tank.height) + 4.0 * p.h();
        const double resolution = std::ldexp(extent, -24);
        const std::pair<const char*, bool> single[] = {
            {"water.pair_precision", p.water.pair_precision == PairPrecision::Single},
            {"soil.pair_precision",
             has_soil(p.kind) && p.soil.pair_precision == PairPrecision::Single}};
        for (const auto& [key, is_single] : single)
            if (is_single && resolution > 1e-3 * dx)
                fail(key,
                     "single precision resolves positions in this tank to " + num(resolution) +
                         " m, more than 1e-3 dx (dx = " + num(dx) + " m); use double",
                     "resolution.dx");
    }
    // the limits are computed from these keys: one that is already wrong would only
    // make a second, confusing message out of the fallback value
    const char* limit_inputs[] = {
        "resolution.dx",       "resolution.h_over_dx", "numerics.cfl",  "numerics.gravity",
        "water.sound_speed",   "water.viscosity",      "water.density", "soil.sound_speed",
        "column.height",       "tank.water_depth",     "tank.height",   "tank.hydraulic_gradient",
        "soil.youngs_modulus", "soil.poisson_ratio",   "soil.density"};
    const bool limits_known = std::all_of(std::begin(limit_inputs), std::end(limit_inputs),
                                          [&](const char* key) { return c.is_valid(key); });
    const auto limits = limits_known ? time_step_limits(p) : std::vector<TimeStepLimit>{};
    if (dt_auto && !limits.empty()) {
        p.numerics.dt = largest_round_step(limits);
        // config.yaml, the case id and a resume's comparison all see the number
        out.config.values["numerics.dt"].text = canonical_real(p.numerics.dt);
    }
    for (const auto& lim : limits)
        if (p.numerics.dt > lim.limit)
            fail("numerics.dt", "dt = " + num(p.numerics.dt) + " s exceeds the " + lim.name +
                                    " stability limit " + num(lim.limit) + " s (" + lim.why + ")");
    if (limits_known)
        for (const auto& w : accuracy_warnings(p))
            out.warnings.push_back({c.where(w.key), w.key, w.message});
    // a run that writes only its t = 0 frame is a day's computing with nothing to show
    if (c.is_valid("output.every") && c.is_valid("time.end") &&
        out.run.output_every > out.run.end_time)
        out.warnings.push_back(
            {c.where("output.every"), "output.every",
             "output interval " + num(out.run.output_every) +
                 " s is longer than the run (time.end = " + num(out.run.end_time) +
                 " s): only the frame at t = 0 will be written"});
    if (out.run.output_every < p.numerics.dt)
        fail("output.every",
             "output interval " + num(out.run.output_every) + " s is shorter than dt",
             "numerics.dt");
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
