#include "io/config_table.hpp"

#include <stdexcept>
#include <utility>

namespace mixsph::io {

namespace {

/// The bounds a number is checked against; an open bound excludes its limit.
struct Range {
    double min = -1e308, max = 1e308;
    bool min_open = false, max_open = false;
};
const Range kPositive{0, 1e308, true, false};
const Range kNonNegative{0, 1e308, false, false};
Range at_least(double lo) {
    return {lo, 1e308, false, false};
}
Range closed(double lo, double hi) {
    return {lo, hi, false, false};
}
Range open(double lo, double hi) {
    return {lo, hi, true, true};
}
Range closed_open(double lo, double hi) {
    return {lo, hi, false, true};
}
Range open_closed(double lo, double hi) {
    return {lo, hi, true, false};
}

/// A choice key's values: the config's word for each enum value, in the order the
/// schema lists them (an invalid value's fallback, when the key has no default, is the
/// first). Two words may name one value (consolidation is a soil_layer).
template <class E> struct Choice {
    const char* text;
    E value;
};
template <class E> using Choices = std::vector<Choice<E>>;

const Choices<CaseKind> kCases = {{"dam_break", CaseKind::DamBreak},
                                  {"hydrostatic_tank", CaseKind::HydrostaticTank},
                                  {"column_collapse", CaseKind::ColumnCollapse},
                                  {"soil_layer", CaseKind::SoilLayer},
                                  {"consolidation", CaseKind::SoilLayer}};
const Choices<PairPrecision> kPrecisions = {{"single", PairPrecision::Single},
                                            {"double", PairPrecision::Double}};

/// The properties few keys have, set on the row just added.
class RowEdit {
  public:
    explicit RowEdit(ConfigRow& row) : row_(row) {}
    /// No default: the config must set it.
    RowEdit& required() {
        row_.spec.required = true;
        row_.spec.default_value.clear();
        return *this;
    }
    /// A resume may change it (the run's length and cadences, not its physics).
    RowEdit& changeable_on_restart() {
        row_.spec.changeable_on_restart = true;
        return *this;
    }
    /// For a key added after runs were made without it: the value that reproduces them.
    RowEdit& legacy_value(const std::string& text) {
        bool known = false;
        for (const auto& c : row_.spec.choices)
            known = known || c == text;
        if (!known) throw std::logic_error(row_.spec.key + ": legacy value is not a choice");
        row_.spec.legacy_value = text;
        return *this;
    }

