// Strict config validation (docs/config.md): every error at once, FILE:LINE:COL; and the
// config table each key is written once in.
#include "../test_support.hpp"
#include "core/case_builder.hpp"
#include "core/stability.hpp"
#include "io/case_config.hpp"
#include "io/config_schema.hpp"
#include "io/config_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mixsph;

namespace {
const char* kValid = R"(case: dam_break
tank: {length: 0.4, height: 0.2, water_depth: 0}
column: {length: 0.05, height: 0.1}
resolution: {dx: 0.0025}
water: {sound_speed: 25}
numerics: {dt: 2.0e-5}
time: {end: 0.1}
)";

std::vector<io::ConfigError> errors_of(const std::string& text,
                                       const std::vector<std::string>& sets = {}) {
    try {
        io::to_case_config(io::read_config_text(text, "case.yaml", sets));
    } catch (const io::ConfigErrors& e) {
        return e.errors;
    }
    return {};
}

/// kValid as a dry soil column (the soil's sound speed needs the shorter step), with `sets`.
std::vector<std::string> column(const std::vector<std::string>& sets = {}) {
    std::vector<std::string> all = {"case=column_collapse", "numerics.dt=5e-6"};
    all.insert(all.end(), sets.begin(), sets.end());
    return all;
}

bool has(const std::vector<io::ConfigError>& es, const std::string& key,
         const std::string& fragment, int line = -1) {
    for (const auto& e : es)
        if (e.key == key && e.message.find(fragment) != std::string::npos &&
            (line < 0 || e.where.line == line))
            return true;
    return false;
}
} // namespace

TEST(Config, AValidConfigLoadsWithDefaultsFilled) {
    EXPECT_TRUE(errors_of(kValid).empty());
    const auto cc = io::to_case_config(io::read_config_text(kValid, "case.yaml", {}));
    EXPECT_DOUBLE_EQ(cc.sim.water.viscosity, 0.012); // default
    EXPECT_DOUBLE_EQ(cc.sim.water.sound_speed, 25);
    EXPECT_EQ(cc.run.name, "dam_break"); // name defaults to the case
}

TEST(Config, UnknownKeyIsReportedWithItsLine) {
    const auto es = errors_of(std::string(kValid) + "water2: {x: 1}\nnumerics2: 3\n");
    EXPECT_TRUE(has(es, "water2", "unknown section", 8));
    EXPECT_TRUE(has(es, "numerics2", "unknown key", 9));
    const auto typo = errors_of(std::string(kValid) + "output:\n  evrey: 0.1\n");
    EXPECT_TRUE(has(typo, "output.evrey", "unknown key", 9));
}

TEST(Config, UnknownKeyNamesTheKeyItProbablyMeant) {
    // a slip, a missing unit suffix, a key under the wrong section; nothing for a word
    // that is near no key
    const auto es = errors_of(
        kValid, {"output.evrey=0.1", "soil.dilatancy_angle=3", "time.dt=1e-5", "nosuch.key=1"});
    EXPECT_TRUE(has(es, "output.evrey", "(did you mean output.every?)"));
    EXPECT_TRUE(has(es, "soil.dilatancy_angle", "(did you mean soil.dilatancy_angle_deg?)"));
    EXPECT_TRUE(has(es, "time.dt", "(did you mean numerics.dt?)"));
    EXPECT_TRUE(has(es, "nosuch.key", "unknown key"));
    EXPECT_FALSE(has(es, "nosuch.key", "did you mean"));
}

TEST(Config, DuplicateKeysAreErrorsNotSilentlyFirstWins) {
    const auto es = errors_of(std::string(kValid) + "time:\n  end: 0.2\n");
    EXPECT_TRUE(has(es, "time", "duplicate section", 8));
    const auto es2 = errors_of("case: dam_break\ntime:\n  end: 0.1\n  end: 0.2\n");
    EXPECT_TRUE(has(es2, "time.end", "duplicate key", 4));
}

TEST(Config, TheOlderKeyNamesAreReadAsTheirKeys) {
    // The older names soil.hydraulic_conductivity and soil.friction_angle (docs/cli.md,
    // "Overrides"); a config or a script written with them must run
    const std::vector<std::string> contract = {"soil.hydraulic_conductivity=5e-4",
                                               "soil.friction_angle=8"};
    const auto cfg = io::read_config_text(kValid, "case.yaml", contract);
    EXPECT_TRUE(cfg.errors.empty());
    EXPECT_EQ(cfg.text("coupling.conductivity"), "5e-04");
    EXPECT_EQ(cfg.text("soil.friction_angle_deg"), "8.0");
    // the resolved config and a campaign's case id name the key, whichever name was used
    const auto same = io::read_config_text(
        kValid, "case.yaml", {"coupling.conductivity=5e-4", "soil.friction_angle_deg=8"});
    EXPECT_EQ(cfg.canonical_yaml(), same.canonical_yaml());
    EXPECT_EQ(cfg.identity_yaml(), same.identity_yaml());
    EXPECT_EQ(cfg.canonical_yaml().find("hydraulic_conductivity"), std::string::npos);
    // both names in one file is one key set twice
    const auto es = errors_of(std::string(kValid) + "soil: {hydraulic_conductivity: 1e-3}\n" +
                              "coupling: {conductivity: 1e-3}\n");
    EXPECT_TRUE(has(es, "coupling.conductivity",
                    "duplicate key (first set at line 8 as soil.hydraulic_conductivity)", 9));
}

