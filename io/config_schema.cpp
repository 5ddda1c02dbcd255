#include "io/config_schema.hpp"

#include <algorithm>
#include <sstream>

namespace mixsph::io {

namespace {

KeySpec real(std::string key, std::string def, double lo, bool lo_open, double hi, bool hi_open,
             std::string units, std::string doc) {
    KeySpec k;
    k.key = std::move(key);
    k.type = ValueType::Real;
    k.default_value = std::move(def);
    k.required = k.default_value.empty();
    k.min = lo, k.min_open = lo_open, k.max = hi, k.max_open = hi_open;
    k.units = std::move(units);
    k.doc = std::move(doc);
    return k;
}

KeySpec positive(std::string key, std::string def, std::string units, std::string doc) {
    return real(std::move(key), std::move(def), 0, true, 1e308, false, std::move(units),
                std::move(doc));
}

KeySpec non_negative(std::string key, std::string def, std::string units, std::string doc) {
    return real(std::move(key), std::move(def), 0, false, 1e308, false, std::move(units),
                std::move(doc));
}

KeySpec choice(std::string key, std::string def, std::vector<std::string> choices,
               std::string doc) {
    KeySpec k;
    k.key = std::move(key);
    k.type = ValueType::Choice;
    k.default_value = std::move(def);
    k.required = k.default_value.empty();
    k.choices = std::move(choices);
    k.doc = std::move(doc);
    return k;
}

KeySpec restartable(KeySpec k) {
    k.changeable_on_restart = true;
    return k;
}

std::vector<KeySpec> build_schema() {
    std::vector<KeySpec> s;
    s.push_back(
        choice("case", "",
               {"dam_break", "hydrostatic_tank", "column_collapse", "soil_layer", "consolidation"},
               "Geometry builder: dam_break (a water column at the left wall, optional "
               "wet bed of depth tank.water_depth), hydrostatic_tank (still water of depth "
               "tank.water_depth filling the tank), column_collapse (a soil column "
               "column.length x column.height at the left wall), soil_layer (soil "
               "column.height deep over the whole tank), consolidation (a soil_layer "
               "under water loaded by soil.surcharge, which it requires)."));
    {
        KeySpec k;
        k.key = "name";
        k.type = ValueType::String;
        k.doc = "Label of the run in logs and outputs; defaults to the case.";
        s.push_back(k);
    }
    s.push_back(positive("tank.length", "0.30", "m", "Inner length of the tank."));
    s.push_back(
        positive("tank.height", "0.12", "m",
                 "Inner height of the tank walls; particles above it may leave the domain."));
    s.push_back(
        non_negative("tank.water_depth", "0.08", "m", "Depth of the ambient water (0 = none)."));
    s.push_back(choice("tank.x_boundary", "walls", {"walls", "periodic"},
                       "walls: side walls at x = 0 and x = tank.length; periodic: no side "
                       "walls, a particle leaving at one end enters at the other (soil_layer "
                       "and hydrostatic_tank only; tank.length a whole number of dx)."));
    s.push_back(real("tank.hydraulic_gradient", "0", -1.0, false, 1.0, false, "1",
                     "Head drop i per unit length along +x, applied to the water as a body "
                     "force i g: drives seepage or channel flow through a periodic tank "
                     "(needs tank.x_boundary: periodic)."));
    s.push_back(positive("column.length", "0.06", "m",
                         "Length of the column at the left wall (dam_break: the water column)."));
    s.push_back(positive("column.height", "0.048", "m", "Height of the column."));
    s.push_back(non_negative("column.base", "0", "m",
                             "soil_layer: height of the layer's bottom above the floor (a layer "
                             "suspended in water, e.g. the settling test)."));
    s.push_back(positive("resolution.dx", "0.00125", "m", "Initial particle spacing."));
    s.push_back(real("resolution.h_over_dx", "1.5", 1.0, false, 3.0, false, "1",
                     "Smoothing length over spacing, kappa = h/dx; the kernel support is 2h."));
    {
        KeySpec k = non_negative("resolution.wall_layers", "0", "1",
                                 "Layers of wall particles; 0 = ceil(2h/dx), the fewest that "
                                 "complete the kernel support.");
        k.type = ValueType::Integer;
        k.max = 20;
        s.push_back(k);
    }
    s.push_back(
        positive("water.density", "1000", "kg/m^3", "Reference intrinsic density of water."));
    s.push_back(non_negative("water.viscosity", "0.012", "Pa s",
                             "Dynamic viscosity mu (the paper's 0.012; normal water 0.001)."));
    s.push_back(positive("water.sound_speed", "10", "m/s",
                         "Numerical sound speed c_f; B = rho0 c_f^2 / gamma."));
    s.push_back(real("water.gamma", "7", 1.0, false, 1e308, false, "1", "Tait exponent."));
    s.push_back(non_negative("water.artificial_viscosity_alpha", "0.1", "1",
                             "Monaghan artificial viscosity alpha."));
    s.push_back(non_negative("water.artificial_viscosity_beta", "0", "1",
                             "Monaghan artificial viscosity beta."));
    s.push_back(
        real("water.delta", "0.1", 0.0, false, 1.0, false, "1",
             "delta-SPH density diffusion coefficient (its form: water.delta_correction)."));
    s.push_back(choice("water.delta_correction", "hydrostatic", {"hydrostatic", "gradient"},
                       "What the delta term diffuses: hydrostatic (Fourtakas et al. 2019: the "
                       "departure from the hydrostatic density; it also diffuses a curved "
                       "departure such as a draining pore pressure, a numerical conductivity "
                       "about phi_f delta h g / c_f) or gradient (Antuono et al. 2012: also "
                       "less the linear part from the renormalised gradients of that departure, "
                       "so a smooth field is left alone and a particle-scale ripple is not; "
                       "about 5-10% more a step, docs/water.md)."));
    s.push_back(choice("water.viscous_form", "velocity_gradient", {"velocity_gradient", "morris"},
                       "Laminar viscous term: velocity_gradient (P-18 as written: tau from the "
                       "SPH velocity gradient, then its divergence; a pass of its own) or morris "
                       "(Morris et al. 1997, in the rates pass; damps the row-to-row velocity "
                       "mode the gradient form cannot see; docs/water.md)."));
    s.push_back(choice("water.viscous_stress_time", "lagged", {"lagged", "current"},
                       "Velocity_gradient form only: lagged (the stress the previous step's "
                       "rates pass computed alongside its sums, one water-water pass a step) or "
                       "current (this step's stress from a pass of its own first; about 20% "
                       "slower). They differ by one step, dt, in the stress's time level "
                       "(docs/water.md)."));
    s.push_back(choice("water.pair_precision", "single", {"single", "double"},
                       "Arithmetic of the water-water pair passes (rates and viscous stress): "
                       "single (float on mirrors of the double state, which stays double; about "
                       "20% faster; each pair term to about 1e-5 of itself, as if the particles "
                       "sat 1e-5 dx from where they are) or double. Walls are always double; "
                       "soil.pair_precision and coupling.pair_precision are the soil's and the "
                       "coupling's (docs/performance.md, \"Precision\")."));
    s.push_back(positive("soil.density", "2700", "kg/m^3",
                         "True (intrinsic) density of the grains, rho~_s."));
    s.push_back(positive("soil.youngs_modulus", "150.0e6", "Pa", "Young's modulus E."));
    s.push_back(real("soil.poisson_ratio", "0.3", 0.0, false, 0.5, true, "1", "Poisson ratio nu."));
    s.push_back(real(
        "soil.friction_angle_deg", "25", 0.0, true, 90.0, true, "deg",
        "Internal friction angle theta (Drucker-Prager, plane strain match to Mohr-Coulomb)."));
    s.push_back(real("soil.dilatancy_angle_deg", "0", -45.0, false, 45.0, false, "deg",
                     "Dilatancy angle psi of the non-associated flow rule."));
    s.push_back(non_negative("soil.cohesion", "0", "Pa", "Cohesion c."));
    s.push_back(
        choice("soil.flow_rule", "non_associated", {"associated", "non_associated"},
               "Plastic potential: the yield function (associated) or sqrt(J2) + 3 I1 sin(psi)."));
    s.push_back(real("soil.volume_fraction", "0.55", 0.0, true, 1.0, true, "1",
                     "Initial solid volume fraction phi_s0."));
    s.push_back(positive("soil.sound_speed", "215", "m/s",
                         "Numerical sound speed c_s of the soil (artificial viscosity, delta term, "
                         "time-step limit); the paper's 215 m/s is sqrt(K / rho~_s) for Table 1. "
                         "The step is also held to sqrt(K / rho~_s) from E and nu when that is "
                         "faster."));
    s.push_back(non_negative("soil.artificial_viscosity_alpha", "0.1", "1",
                             "Artificial viscosity alpha for the soil."));
    s.push_back(non_negative("soil.artificial_viscosity_beta", "0", "1",
                             "Artificial viscosity beta for the soil."));
    s.push_back(real("soil.delta", "0.1", 0.0, false, 1.0, false, "1",
                     "delta-SPH coefficient on the soil's partial density."));
    s.push_back(real(
        "soil.k0", "0", 0.0, false, 5.0, false, "1",
        "Lateral earth pressure coefficient of the initial geostatic stress; 0 = 1 - sin(theta)."));
    {
        KeySpec k =
            non_negative("soil.stress_smoothing_every", "20", "1",
                         "Steps between regularisations of the soil stress (against the 2dx "
                         "zero-energy stress mode); 0 = off. See docs/soil.md.");
        k.type = ValueType::Integer;
        k.max = 1e9;
        s.push_back(k);
    }
    {
        KeySpec k = choice("soil.stress_smoothing", "linear", {"linear", "shepard"},
                           "Interpolation of the stress regularisation: linear (moving least "
                           "squares, exact for the geostatic field up to a free surface) or "
                           "shepard (biased there: a layer at rest ratchets its lateral "
                           "stress; docs/soil.md). Runs made before this key existed used "
                           "shepard.");
        k.legacy_value = "shepard";
        s.push_back(k);
    }
    s.push_back(non_negative("soil.surcharge", "0", "Pa",
                             "Load q on the top of the soil from t = 0 (see soil.surcharge_ramp): "
                             "a consolidation test's loading, carried as soil.surcharge_mode "
                             "says."));
    s.push_back(non_negative("soil.surcharge_ramp", "0", "s",
                             "Time over which the surcharge rises to q as (1 - cos(pi t / t_r)) / "
                             "2; 0 = applied at once. A smooth rise sends no pressure wave."));
    {
        KeySpec k = positive("soil.surcharge_rows", "1", "1",
                             "Top rows of soil particles that share the surcharge equally. One "
                             "row makes a stress jump of q over one spacing that the top of a "
                             "soft layer does not hold; spread over a kernel support (4 rows at "
                             "h = 1.5 dx) it does (docs/coupling.md).");
        k.type = ValueType::Integer;
        k.max = 100;
        s.push_back(k);
    }
    s.push_back(choice("soil.surcharge_mode", "rows", {"rows", "platen"},
                       "How the surcharge reaches the soil: rows (body forces on the top "
                       "soil.surcharge_rows rows) or platen (a rigid, frictionless loading plate "
                       "on the top, carrying the stress -q, that the water passes through; "
                       "soil_layer only; docs/coupling.md)."));
    s.push_back(choice("soil.initial_stress", "geostatic", {"geostatic", "zero"},
                       "Initial effective stress: geostatic from the (submerged) weight with K0, "
                       "or zero (a suspension, e.g. a settling layer)."));
    s.push_back(choice("soil.dilatancy_model", "constant", {"constant", "critical_state"},
                       "Dilatancy of the non-associated flow rule: the constant "
                       "soil.dilatancy_angle_deg, or critical_state, tan psi = K3 (phi_s - "
                       "phi_eq) per particle from its own phi_s (P-21 to P-23)."));
    s.push_back(
        non_negative("soil.critical_state_k3", "4.09", "1", "K3 of the critical-state dilatancy."));
    s.push_back(real("soil.critical_state_phi_eq", "0.60", 0.0, true, 1.0, true, "1",
                     "Equilibrium (critical-state) solid volume fraction phi_eq."));
    s.push_back(non_negative(
        "soil.hourglass_viscosity", "0", "1",
        "zeta of the soil's hourglass control: a viscosity mu = zeta rho~_s phi_s0 c_s h on the "
        "part of each pair's relative velocity its velocity gradients do not explain, which "
        "damps the row-alternating mode the SPH gradient cannot see (docs/soil.md); 0 = off."));
    s.push_back(choice("soil.floor", "rough", {"rough", "smooth"},
                       "Floor condition for the soil: rough (no-slip) or smooth (free-slip)."));
    s.push_back(choice("soil.side_walls", "free_slip", {"free_slip", "no_slip"},
                       "Side-wall condition for the soil."));
    {
        KeySpec k = choice("soil.pair_precision", "single", {"single", "double"},
                           "Arithmetic of the soil-soil pair passes (rates and velocity "
                           "gradient): single (float on mirrors of the double state, which "
                           "stays double; as water.pair_precision) or double. Soil-wall pairs, "
                           "the hourglass control (which runs the rates in double), the "
                           "constitutive update and the integration are always double "
                           "(docs/performance.md, \"Precision\"). Runs made before this key "
                           "existed used double.");
        k.legacy_value = "double";
        s.push_back(k);
    }
    {
        KeySpec k = non_negative(
            "coupling.volume_fraction_reinit_every", "20", "1",
            "Steps between re-initialisations of the water volume fraction by the soil "
            "summation (P-19); it is integrated with P-20 in between. 0 = never.");
        k.type = ValueType::Integer;
        k.max = 1e9;
        s.push_back(k);
    }
    s.push_back(
        choice("coupling.volume_fraction_form", "summation", {"summation", "normalised"},
               "How P-19 gives phi_s at a water particle: summation (the paper's sum_i m_i W / "
               "rho_s, over the part of the support inside the tank) or normalised (the same sum "
               "over the soil's own kernel completeness sum_i (m_i / rho_i) W plus the walls' "
               "share, once that is near 1: inside the soil the lattice error of the sum, 0.2-0.4% "
               "of phi_s as the water slides a fraction of a spacing past the soil, cancels. It "
               "reads the soil's own phi_s, so use it with soil.delta 0, or the soil's density "
               "diffusion reaches the pore pressure; docs/coupling.md)."));
    s.push_back(real("coupling.volume_fraction_min", "0.2", 0.0, true, 1.0, true, "1",
                     "Lower clamp of the water volume fraction phi_f."));
    s.push_back(choice("coupling.conductivity_model", "constant", {"constant", "kozeny_carman"},
                       "Hydraulic conductivity: the constant coupling.conductivity, or "
                       "Kozeny-Carman (P-24) from the local phi_s and coupling.grain_diameter."));
    s.push_back(positive("coupling.conductivity", "0.005", "m/s",
                         "Hydraulic conductivity k of the Darcy drag C = phi_f^2 rho~_f g / k."));
    s.push_back(
        positive("coupling.grain_diameter", "225e-6", "m", "Grain diameter d of Kozeny-Carman."));
    {
        KeySpec k = choice(
            "coupling.pair_precision", "single", {"single", "double"},
            "Storage of the soil-water pair arrays (each pair's kernel value, gradient factor, "
            "separation, drag factors and P-20 term): single (float, half the memory traffic "
            "of the coupling, which grows with the case; the sums, the drag impulses and the "
            "state stay double) or double (docs/performance.md, \"Precision\"). Runs made "
            "before this key existed used double.");
        k.legacy_value = "double";
        s.push_back(k);
    }
    s.push_back(non_negative("walls.repulsion_strength", "0.01", "m^2/s^2",
                             "D of the repulsive wall force D[(r0/r)^12 - (r0/r)^4] r/r^2."));
    s.push_back(non_negative("walls.repulsion_radius", "0", "m",
                             "r0 of the repulsive wall force; 0 = dx."));
    s.push_back(choice("walls.water_slip", "no_slip", {"no_slip", "free_slip"},
                       "Wall condition on the water's viscous stress."));
    {
        KeySpec k = positive("numerics.dt", "2.5e-6", "s",
                             "Fixed time step; checked against the stability limits before the "
                             "run starts. `auto`: the smallest of those limits, rounded down to "
                             "3 significant digits, worked out once from the config (so it stays "
                             "fixed and the run deterministic); config.yaml and `mixsph check` "
                             "show the number.");
        k.keyword = "auto";
        s.push_back(k);
    }
    s.push_back(real("numerics.cfl", "0.3", 0.0, true, 1.0, false, "1",
                     "Courant number of the acoustic limit dt <= cfl h / (c + v_max)."));
    s.push_back(non_negative("numerics.gravity", "9.81", "m/s^2",
                             "Magnitude of gravity, acting along -y."));
    s.push_back(
        restartable(positive("time.end", "", "s", "Simulated time at which the run ends.")));
    s.push_back(
        restartable(positive("output.every", "0.02", "s",
                             "Simulated time between output frames (frames/frame_NNNNNN.h5), each "
                             "with its row of series.csv.")));
    s.push_back(restartable(positive("output.progress_every", "10", "s",
                                     "Wall-clock seconds between progress lines in the log.")));
    s.push_back(restartable(
        positive("checkpoint.every", "0.1", "s", "Simulated time between checkpoints.")));
    {
        KeySpec k = restartable(non_negative("checkpoint.every_steps", "0", "1",
                                             "Steps between checkpoints; 0 = off."));
        k.type = ValueType::Integer;
        k.max = 1e15;
        s.push_back(k);
    }
    s.push_back(restartable(non_negative(
        "checkpoint.every_wall_minutes", "30", "min",
        "Wall-clock minutes between checkpoints; 0 = off. Whichever of the three cadences comes "
        "first triggers a checkpoint.")));
    {
        KeySpec k = restartable(real("checkpoint.keep", "3", 1, false, 1000, false, "1",
                                     "Checkpoints kept; the oldest is deleted only after a newer "
                                     "one is committed."));
        k.type = ValueType::Integer;
        s.push_back(k);
    }
    s.push_back(restartable(non_negative("limits.max_wall_seconds", "0", "s",
                                         "Stop cleanly with a checkpoint before this much wall "
                                         "time (0 = no limit); --max-wall overrides it.")));
    return s;
}

} // namespace

const std::vector<KeySpec>& config_schema() {
    static const std::vector<KeySpec> schema = build_schema();
    return schema;
}

const std::vector<KeyAlias>& key_aliases() {
    // The names ../shared/design/CLI.md gives these keys in its config skeleton and its
    // --set example; mixsph's own names came first and every config uses them.
    static const std::vector<KeyAlias> aliases = {
        {"soil.hydraulic_conductivity", "coupling.conductivity"},
        {"soil.friction_angle", "soil.friction_angle_deg"},
    };
    return aliases;
}

const KeySpec* find_key(const std::string& key) {
    std::string name = key;
    for (const auto& a : key_aliases())
        if (a.alias == key) name = a.key;
    for (const auto& k : config_schema())
        if (k.key == name) return &k;
    return nullptr;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
    // Levenshtein, one row at a time
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string nearest_key(const std::string& key) {
    // A hint for typos: the same leaf name in another section (time.dt for numerics.dt),
    // else the closest key by edit distance if it is close (a slip or a missing unit
    // suffix, soil.dilatancy_angle for soil.dilatancy_angle_deg), else none.
    const auto leaf_of = [](const std::string& k) {
        const auto d = k.find('.');
        return d == std::string::npos ? k : k.substr(d + 1);
    };
    const std::string leaf = leaf_of(key);
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, key.size() / 4) + 1;
    for (const auto& k : config_schema()) {
        if (leaf_of(k.key) == leaf) return k.key;
        const std::size_t d = edit_distance(key, k.key);
        if (d < best_distance) best = k.key, best_distance = d; // first of equals: schema order
    }
    return best;
}
} // namespace