  private:
    ConfigRow& row_;
};

/// The rows of one section. `Of` maps a CaseConfig, const or not, to the struct whose
/// members the section's keys set (a generic lambda returning `auto&`).
template <class Of> class Section {
  public:
    Section(std::vector<ConfigRow>& rows, std::string name, Of of)
        : rows_(rows), prefix_(name.empty() ? name : name + "."), of_(of) {}

    template <class S>
    RowEdit real(const char* name, double S::*member, Range range, const char* units,
                 const char* doc) {
        KeySpec k = spec(name, ValueType::Real, range, units, doc);
        return add(
            std::move(k),
            [of = of_, member, key = key(name)](const Config& c, CaseConfig& out) {
                of(out).*member = c.real(key);
            },
            [of = of_, member](const CaseConfig& in) { return canonical_real(of(in).*member); });
    }

    /// A real number, or `keyword` for one to_case_config works out (the member reads 0).
    template <class S>
    RowEdit real_or(const char* keyword, const char* name, double S::*member, Range range,
                    const char* units, const char* doc) {
        return real_or_value(keyword, 0.0, false, name, member, range, units, doc);
    }

    /// A real number, or `keyword` for none (an option that is off): the member reads
    /// `none`, a value outside the range, and the config text of that value is the keyword.
    template <class S>
    RowEdit real_or_none(const char* keyword, double none, const char* name, double S::*member,
                         Range range, const char* units, const char* doc) {
        return real_or_value(keyword, none, true, name, member, range, units, doc);
    }

    template <class S, class Int>
    RowEdit integer(const char* name, Int S::*member, Range range, const char* units,
                    const char* doc) {
        KeySpec k = spec(name, ValueType::Integer, range, units, doc);
        return add(
            std::move(k),
            [of = of_, member, key = key(name)](const Config& c, CaseConfig& out) {
                of(out).*member = static_cast<Int>(c.integer(key));
            },
            [of = of_, member](const CaseConfig& in) { return std::to_string(of(in).*member); });
    }

    /// A whole number, or `keyword` for one to_case_config works out (the member reads 0).
    template <class S>
    RowEdit integer_or(const char* keyword, const char* name, int S::*member, Range range,
                       const char* units, const char* doc) {
        KeySpec k = spec(name, ValueType::Integer, range, units, doc);
        k.keyword = keyword;
        const std::string word = keyword;
        return add(
            std::move(k),
            [of = of_, member, key = key(name), word](const Config& c, CaseConfig& out) {
                of(out).*member = c.text(key) == word ? 0 : static_cast<int>(c.integer(key));
            },
            [of = of_, member](const CaseConfig& in) { return std::to_string(of(in).*member); });
    }

    template <class S, class E>
    RowEdit choice(const char* name, E S::*member, const Choices<E>& choices, const char* doc) {
        KeySpec k = spec(name, ValueType::Choice, Range{}, "", doc);
        for (const auto& c : choices)
            k.choices.push_back(c.text);
        return add(
            std::move(k),
            [of = of_, member, key = key(name), choices](const Config& c, CaseConfig& out) {
                for (const auto& ch : choices)
                    if (c.text(key) == ch.text) {
                        of(out).*member = ch.value;
                        return;
                    }
            },
            [of = of_, member, choices](const CaseConfig& in) {
                for (const auto& ch : choices)
                    if (of(in).*member == ch.value) return std::string(ch.text);
                return std::string();
            });
    }

    template <class S> RowEdit string(const char* name, std::string S::*member, const char* doc) {
        KeySpec k = spec(name, ValueType::String, Range{}, "", doc);
        return add(
            std::move(k),
            [of = of_, member, key = key(name)](const Config& c, CaseConfig& out) {
                of(out).*member = c.text(key);
            },
            [of = of_, member](const CaseConfig& in) { return of(in).*member; });
    }

  private:
    std::string key(const char* name) const { return prefix_ + name; }

    template <class S>
    RowEdit real_or_value(const char* keyword, double value, bool kept, const char* name,
                          double S::*member, Range range, const char* units, const char* doc) {
        KeySpec k = spec(name, ValueType::Real, range, units, doc);
        k.keyword = keyword;
        const std::string word = keyword;
        return add(
            std::move(k),
            [of = of_, member, key = key(name), word, value](const Config& c, CaseConfig& out) {
                of(out).*member = c.text(key) == word ? value : c.real(key);
            },
            [of = of_, member, word, value, kept](const CaseConfig& in) {
                const double v = of(in).*member;
                return kept && v == value ? word : canonical_real(v);
            });
    }

    KeySpec spec(const char* name, ValueType type, Range range, const char* units,
                 const char* doc) const {
        KeySpec k;
        k.key = key(name);
        k.type = type;
        k.min = range.min, k.max = range.max;
        k.min_open = range.min_open, k.max_open = range.max_open;
        k.units = units;
        k.doc = doc;
        return k;
    }

    RowEdit add(KeySpec k, std::function<void(const Config&, CaseConfig&)> read,
                std::function<std::string(const CaseConfig&)> text) {
        static const CaseConfig defaults{};
        k.default_value = text(defaults); // the member's own default is the key's
        rows_.push_back({std::move(k), std::move(read), std::move(text)});
        return RowEdit(rows_.back());
    }

    std::vector<ConfigRow>& rows_;
    std::string prefix_;
    Of of_;
};

template <class Of> Section<Of> section(std::vector<ConfigRow>& rows, std::string name, Of of) {
    return Section<Of>(rows, std::move(name), of);
}

void top_level_rows(std::vector<ConfigRow>& rows) {
    auto sim = section(
        rows, "", [](auto& c) -> auto& { return c.sim; });
    sim.choice("case", &SimulationParams::kind, kCases,
               "Geometry builder: dam_break (a water column at the left wall, optional wet bed "
               "of depth tank.water_depth), hydrostatic_tank (still water of depth "
               "tank.water_depth filling the tank), column_collapse (a soil column "
               "column.length x column.height at the left wall), soil_layer (soil "
               "column.height deep over the whole tank), consolidation (a soil_layer under "
               "water loaded by soil.surcharge, which it requires).")
        .required();
    auto run = section(
        rows, "", [](auto& c) -> auto& { return c.run; });
    run.string("name", &RunSettings::name,
               "Label of the run in logs and outputs; defaults to the case.");
}

void tank_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "tank", [](auto& c) -> auto& { return c.sim.tank; });
    using T = TankParams;
    s.real("length", &T::length, kPositive, "m", "Inner length of the tank.");
    s.real("height", &T::height, kPositive, "m",
           "Inner height of the tank walls; particles above it may leave the domain.");
    s.real("water_depth", &T::water_depth, kNonNegative, "m",
           "Depth of the ambient water (0 = none).");
    s.choice("x_boundary", &T::x_boundary,
             Choices<XBoundary>{{"walls", XBoundary::Walls}, {"periodic", XBoundary::Periodic}},
             "walls: side walls at x = 0 and x = tank.length; periodic: no side walls, a "
             "particle leaving at one end enters at the other (soil_layer and hydrostatic_tank "
             "only; tank.length a whole number of dx).");
    s.real("hydraulic_gradient", &T::hydraulic_gradient, closed(-1, 1), "1",
           "Head drop i per unit length along +x, applied to the water as a body force i g: "
           "drives seepage or channel flow through a periodic tank (needs tank.x_boundary: "
           "periodic).");
    s.real("incline_deg", &T::incline_deg, open(-90, 90), "deg",
           "Incline beta of the floor, as a tilted flume: gravity in the tank's frame is g (sin "
           "beta, -cos beta), down the slope along +x for beta > 0, in the soil's body force, "
           "its walls' geostatic term and its initial stress (sigma~_xy = -tan(beta) "
           "sigma~_yy). A dry soil case only (tank.water_depth 0): the water's hydrostatic "
           "state is for a level tank.");
}