TEST(Config, AConsolidationCaseIsALoadedLayerUnderWater) {
    const std::vector<std::string> layer = {"case=consolidation", "tank.water_depth=0.15",
                                            "column.height=0.1", "numerics.dt=5e-6"};
    EXPECT_TRUE(has(errors_of(kValid, layer), "soil.surcharge", "set soil.surcharge"));
    auto loaded = layer;
    loaded.push_back("soil.surcharge=1000");
    EXPECT_TRUE(errors_of(kValid, loaded).empty());
    const auto cc = io::to_case_config(io::read_config_text(kValid, "case.yaml", loaded));
    EXPECT_EQ(cc.sim.kind, CaseKind::SoilLayer); // built as the soil_layer it is
    auto dry = loaded;
    dry.push_back("tank.water_depth=0.1"); // level with the soil's top: no drained top
    EXPECT_TRUE(has(errors_of(kValid, dry), "tank.water_depth", "must stand above"));
}

TEST(Config, AnAutoTimeStepIsTheSmallestLimitToThreeDigitsAndIsWrittenAsANumber) {
    const auto cc =
        io::to_case_config(io::read_config_text(kValid, "case.yaml", {"numerics.dt=auto"}));
    const double dt = cc.sim.numerics.dt;
    double smallest = 1e300;
    for (const auto& l : time_step_limits(cc.sim))
        smallest = std::min(smallest, l.limit);
    EXPECT_LE(dt, smallest);
    EXPECT_GT(dt, smallest * (1 - 0.01)); // three digits lose less than 1%
    char three[32];
    std::snprintf(three, sizeof three, "%.3g", dt);
    EXPECT_EQ(std::strtod(three, nullptr), dt);
    // what config.yaml holds, and so what a resume and a case id compare: the number
    EXPECT_EQ(cc.config.text("numerics.dt"), io::canonical_real(dt));
    const auto again = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", {"numerics.dt=" + io::canonical_real(dt)}));
    EXPECT_EQ(again.config.canonical_yaml(), cc.config.canonical_yaml());
    EXPECT_TRUE(io::config_drift(again.config, cc.config).refused.empty());
    // a finer spacing halves it (the acoustic limit is linear in h)
    const auto fine = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", {"numerics.dt=auto", "resolution.dx=0.00125"}));
    EXPECT_NEAR(fine.sim.numerics.dt / dt, 0.5, 0.01);
    EXPECT_TRUE(has(errors_of(kValid, {"numerics.dt=fast"}), "numerics.dt",
                    "expected a number or auto, got 'fast'"));
    EXPECT_TRUE(has(errors_of(kValid, {"water.viscosity=auto"}), "water.viscosity",
                    "expected a number, got 'auto'"));
}

TEST(Config, AutoSubstepsFillTheWatersLimitsAndAreWrittenAsANumber) {
    // the paper's dense case: the soil's step 2.5e-6 s, the water's acoustic limit
    // 0.3 h / (c_f + sqrt(2 g H)) = 5.0e-5 s, so 19 soil steps fit in a water step
    const auto cc = test::shipped_config("submerged_dense.yaml", {"numerics.substeps=auto"});
    const int n = cc.sim.numerics.substeps;
    EXPECT_EQ(n, 19);
    EXPECT_EQ(cc.config.text("numerics.substeps"), "19");
    double water_limit = 1e300;
    for (const auto& l : time_step_limits(cc.sim))
        if (!l.soil) water_limit = std::min(water_limit, l.limit);
    EXPECT_LE(n * cc.sim.numerics.dt, water_limit);
    EXPECT_GT((n + 1) * cc.sim.numerics.dt, water_limit); // the largest that fits
    // the number resolves to the same config, so a resume and a case id compare equal
    const auto again =
        test::shipped_config("submerged_dense.yaml", {"numerics.substeps=" + std::to_string(n)});
    EXPECT_EQ(again.config.canonical_yaml(), cc.config.canonical_yaml());
    // a case without both phases has nothing to sub-step: auto is 1, a number refused
    const auto dry = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", column({"numerics.substeps=auto"})));
    EXPECT_EQ(dry.sim.numerics.substeps, 1);
    EXPECT_TRUE(
        has(errors_of(kValid, {"numerics.substeps=4"}), "numerics.substeps", "need both phases"));
    EXPECT_TRUE(has(errors_of(kValid, {"numerics.substeps=fast"}), "numerics.substeps",
                    "expected a whole number (decimal) or auto, got 'fast'"));
    EXPECT_TRUE(
        has(errors_of(kValid, {"numerics.substeps=0"}), "numerics.substeps", "out of range"));
}