std::string key_hint(const std::string& key) {
    const std::string near = nearest_key(key);
    return near.empty() ? std::string() : " (did you mean " + near + "?)";
}

std::string config_reference_markdown() {
    std::ostringstream o;
    o << "# Config reference\n\n"
         "Generated by `mixsph check --reference`; every key mixsph accepts. SI units; angles in "
         "degrees where the key says so. A key marked *restart* may change when a run is "
         "resumed.\n\n"
         "| key | type | default | range | units | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& k : config_schema()) {
        std::string type, range;
        switch (k.type) {
        case ValueType::Real:
            type = "real";
            break;
        case ValueType::Integer:
            type = "integer";
            break;
        case ValueType::String:
            type = "string";
            break;
        case ValueType::Choice:
            type = "choice";
            break;
        }
        if (k.type == ValueType::Choice) {
            for (std::size_t i = 0; i < k.choices.size(); ++i)
                range += (i ? ", " : "") + ("`" + k.choices[i] + "`");
        } else if (k.type == ValueType::Real || k.type == ValueType::Integer) {
            std::ostringstream r;
            if (k.min > -1e307) r << (k.min_open ? "> " : ">= ") << k.min;
            if (k.max < 1e307)
                r << (k.min > -1e307 ? ", " : "") << (k.max_open ? "< " : "<= ") << k.max;
            range = r.str();
        }
        o << "| `" << k.key << "` | " << type << " | "
          << (k.required ? "required"
                         : (k.default_value.empty() ? "\"\"" : "`" + k.default_value + "`"))
          << " | " << range << " | " << k.units << " | " << k.doc
          << (k.changeable_on_restart ? " *restart*" : "") << " |\n";
    }
    o << "\nOther names read as these keys (the names CLI.md uses; the resolved config and "
         "the run directory name the key):\n\n";
    for (const auto& a : key_aliases())
        o << "- `" << a.alias << "`: `" << a.key << "`\n";
    return o.str();
}

} // namespace mixsph::io