void column_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "column", [](auto& c) -> auto& { return c.sim.column; });
    using C = ColumnParams;
    s.real("length", &C::length, kPositive, "m",
           "Length of the column at the left wall (dam_break: the water column).");
    s.real("height", &C::height, kPositive, "m", "Height of the column.");
    s.real("base", &C::base, kNonNegative, "m",
           "soil_layer: height of the layer's bottom above the floor (a layer suspended in "
           "water, e.g. the settling test).");
}

void resolution_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "resolution", [](auto& c) -> auto& { return c.sim.resolution; });
    using R = ResolutionParams;
    s.real("dx", &R::dx, kPositive, "m", "Initial particle spacing.");
    s.real("h_over_dx", &R::h_over_dx, closed(1, 3), "1",
           "Smoothing length over spacing, kappa = h/dx; the kernel support is 2h.");
    s.integer("wall_layers", &R::wall_layers, closed(0, 20), "1",
              "Layers of wall particles; 0 = ceil(2h/dx), the fewest that complete the kernel "
              "support.");
}

void water_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "water", [](auto& c) -> auto& { return c.sim.water; });
    using W = WaterParams;
    s.real("density", &W::density, kPositive, "kg/m^3", "Reference intrinsic density of water.");
    s.real("viscosity", &W::viscosity, kNonNegative, "Pa s",
           "Dynamic viscosity mu (the paper's 0.012; normal water 0.001).");
    s.real("sound_speed", &W::sound_speed, kPositive, "m/s",
           "Numerical sound speed c_f; B = rho0 c_f^2 / gamma.");
    s.real("gamma", &W::gamma, at_least(1), "1", "Tait exponent.");
    s.real("artificial_viscosity_alpha", &W::artificial_viscosity_alpha, kNonNegative, "1",
           "Monaghan artificial viscosity alpha.");
    s.real("artificial_viscosity_beta", &W::artificial_viscosity_beta, kNonNegative, "1",
           "Monaghan artificial viscosity beta.");
    s.real("delta", &W::delta, closed(0, 1), "1",
           "delta-SPH density diffusion coefficient (its form: water.delta_correction).");
    s.choice("delta_correction", &W::delta_correction,
             Choices<DeltaCorrection>{{"hydrostatic", DeltaCorrection::Hydrostatic},
                                      {"gradient", DeltaCorrection::Gradient}},
             "What the delta term diffuses: hydrostatic (Fourtakas et al. 2019: the departure "
             "from the hydrostatic density; it also diffuses a curved departure such as a "
             "draining pore pressure, a numerical conductivity about phi_f delta h g / c_f) or "
             "gradient (Antuono et al. 2012: also less the linear part from the renormalised "
             "gradients of that departure, so a smooth field is left alone and a particle-scale "
             "ripple is not; about 5-10% more a step, docs/water.md).");
    s.choice("viscous_form", &W::viscous_form,
             Choices<ViscousForm>{{"velocity_gradient", ViscousForm::VelocityGradient},
                                  {"morris", ViscousForm::Morris}},
             "Laminar viscous term: velocity_gradient (the paper's Eq. (18) as written: tau "
             "from the SPH velocity gradient, then its divergence; a pass of its own) or morris "
             "(Morris et al. 1997, in the rates pass; damps the row-to-row velocity mode the "
             "gradient form cannot see; docs/water.md).");
    s.choice("viscous_stress_time", &W::viscous_stress_time,
             Choices<ViscousStressTime>{{"lagged", ViscousStressTime::Lagged},
                                        {"current", ViscousStressTime::Current}},
             "Velocity_gradient form only: lagged (the stress the previous step's rates pass "
             "computed alongside its sums, one water-water pass a step) or current (this step's "
             "stress from a pass of its own first; about 20% slower). They differ by one step, "
             "dt, in the stress's time level (docs/water.md).");
    s.choice("pair_precision", &W::pair_precision, kPrecisions,
             "Arithmetic of the water-water pair passes (rates and viscous stress): single "
             "(float on mirrors of the double state, which stays double; about 20% faster; each "
             "pair term to about 1e-5 of itself, as if the particles sat 1e-5 dx from where "
             "they are) or double. Walls are always double; soil.pair_precision and "
             "coupling.pair_precision are the soil's and the coupling's (docs/performance.md, "
             "\"Precision\").");
}