TEST(Config, AWaterStepBeyondTheWatersLimitIsRefusedNamingSubsteps) {
    const std::string dense = "submerged_dense.yaml";
    const auto errors = [&](const std::vector<std::string>& sets) {
        try {
            test::shipped_config(dense, sets);
        } catch (const io::ConfigErrors& e) {
            return e.errors;
        }
        return std::vector<io::ConfigError>{};
    };
    EXPECT_TRUE(errors({"numerics.substeps=19"}).empty());
    EXPECT_TRUE(has(errors({"numerics.substeps=21"}), "numerics.substeps",
                    "the water's step substeps dt = 21 x 2.5e-06 s = 5.25e-05 s exceeds the "
                    "acoustic stability limit"));
    // an auto dt with a given number of sub-steps keeps substeps dt within the water's
    // limits and dt within the soil's
    const auto cc = test::shipped_config(dense, {"numerics.dt=auto", "numerics.substeps=40"});
    for (const auto& l : time_step_limits(cc.sim))
        EXPECT_LE(l.soil ? cc.sim.numerics.dt : cc.sim.numerics.water_dt(), l.limit) << l.name;
}

TEST(Config, WrongTypesAndRanges) {
    const auto es =
        errors_of(std::string(kValid) + "walls: {water_slip: sticky, repulsion_strength: -1}\n" +
                  "output: {every: abc}\n");
    EXPECT_TRUE(has(es, "walls.water_slip", "not one of"));
    EXPECT_TRUE(has(es, "walls.repulsion_strength", "out of range"));
    EXPECT_TRUE(has(es, "output.every", "expected a number"));
    // yaml-cpp would read "017" as octal 15: we refuse it
    EXPECT_TRUE(has(errors_of(std::string(kValid), {"resolution.wall_layers=017"}),
                    "resolution.wall_layers", "decimal"));
    EXPECT_TRUE(has(errors_of(std::string(kValid), {"resolution.dx=-0.001"}), "resolution.dx",
                    "out of range"));
    EXPECT_TRUE(has(errors_of(std::string(kValid), {"water.delta=nan"}), "water.delta",
                    "expected a number"));
    // an open bound holds for whole numbers too: "> 0" refuses 0
    EXPECT_TRUE(has(errors_of(std::string(kValid), {"soil.surcharge_rows=0"}),
                    "soil.surcharge_rows", "out of range"));
    EXPECT_TRUE(errors_of(std::string(kValid), {"soil.surcharge_rows=4"}).empty());
}

TEST(Config, MissingRequiredKeys) {
    const auto es = errors_of("tank: {length: 0.3}\n");
    EXPECT_TRUE(has(es, "case", "required key is missing"));
    EXPECT_TRUE(has(es, "time.end", "required key is missing"));
    // written without a value: one error, where it stands, not a second "missing" at 1:1
    const auto blank = errors_of("case: dam_break\ntime: {end: }\n");
    ASSERT_EQ(blank.size(), 1u) << blank[0].format();
    EXPECT_TRUE(has(blank, "time.end", "missing value", 2));
}

TEST(Config, AnUnreadableDocumentGivesOneErrorNotAListOfMissingKeys) {
    // a syntax error hides every key: calling them missing would bury the one real error
    const auto syntax = errors_of("case: [\n");
    ASSERT_EQ(syntax.size(), 1u);
    EXPECT_NE(syntax[0].message.find("YAML syntax error"), std::string::npos);
    EXPECT_EQ(syntax[0].where.line, 2);
    // a tab in the indentation, which the parser calls something else, is named as such
    const auto tab = errors_of("case: dam_break\ntank:\n\tlength: 0.3\n");
    ASSERT_EQ(tab.size(), 1u);
    EXPECT_NE(tab[0].message.find("line 3 is indented with a tab"), std::string::npos)
        << tab[0].message;
    EXPECT_EQ(syntax[0].message.find("tab"), std::string::npos); // only when there is one
    EXPECT_EQ(errors_of("- a list\n").size(), 1u);
}

TEST(Config, AFileThatCannotBeReadSaysWhy) {
    const auto missing = io::read_config("no/such/config.yaml", {});
    ASSERT_EQ(missing.errors.size(), 1u);
    EXPECT_EQ(missing.errors[0].format(),
              "no/such/config.yaml: cannot read the config file (No such file or directory)");
    const auto dir = io::read_config(".", {});
    ASSERT_EQ(dir.errors.size(), 1u);
    EXPECT_NE(dir.errors[0].message.find("it is a directory"), std::string::npos);
}

TEST(Config, AWrongValueIsNotReportedAgainThroughTheChecksThatUseIt) {
    // dx = -1 falls back to the default for the cross-key checks; the dt limit computed
    // from that fallback would be a second, misleading error on numerics.dt
    for (const char* bad : {"resolution.dx=-1", "resolution.dx=4mm", "water.sound_speed=fast"}) {
        const auto es = errors_of(kValid, {bad, "numerics.dt=1e-3"});
        ASSERT_EQ(es.size(), 1u) << bad;
        EXPECT_EQ(es[0].key, std::string(bad).substr(0, std::string(bad).find('=')));
    }
}

TEST(Config, CrossKeyChecks) {
    EXPECT_TRUE(has(errors_of(kValid, {"column.length=0.5"}), "column.length", "does not fit"));
    EXPECT_TRUE(
        has(errors_of(kValid, {"column.height=0.3"}), "column.height", "taller than the tank"));
    EXPECT_TRUE(
        has(errors_of(kValid, {"numerics.dt=1e-3"}), "numerics.dt", "acoustic stability limit"));
    EXPECT_TRUE(has(errors_of(kValid, {"tank.water_depth=0.5"}), "tank.water_depth",
                    "exceeds tank.height"));
}

TEST(Config, ASoilStifferThanItsSoundSpeedNeedsTheShorterStep) {
    // The stress follows E and nu, not soil.sound_speed. Table 1's soil (sqrt(K / rho~_s)
    // = 215.2 m/s, c_s = 215) runs at the paper's dt; at E = 1 GPa its bulk waves travel at
    // 556 m/s, and the paper's dt (stable to 1.01e-6 s there) is refused, naming why.
    const auto text = [](const std::string& name) {
        std::ifstream in(test::source_path("configs/" + name));
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    };
    const std::string loose = text("submerged_loose.yaml");
    EXPECT_TRUE(errors_of(loose).empty());
    EXPECT_TRUE(has(errors_of(loose, {"soil.youngs_modulus=1e9"}), "numerics.dt",
                    "exceeds the soil elastic stability limit 1.011e-06 s"));
    // a sound speed that matches the stiffness says the same through the soil's own limit
    EXPECT_TRUE(has(errors_of(loose, {"soil.youngs_modulus=1e9", "soil.sound_speed=556"}),
                    "numerics.dt", "exceeds the soil acoustic stability limit"));
}

// The hourglass control is a viscosity nu = zeta c_s h, whose explicit limit 0.125 h^2 / nu
// is 2.18e-6 s / zeta for the column (h = 3.75 mm, c_s = 215 m/s): dt = 5e-6 s holds at
// zeta = 0.3 (7.3e-6 s) and not at 0.5 (4.4e-6 s).
TEST(Config, AStepTheHourglassControlWouldMakeUnstableIsRefused) {
    EXPECT_TRUE(errors_of(kValid, column({"soil.hourglass_viscosity=0.3"})).empty());
    EXPECT_TRUE(has(errors_of(kValid, column({"soil.hourglass_viscosity=0.5"})), "numerics.dt",
                    "exceeds the soil hourglass stability limit 4.36e-06 s"));
}