void soil_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "soil", [](auto& c) -> auto& { return c.sim.soil; });
    using S = SoilParams;
    s.real("density", &S::density, kPositive, "kg/m^3",
           "True (intrinsic) density of the grains, rho~_s.");
    s.real("youngs_modulus", &S::youngs_modulus, kPositive, "Pa", "Young's modulus E.");
    s.real("poisson_ratio", &S::poisson_ratio, closed_open(0, 0.5), "1", "Poisson ratio nu.");
    s.real("friction_angle_deg", &S::friction_angle_deg, open(0, 90), "deg",
           "Internal friction angle theta (Drucker-Prager, plane strain match to "
           "Mohr-Coulomb).");
    s.real("dilatancy_angle_deg", &S::dilatancy_angle_deg, closed(-45, 45), "deg",
           "Dilatancy angle psi of the non-associated flow rule.");
    s.real("cohesion", &S::cohesion, kNonNegative, "Pa", "Cohesion c.");
    s.choice("flow_rule", &S::flow_rule,
             Choices<FlowRule>{{"associated", FlowRule::Associated},
                               {"non_associated", FlowRule::NonAssociated}},
             "Plastic potential: the yield function (associated) or sqrt(J2) + 3 I1 sin(psi).");
    s.real("volume_fraction", &S::volume_fraction, open(0, 1), "1",
           "Initial solid volume fraction phi_s0.");
    s.real("sound_speed", &S::sound_speed, kPositive, "m/s",
           "Numerical sound speed c_s of the soil (artificial viscosity, delta term, time-step "
           "limit); the paper's 215 m/s is sqrt(K / rho~_s) for Table 1. The step is also held "
           "to sqrt(K / rho~_s) from E and nu when that is faster.");
    s.real("artificial_viscosity_alpha", &S::artificial_viscosity_alpha, kNonNegative, "1",
           "Artificial viscosity alpha for the soil.");
    s.real("artificial_viscosity_beta", &S::artificial_viscosity_beta, kNonNegative, "1",
           "Artificial viscosity beta for the soil.");
    s.real("delta", &S::delta, closed(0, 1), "1",
           "delta-SPH coefficient on the soil's partial density.");
    s.real("k0", &S::k0, closed(0, 5), "1",
           "Lateral earth pressure coefficient of the initial geostatic stress; 0 = 1 - "
           "sin(theta).");
    s.integer("stress_smoothing_every", &S::stress_smoothing_every, closed(0, 1e9), "1",
              "Steps between regularisations of the soil stress (against the 2dx zero-energy "
              "stress mode); 0 = off. See docs/soil.md.");
    s.choice("stress_smoothing", &S::stress_smoothing,
             Choices<SmoothingForm>{{"linear", SmoothingForm::Linear},
                                    {"shepard", SmoothingForm::Shepard}},
             "Interpolation of the stress regularisation: linear (moving least squares, exact "
             "for the geostatic field up to a free surface) or shepard (biased there: a layer "
             "at rest ratchets its lateral stress; docs/soil.md). Runs made before this key "
             "existed used shepard.")
        .legacy_value("shepard");
    s.real("surcharge", &S::surcharge, kNonNegative, "Pa",
           "Load q on the top of the soil from t = 0 (see soil.surcharge_ramp): a consolidation "
           "test's loading, carried as soil.surcharge_mode says.");
    s.real("surcharge_ramp", &S::surcharge_ramp, kNonNegative, "s",
           "Time over which the surcharge rises to q as (1 - cos(pi t / t_r)) / 2; 0 = applied "
           "at once. A smooth rise sends no pressure wave.");
    s.integer("surcharge_rows", &S::surcharge_rows, open_closed(0, 100), "1",
              "Top rows of soil particles that share the surcharge equally. One row makes a "
              "stress jump of q over one spacing that the top of a soft layer does not hold; "
              "spread over a kernel support (4 rows at h = 1.5 dx) it does (docs/coupling.md).");
    s.choice(
        "surcharge_mode", &S::surcharge_mode,
        Choices<SurchargeMode>{{"rows", SurchargeMode::Rows}, {"platen", SurchargeMode::Platen}},
        "How the surcharge reaches the soil: rows (body forces on the top "
        "soil.surcharge_rows rows) or platen (a rigid, frictionless loading plate on the "
        "top, carrying the stress -q, that the water passes through; soil_layer only; "
        "docs/coupling.md).");
    s.choice("initial_stress", &S::initial_stress,
             Choices<InitialStress>{{"geostatic", InitialStress::Geostatic},
                                    {"zero", InitialStress::Zero}},
             "Initial effective stress: geostatic from the (submerged) weight with K0, or zero "
             "(a suspension, e.g. a settling layer).");
    s.choice("dilatancy_model", &S::dilatancy_model,
             Choices<DilatancyModel>{{"constant", DilatancyModel::Constant},
                                     {"critical_state", DilatancyModel::CriticalState}},
             "Dilatancy of the non-associated flow rule: the constant soil.dilatancy_angle_deg, "
             "or critical_state, tan psi = K3 (phi_s - phi_eq) per particle from its own phi_s "
             "(the paper's Eqs. (21) to (23)).");
    s.real("critical_state_k3", &S::critical_state_k3, kNonNegative, "1",
           "K3 of the critical-state dilatancy.");
    s.real("critical_state_phi_eq", &S::critical_state_phi_eq, open(0, 1), "1",
           "Equilibrium (critical-state) solid volume fraction phi_eq.");
    s.real("hourglass_viscosity", &S::hourglass_viscosity, kNonNegative, "1",
           "zeta of the soil's hourglass control: a viscosity mu = zeta rho~_s phi_s0 c_s h on "
           "the part of each pair's relative velocity its velocity gradients do not explain, "
           "which damps the row-alternating mode the SPH gradient cannot see (docs/soil.md); 0 "
           "= off.");
    s.choice("floor", &S::floor,
             Choices<SoilFloor>{{"rough", SoilFloor::Rough}, {"smooth", SoilFloor::Smooth}},
             "Floor condition for the soil: rough (no-slip; with "
             "soil.floor_friction_angle_deg a Coulomb floor) or smooth (free-slip).");
    s.real_or_none("none", S::kNoFloorFriction, "floor_friction_angle_deg",
                   &S::floor_friction_angle_deg, closed_open(0, 90), "deg",
                   "Basal friction angle delta of a rough floor: a Coulomb interface whose "
                   "tangential traction on the soil is at most tan(delta) times the normal one; "
                   "below it the soil sticks, at it the soil slides against tan(delta) "
                   "(docs/formulation.md, \"Coulomb floor\"). none: no limit, the rough floor's "
                   "no-slip.");
    s.choice("side_walls", &S::side_walls,
             Choices<WallSlip>{{"free_slip", WallSlip::FreeSlip}, {"no_slip", WallSlip::NoSlip}},
             "Side-wall condition for the soil.");
    s.choice("pair_precision", &S::pair_precision, kPrecisions,
             "Arithmetic of the soil-soil pair passes (rates and velocity gradient): single "
             "(float on mirrors of the double state, which stays double; as "
             "water.pair_precision) or double. Soil-wall pairs, the hourglass control (which "
             "runs the rates in double), the constitutive update and the integration are always "
             "double (docs/performance.md, \"Precision\"). Runs made before this key existed "
             "used double.")
        .legacy_value("double");
}