TEST(Config, ADilatancyAboveTheFrictionAngleIsRefused) {
    // psi <= theta (Mohr-Coulomb); the paper's Fig. 2 runs psi up to 5 deg at theta = 25
    std::ifstream in(test::source_path("configs/dry_column.yaml"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string dry = ss.str();
    EXPECT_TRUE(errors_of(dry, {"soil.dilatancy_angle_deg=5"}).empty());
    EXPECT_TRUE(errors_of(dry, {"soil.dilatancy_angle_deg=25"}).empty());
    EXPECT_TRUE(has(errors_of(dry, {"soil.dilatancy_angle_deg=30"}), "soil.dilatancy_angle_deg",
                    "exceeds the friction angle theta = 25 deg"));
    // named where the friction angle was lowered when psi is the file's own
    EXPECT_TRUE(has(errors_of(dry, {"soil.friction_angle_deg=5", "soil.dilatancy_angle_deg=6"}),
                    "soil.dilatancy_angle_deg", "psi = 6 deg"));
}

TEST(Config, ASlowSoundSpeedIsWarnedOfNotRefused) {
    // (v / c_f)^2 is the density variation of weakly compressible water: valid input, but
    // at c_f = 2 m/s in a dam break whose front reaches 1.5 m/s it is 56%
    const auto warned =
        io::to_case_config(io::read_config_text(kValid, "case.yaml", {"water.sound_speed=2"}));
    ASSERT_EQ(warned.warnings.size(), 1u);
    EXPECT_EQ(warned.warnings[0].key, "water.sound_speed");
    EXPECT_NE(warned.warnings[0].message.find("vary by about"), std::string::npos);
    EXPECT_TRUE(io::to_case_config(io::read_config_text(kValid, "case.yaml", {})).warnings.empty());
    // the paper's c_f = 10 m/s in its 0.08 m tank is 8 times sqrt(2 g H): no warning
    EXPECT_TRUE(test::shipped_config("submerged_loose.yaml").warnings.empty());
}

TEST(Config, ACampaignManifestGivenAsAConfigIsOneErrorThatSaysSo) {
    const io::Config c = io::read_config_text(
        "campaign: k\nroot: runs/k\nbase: case.yaml\ncases:\n  - {name: a}\n", "m.yaml", {});
    ASSERT_EQ(c.errors.size(), 1u) << c.errors.size();
    EXPECT_EQ(c.errors[0].where.line, 1);
    EXPECT_NE(c.errors[0].message.find("a campaign manifest, not a case config"),
              std::string::npos);
    // a case config with a stray campaign key is a config with an unknown key
    const io::Config stray =
        io::read_config_text(std::string(kValid) + "campaign: k\n", "case.yaml", {});
    ASSERT_EQ(stray.errors.size(), 1u);
    EXPECT_NE(stray.errors[0].message.find("unknown key"), std::string::npos);
}

TEST(Config, AnOutputIntervalLongerThanTheRunIsWarnedOf) {
    // valid (a run for its end state and checkpoint), but most likely a slip of a unit
    const auto warned = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", {"time.end=0.5", "output.every=1"}));
    ASSERT_EQ(warned.warnings.size(), 1u);
    EXPECT_EQ(warned.warnings[0].key, "output.every");
    EXPECT_NE(warned.warnings[0].message.find("only the frame at t = 0"), std::string::npos);
    EXPECT_TRUE(io::to_case_config(
                    io::read_config_text(kValid, "case.yaml", {"time.end=1", "output.every=1"}))
                    .warnings.empty());
}

TEST(Config, IdentityHoldsOnlyWhatDiffersFromTheDefaults) {
    // what a campaign's case id hashes: a key left at (or set to) its default is not in
    // it, so a later mixsph that adds a key with a default leaves the id unchanged
    const auto cfg = io::read_config_text(kValid, "case.yaml", {"water.viscosity=0.012"});
    const std::string id = cfg.identity_yaml();
    EXPECT_NE(id.find("  sound_speed: 25"), std::string::npos) << id; // set, not default
    EXPECT_NE(id.find("case: dam_break"), std::string::npos) << id;   // required
    EXPECT_EQ(id.find("viscosity"), std::string::npos) << id;         // set to its default
    EXPECT_EQ(id.find("x_boundary"), std::string::npos) << id;        // left at default
    EXPECT_NE(cfg.canonical_yaml().find("x_boundary: walls"), std::string::npos);
    const auto other = io::read_config_text(kValid, "case.yaml", {"water.viscosity=0.013"});
    EXPECT_NE(other.identity_yaml().find("  viscosity: 0.013"), std::string::npos);
    // what a resume may change is not what the case is: a campaign's end moved on keeps
    // its cases (time.end is required, yet left out)
    const auto later =
        io::read_config_text(kValid, "case.yaml", {"time.end=0.5", "output.every=0.05"});
    EXPECT_EQ(later.identity_yaml(), id);
    EXPECT_EQ(id.find("end:"), std::string::npos) << id;
}

TEST(Config, APeriodicTankIsCheckedAgainstItsCaseAndLattice) {
    // a dam break needs its left wall
    EXPECT_TRUE(
        has(errors_of(kValid, {"tank.x_boundary=periodic"}), "tank.x_boundary", "no side walls"));
    const std::vector<std::string> layer = {"case=hydrostatic_tank", "tank.water_depth=0.05",
                                            "tank.x_boundary=periodic"};
    EXPECT_TRUE(errors_of(kValid, layer).empty());
    auto off_lattice = layer;
    off_lattice.push_back("tank.length=0.4013"); // 160.52 dx: the lattice would not close
    EXPECT_TRUE(has(errors_of(kValid, off_lattice), "tank.length", "whole number of dx"));
    auto short_tank = layer;
    short_tank.push_back("tank.length=0.01"); // 4 dx: fewer than 5 cells of h
    EXPECT_TRUE(has(errors_of(kValid, short_tank), "tank.length", "at least"));
    // a gradient between walls would only tilt the water
    EXPECT_TRUE(has(errors_of(kValid, {"tank.hydraulic_gradient=0.1"}), "tank.hydraulic_gradient",
                    "periodic"));
    auto driven = layer;
    driven.push_back("tank.hydraulic_gradient=0.1");
    EXPECT_TRUE(errors_of(kValid, driven).empty());
}

// tank.incline_deg tilts gravity, (0, -g) exactly on a level floor, for a dry soil case
// only: the water's hydrostatic state is for a level tank.
TEST(Config, AnInclineIsForADrySoilCase) {
    const auto plain = io::to_case_config(io::read_config_text(kValid, "case.yaml", column()));
    EXPECT_EQ(plain.sim.gravity_x(), 0.0);
    EXPECT_EQ(plain.sim.gravity_y(), -plain.sim.numerics.gravity);
    const auto tilted = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", column({"tank.incline_deg=30"})));
    EXPECT_NEAR(tilted.sim.gravity_x(), 0.5 * tilted.sim.numerics.gravity, 1e-12);
    EXPECT_NEAR(tilted.sim.gravity_y(), -std::sqrt(0.75) * tilted.sim.numerics.gravity, 1e-12);
    EXPECT_TRUE(has(errors_of(kValid, column({"tank.incline_deg=30", "tank.water_depth=0.05"})),
                    "tank.incline_deg", "must be dry"));
    EXPECT_TRUE(
        has(errors_of(kValid, {"tank.incline_deg=30"}), "tank.incline_deg", "dam_break case"));
}

// soil.floor_friction_angle_deg: `none`, the default, is the rough floor's no-slip and is
// written back as `none`; an angle makes the rough floor a Coulomb one; a smooth floor has
// no friction to bound.
TEST(Config, AFloorFrictionAngleMakesTheRoughFloorACoulombOne) {
    const auto plain = io::to_case_config(io::read_config_text(kValid, "case.yaml", column()));
    EXPECT_FALSE(plain.sim.soil.coulomb_floor());
    EXPECT_EQ(plain.config.text("soil.floor_friction_angle_deg"), "none");
    const auto coulomb = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", column({"soil.floor_friction_angle_deg=20"})));
    EXPECT_TRUE(coulomb.sim.soil.coulomb_floor());
    EXPECT_EQ(coulomb.sim.soil.floor_friction_angle_deg, 20.0);
    const auto none = io::to_case_config(
        io::read_config_text(kValid, "case.yaml", column({"soil.floor_friction_angle_deg=none"})));
    EXPECT_FALSE(none.sim.soil.coulomb_floor());
    EXPECT_TRUE(errors_of(kValid, column({"soil.floor_friction_angle_deg=0"})).empty());
    for (const char* out_of_range :
         {"soil.floor_friction_angle_deg=90", "soil.floor_friction_angle_deg=-1"})
        EXPECT_TRUE(has(errors_of(kValid, column({out_of_range})), "soil.floor_friction_angle_deg",
                        "out of range"))
            << out_of_range;
    EXPECT_TRUE(
        has(errors_of(kValid, column({"soil.floor_friction_angle_deg=20", "soil.floor=smooth"})),
            "soil.floor_friction_angle_deg", "smooth floor has no friction"));
}

TEST(Config, ALoadingPlatenIsCheckedAgainstItsCaseAndTank) {
    // a dam break has no soil layer to carry it
    EXPECT_TRUE(has(errors_of(kValid, {"soil.surcharge_mode=platen"}), "soil.surcharge_mode",
                    "soil_layer"));
    const std::vector<std::string> layer = {"case=soil_layer", "column.height=0.1",
                                            "soil.surcharge=1000", "soil.surcharge_mode=platen",
                                            "numerics.dt=5e-6"};
    EXPECT_TRUE(errors_of(kValid, layer).empty());
    // the rows that share a body-force load mean nothing under a platen
    auto rows = layer;
    rows.push_back("soil.surcharge_rows=4");
    EXPECT_TRUE(has(errors_of(kValid, rows), "soil.surcharge_rows", "platen carries"));
    // the platen's rows (a kernel support) must fit under the tank's top
    auto tall = layer;
    tall.push_back("tank.height=0.101");
    EXPECT_TRUE(has(errors_of(kValid, tall), "soil.surcharge_mode", "does not fit"));
}

TEST(Config, AllErrorsAtOnceSortedByLine) {
    const auto es = errors_of(
        "case: dam_break\ntank:\n  length: -1\n  bogus: 2\nnumerics: {dt: 1}\ntime: {end: 0}\n");
    ASSERT_GE(es.size(), 4u);
    for (std::size_t i = 1; i < es.size(); ++i)
        EXPECT_LE(es[i - 1].where.line, es[i].where.line);
    EXPECT_EQ(es[0].format().rfind("case.yaml:3:", 0), 0u) << es[0].format();
}

TEST(Config, SetOverridesUseTheSameValidation) {
    const auto cc =
        io::to_case_config(io::read_config_text(kValid, "case.yaml", {"water.viscosity=0.001"}));
    EXPECT_DOUBLE_EQ(cc.sim.water.viscosity, 0.001);
    const auto es = errors_of(kValid, {"water.viscosity=fast", "nosuch.key=1", "novalue"});
    EXPECT_TRUE(has(es, "water.viscosity", "expected a number"));
    EXPECT_TRUE(has(es, "nosuch.key", "unknown key"));
    EXPECT_TRUE(has(es, "novalue", "expected --set"));
    for (const auto& e : es)
        EXPECT_EQ(e.where.file, "--set");
}

TEST(Config, ResolvedConfigRoundTripsToTheSameValues) {
    const auto a = io::to_case_config(io::read_config_text(kValid, "case.yaml", {}));
    const std::string yaml = a.config.canonical_yaml();
    const auto b = io::to_case_config(io::read_config_text(yaml, "config.yaml", {}));
    for (const auto& [key, v] : a.config.values)
        EXPECT_EQ(v.text, b.config.values.at(key).text) << key;
    EXPECT_EQ(yaml, b.config.canonical_yaml());
}

TEST(Config, EveryShippedConfigIsValid) {
    for (const char* name :
         {"dam_break.yaml", "hydrostatic_tank.yaml", "soil_layer_dry.yaml", "dry_column.yaml"})
        EXPECT_NO_THROW(test::shipped_config(name)) << name;
}

TEST(Config, DocsReferenceIsCurrent) {
    std::ifstream in(test::source_path("docs/config.md"));
    ASSERT_TRUE(in) << "docs/config.md is missing";
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), io::config_reference_markdown())
        << "regenerate with: build/mixsph check --reference > docs/config.md";
}

// Single-precision water (and soil) pairs only where a float resolves positions to 1e-3 dx or
// better (docs/performance.md, "Precision"): a 40 m tank at dx = 2.5 mm resolves to
// 2.4e-6 m, 9.5e-4 dx (accepted); 80 m to 4.8e-6 m, 1.9e-3 dx (refused, unless double).
TEST(Config, SinglePrecisionIsRefusedWhereAFloatCannotResolveTheTank) {
    const auto at = [](const char* length, const char* precision) {
        return errors_of(std::string(kValid), {std::string("tank.length=") + length,
                                               std::string("water.pair_precision=") + precision});
    };
    EXPECT_FALSE(has(at("40", "single"), "water.pair_precision", ""));
    EXPECT_TRUE(has(at("80", "single"), "water.pair_precision", "use double"));
    EXPECT_FALSE(has(at("80", "double"), "water.pair_precision", ""));
    // the soil's float passes, the same way, where the case has soil
    const std::string column = std::string(kValid).replace(0, 15, "case: column_collapse");
    const auto soil_at = [&](const char* length, const char* precision) {
        return errors_of(column,
                         {std::string("tank.length=") + length, "water.pair_precision=double",
                          std::string("soil.pair_precision=") + precision});
    };
    EXPECT_FALSE(has(soil_at("40", "single"), "soil.pair_precision", ""));
    EXPECT_TRUE(has(soil_at("80", "single"), "soil.pair_precision", "use double"));
    EXPECT_FALSE(has(soil_at("80", "double"), "soil.pair_precision", ""));
    EXPECT_FALSE(has(at("80", "double"), "soil.pair_precision", "")); // a dam break: no soil
}