void coupling_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "coupling", [](auto& c) -> auto& { return c.sim.coupling; });
    using C = CouplingParams;
    s.integer("volume_fraction_reinit_every", &C::volume_fraction_reinit_every, closed(0, 1e9), "1",
              "Steps between re-initialisations of the water volume fraction by the soil "
              "summation (the paper's Eq. (19)); it is integrated with Eq. (20) in between. 0 = "
              "never.");
    s.choice("volume_fraction_form", &C::volume_fraction_form,
             Choices<VolumeFractionForm>{{"summation", VolumeFractionForm::Summation},
                                         {"normalised", VolumeFractionForm::Normalised}},
             "How the paper's Eq. (19) gives phi_s at a water particle: summation (the paper's "
             "sum_i m_i W / rho_s, over the part of the support inside the tank) or normalised "
             "(the same sum over the soil's own kernel completeness sum_i (m_i / rho_i) W plus "
             "the walls' share, once that is near 1: inside the soil the lattice error of the "
             "sum, 0.2-0.4% of phi_s as the water slides a fraction of a spacing past the soil, "
             "cancels. It reads the soil's own phi_s, so use it with soil.delta 0, or the soil's "
             "density diffusion reaches the pore pressure; docs/coupling.md).");
    s.real("volume_fraction_min", &C::volume_fraction_min, open(0, 1), "1",
           "Lower clamp of the water volume fraction phi_f.");
    s.choice("conductivity_model", &C::conductivity_model,
             Choices<ConductivityModel>{{"constant", ConductivityModel::Constant},
                                        {"kozeny_carman", ConductivityModel::KozenyCarman}},
             "Hydraulic conductivity: the constant coupling.conductivity, or Kozeny-Carman (the "
             "paper's Eq. (24)) from the local phi_s and coupling.grain_diameter.");
    s.real("conductivity", &C::conductivity, kPositive, "m/s",
           "Hydraulic conductivity k of the Darcy drag C = phi_f^2 rho~_f g / k.");
    s.real("grain_diameter", &C::grain_diameter, kPositive, "m",
           "Grain diameter d of Kozeny-Carman.");
    s.choice("pair_precision", &C::pair_precision, kPrecisions,
             "Storage of the soil-water pair arrays (each pair's kernel value, gradient factor, "
             "separation, drag factors and the paper's Eq. (20) term): single (float, half the "
             "memory traffic of the coupling, which grows with the case; the sums, the drag "
             "impulses and the state stay double) or double (docs/performance.md, "
             "\"Precision\"). Runs made before this key existed used double.")
        .legacy_value("double");
}