// A run directory written before a key existed was run with the key's legacy value:
// resuming it under the new default is a change of physics and is refused, naming the
// --set that continues it as it was (docs/restart.md).
TEST(Config, AResumeComparesAKeyTheStoredConfigPredatesWithItsLegacyValue) {
    // a soil or coupling key's legacy value is the soil's: an older dam break resumes as it is
    const io::Config dam = io::read_config_text(kValid, "config.yaml", {});
    ASSERT_TRUE(dam.errors.empty());
    EXPECT_TRUE(io::config_drift(dam, dam).refused.empty());
    const std::string soil_case = std::string(kValid).replace(0, 15, "case: soil_layer");
    ASSERT_EQ(soil_case.rfind("case: soil_layer\n", 0), 0u);
    const io::Config stored = io::read_config_text(soil_case, "config.yaml", {});
    ASSERT_TRUE(stored.errors.empty());
    const io::Config now = io::read_config_text(soil_case, "case.yaml", {});
    const io::ConfigDrift drift = io::config_drift(stored, now);
    // the three keys with a legacy value, in the schema's order
    ASSERT_EQ(drift.refused.size(), 3u);
    EXPECT_NE(drift.refused[0].find("soil.stress_smoothing: was shepard, now linear"),
              std::string::npos)
        << drift.refused[0];
    EXPECT_NE(drift.refused[0].find("--set soil.stress_smoothing=shepard"), std::string::npos);
    EXPECT_NE(drift.refused[1].find("soil.pair_precision: was double, now single"),
              std::string::npos)
        << drift.refused[1];
    EXPECT_NE(drift.refused[1].find("--set soil.pair_precision=double"), std::string::npos);
    EXPECT_NE(drift.refused[2].find("coupling.pair_precision: was double, now single"),
              std::string::npos)
        << drift.refused[2];
    const io::Config as_was =
        io::read_config_text(soil_case, "case.yaml",
                             {"soil.stress_smoothing=shepard", "soil.pair_precision=double",
                              "coupling.pair_precision=double"});
    EXPECT_TRUE(io::config_drift(stored, as_was).refused.empty());
    // a stored config that names the key is compared as written
    const io::Config named = io::read_config_text(
        soil_case + "soil: {stress_smoothing: linear, pair_precision: single}\n"
                    "coupling: {pair_precision: single}\n",
        "config.yaml", {});
    EXPECT_TRUE(io::config_drift(named, now).refused.empty());
}