void walls_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "walls", [](auto& c) -> auto& { return c.sim.walls; });
    using W = WallParams;
    s.real("repulsion_strength", &W::repulsion_strength, kNonNegative, "m^2/s^2",
           "D of the repulsive wall force D[(r0/r)^12 - (r0/r)^4] r/r^2.");
    s.real("repulsion_radius", &W::repulsion_radius, kNonNegative, "m",
           "r0 of the repulsive wall force; 0 = dx.");
    s.choice("water_slip", &W::water_slip,
             Choices<WallSlip>{{"no_slip", WallSlip::NoSlip}, {"free_slip", WallSlip::FreeSlip}},
             "Wall condition on the water's viscous stress.");
}

void numerics_rows(std::vector<ConfigRow>& rows) {
    auto s = section(
        rows, "numerics", [](auto& c) -> auto& { return c.sim.numerics; });
    using N = NumericsParams;
    s.real_or("auto", "dt", &N::dt, kPositive, "s",
              "Fixed time step; checked against the stability limits before the run starts. "
              "`auto`: the smallest of those limits, rounded down to 3 significant digits, "
              "worked out once from the config (so it stays fixed and the run deterministic); "
              "config.yaml and `mixsph check` show the number.");
    s.integer_or("auto", "substeps", &N::substeps, closed(1, 1e6), "1",
                 "Soil sub-steps of numerics.dt in each step of the water, which advances "
                 "substeps dt at a time (multi-rate stepping, docs/coupling.md); 1 = every "
                 "particle at numerics.dt. substeps dt is checked against the water's "
                 "stability limits (acoustic, viscous, force), numerics.dt against the soil's. "
                 "`auto`: the largest number with substeps dt within the water's limits, 1 for "
                 "a case without both phases; worked out once from the config, config.yaml and "
                 "`mixsph check` show the number.");
    s.real("cfl", &N::cfl, open_closed(0, 1), "1",
           "Courant number of the acoustic limit dt <= cfl h / (c + v_max).");
    s.real("gravity", &N::gravity, kNonNegative, "m/s^2", "Magnitude of gravity, acting along -y.");
}