// Each key's default is its member's initial value in core/params.hpp (RunSettings in
// io/case_config.hpp), written there once: a config of the required keys alone gives a
// default-constructed SimulationParams and RunSettings back, key for key.
TEST(Config, ADefaultConstructedCaseIsTheConfigDefaults) {
    const auto cc = io::to_case_config(
        io::read_config_text("case: dam_break\ntime: {end: 1}\n", "case.yaml", {}));
    const io::CaseConfig defaults{};
    std::size_t compared = 0;
    for (const auto& row : io::config_table()) {
        if (row.spec.required) continue;
        const std::string expected = row.spec.key == "name" ? "dam_break" : row.text(defaults);
        EXPECT_EQ(row.text(cc), expected) << row.spec.key;
        EXPECT_EQ(cc.config.text(row.spec.key), expected) << row.spec.key;
        ++compared;
    }
    EXPECT_EQ(compared + 2, io::config_table().size()); // all but case and time.end
    // the schema's defaults are the members' (a sample of each kind)
    EXPECT_EQ(io::find_key("water.artificial_viscosity_alpha")->default_value, "0.1");
    EXPECT_EQ(io::find_key("soil.youngs_modulus")->default_value, "1.5e+08");
    EXPECT_EQ(io::find_key("soil.floor")->default_value, "rough");
    EXPECT_EQ(io::find_key("coupling.volume_fraction_reinit_every")->default_value, "20");
    EXPECT_EQ(io::find_key("checkpoint.every_wall_minutes")->default_value, "30.0");
    EXPECT_EQ(cc.sim.soil.floor, SoilFloor::Rough);
    EXPECT_EQ(cc.sim.soil.flow_rule, FlowRule::NonAssociated);
    EXPECT_EQ(cc.sim.tank.x_boundary, XBoundary::Walls);
}

// A choice key's words and its enum's values are one list: each word reads as a value
// that writes back as that word (consolidation is a soil_layer by another name).
TEST(Config, EveryChoiceReadsAsItsOwnEnumValue) {
    for (const auto& row : io::config_table()) {
        if (row.spec.type != io::ValueType::Choice) continue;
        for (const auto& word : row.spec.choices) {
            const io::Config c =
                io::read_config_text(kValid, "case.yaml", {row.spec.key + "=" + word});
            ASSERT_TRUE(c.is_valid(row.spec.key)) << row.spec.key << "=" << word;
            io::CaseConfig out;
            row.read(c, out);
            EXPECT_EQ(row.text(out), word == "consolidation" ? "soil_layer" : word) << row.spec.key;
        }
    }
    const auto cc = io::to_case_config(io::read_config_text(
        kValid, "case.yaml", {"soil.floor=smooth", "soil.flow_rule=associated"}));
    EXPECT_EQ(cc.sim.soil.floor, SoilFloor::Smooth);
    EXPECT_EQ(cc.sim.soil.flow_rule, FlowRule::Associated);
}

// The estimate a case too large is refused by (resolution.dx: 32-bit particle indices in
// to_case_config, this machine's memory in `check`) must not refuse one that fits: it is
// at least the count build_case makes, and not far above it, for every shipped config.
TEST(Config, TheParticleEstimateBoundsEveryShippedCaseFromAbove) {
    namespace fs = std::filesystem;
    int seen = 0;
    for (const auto& e : fs::directory_iterator(test::source_path("configs"))) {
        if (e.path().extension() != ".yaml") continue;
        const io::CaseConfig cc = io::load_case_config(e.path().string(), {});
        const SimulationState s = build_case(cc.sim);
        const double n = static_cast<double>(s.water.n + s.soil.n + s.walls.n + s.platen.n);
        const double estimate = estimated_particle_count(cc.sim);
        EXPECT_GE(estimate, n) << e.path();
        EXPECT_LE(estimate, 2.5 * n + 500) << e.path(); // the row margin, in a tiny case
        ++seen;
    }
    EXPECT_GT(seen, 5);
}

TEST(Config, ACaseOfMoreParticlesThanThe32BitIndicesIsRefusedNamingResolutionDx) {
    const auto errs = errors_of(kValid, {"resolution.dx=1e-6", "numerics.dt=1e-9"});
    ASSERT_FALSE(errs.empty());
    const auto it = std::find_if(errs.begin(), errs.end(),
                                 [](const auto& e) { return e.key == "resolution.dx"; });
    ASSERT_NE(it, errs.end());
    EXPECT_NE(it->message.find("particles, more than the"), std::string::npos) << it->message;
    EXPECT_NE(it->message.find("GB"), std::string::npos) << it->message;
}