/// The run's own settings: when it ends, what it writes and when. All may change on a
/// resume.
void run_rows(std::vector<ConfigRow>& rows) {
    const auto of = [](auto& c) -> auto& {
        return c.run;
    };
    using R = RunSettings;
    auto time = section(rows, "time", of);
    time.real("end", &R::end_time, kPositive, "s",
              "Simulated time at which the run ends; at most 2^53 (9.0e15) steps of "
              "numerics.dt.")
        .required()
        .changeable_on_restart();
    auto output = section(rows, "output", of);
    output
        .real("every", &R::output_every, kPositive, "s",
              "Simulated time between output frames (frames/frame_NNNNNN.h5), each with its row "
              "of series.csv.")
        .changeable_on_restart();
    output
        .real("progress_every", &R::progress_every, kPositive, "s",
              "Wall-clock seconds between progress lines in the log.")
        .changeable_on_restart();
    auto checkpoint = section(rows, "checkpoint", of);
    checkpoint
        .real("every", &R::checkpoint_every, kPositive, "s", "Simulated time between checkpoints.")
        .changeable_on_restart();
    checkpoint
        .integer("every_steps", &R::checkpoint_every_steps, closed(0, 1e15), "1",
                 "Steps between checkpoints; 0 = off.")
        .changeable_on_restart();
    checkpoint
        .real("every_wall_minutes", &R::checkpoint_every_wall_minutes, kNonNegative, "min",
              "Wall-clock minutes between checkpoints; 0 = off. Whichever of the three cadences "
              "comes first triggers a checkpoint.")
        .changeable_on_restart();
    checkpoint
        .integer("keep", &R::checkpoint_keep, closed(1, 1000), "1",
                 "Checkpoints kept; the oldest is deleted only after a newer one is committed.")
        .changeable_on_restart();
    auto limits = section(rows, "limits", of);
    limits
        .real("max_wall_seconds", &R::max_wall_seconds, kNonNegative, "s",
              "Stop cleanly with a checkpoint before this much wall time (0 = no limit); "
              "--max-wall overrides it.")
        .changeable_on_restart();
}

std::vector<ConfigRow> build_table() {
    std::vector<ConfigRow> rows;
    top_level_rows(rows);
    tank_rows(rows);
    column_rows(rows);
    resolution_rows(rows);
    water_rows(rows);
    soil_rows(rows);
    coupling_rows(rows);
    walls_rows(rows);
    numerics_rows(rows);
    run_rows(rows);
    return rows;
}

} // namespace

const std::vector<ConfigRow>& config_table() {
    static const std::vector<ConfigRow> table = build_table();
    return table;
}

CaseKind case_kind(const std::string& name) {
    for (const auto& c : kCases)
        if (name == c.text) return c.value;
    return CaseKind::DamBreak;
}

} // namespace mixsph::io
