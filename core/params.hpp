#pragma once
// Plain parameter structs: what core needs to build and advance a case. io/ fills
// them from YAML; core never sees a file. Each member is named as its config key and
// each enum value as its config word; a member's initial value here is its key's
// default (the config table, io/config_table.cpp, reads it from a default-constructed
// struct), so a SimulationParams{} is a dam break with every key at its default.
#include <algorithm>
#include <cmath>
#include <string>

namespace mixsph {

enum class CaseKind { DamBreak, HydrostaticTank, ColumnCollapse, SoilLayer };
/// tank.x_boundary: side walls, or x periodic with the tank's length as period.
enum class XBoundary { Walls, Periodic };
enum class WallSlip { NoSlip, FreeSlip };
/// soil.flow_rule: the plastic potential is the yield function (associated) or
/// sqrt(J2) + 3 I1 sin(psi) (non-associated; the paper's Eq. (13)).
enum class FlowRule { Associated, NonAssociated };
/// soil.floor: a rough (no-slip) or smooth (free-slip) bed under the soil.
enum class SoilFloor { Rough, Smooth };
/// soil.initial_stress: geostatic from the (submerged) weight with K0, or zero.
enum class InitialStress { Geostatic, Zero };
/// soil.dilatancy_model: the constant dilatancy angle, or critical-state dilatancy
/// tan psi = K3 (phi_s - phi_eq) per particle from its own phi_s.
enum class DilatancyModel { Constant, CriticalState };
/// The soil stress regularisation's interpolation (core/stress_smoothing.hpp): Shepard
/// (zeroth order) or Linear (moving least squares, exact for a linear field).
enum class SmoothingForm { Shepard, Linear };

/// How the laminar viscous term of the paper's Eq. (18) is discretised (docs/water.md):
/// VelocityGradient: tau = mu (grad v + grad v^T - 2/3 div v I) from the SPH velocity
///   gradient (a pass of its own), then its divergence, as the paper writes it;
/// Morris: Morris et al. (1997), sum m_b mu (phi_a + phi_b) / (rho_a rho_b)
///   (r . grad W) / (r^2 + eta^2) v_ab in the rates pass. Gradient-then-divergence
///   cannot see a velocity alternating from one particle row to the next (its SPH
///   gradient vanishes), so it leaves that mode undamped; Morris's form damps it.
enum class ViscousForm { VelocityGradient, Morris };
/// Which viscous stress the VelocityGradient form's divergence sees (docs/water.md,
/// "The viscous stress one step behind"):
/// Lagged: the stress the previous step's rates pass computed alongside its own sums
///   (one water-water pass a step; carried in the checkpoint);
/// Current: the stress of this step's velocities, from a pass of its own before the
///   rates (two water-water passes a step).
enum class ViscousStressTime { Lagged, Current };
/// What the delta term's density difference is taken relative to (docs/water.md,
/// "The delta term's correction"):
/// Hydrostatic: Fourtakas et al. (2019), the hydrostatic density difference (the
///   default; docs/formulation.md, "Continuity and density diffusion"). A curved
///   departure from hydrostatic, such as a pore pressure draining, is diffused at
///   delta h c_f: in a mixture a numerical conductivity.
/// Gradient: Antuono et al. (2012), also the linear part given by the two particles'
///   renormalised gradients of that departure (a pass of its own): a field that is
///   quadratic across the pair is not diffused, a particle-scale ripple is.
enum class DeltaCorrection { Hydrostatic, Gradient };
/// Arithmetic of a family of pair passes: water-water, soil-soil, soil-water
/// (docs/performance.md, "Precision").
enum class PairPrecision { Single, Double };
/// How a surcharge reaches the soil: as body forces on its top rows, or through a rigid
/// loading platen resting on it (docs/coupling.md, "Terzaghi consolidation").
enum class SurchargeMode { Rows, Platen };

/// True for the cases that have a soil phase.
inline bool has_soil(CaseKind k) {
    return k == CaseKind::ColumnCollapse || k == CaseKind::SoilLayer;
}

struct TankParams {
    double length = 0.30;      ///< inner length, m
    double height = 0.12;      ///< inner height (walls reach this high), m
    double water_depth = 0.08; ///< ambient water depth, m (0 = dry)
    /// No side walls: x is periodic with period `length` (soil_layer, hydrostatic_tank).
    XBoundary x_boundary = XBoundary::Walls;
    /// A head drop i per unit length along +x, applied as a body force i g on the water:
    /// what drives a flow through a periodic tank, where no pressure gradient can.
    double hydraulic_gradient = 0;
    /// beta: the floor's incline, as a tilted flume. The tank stays level in its own frame
    /// and gravity tilts instead, to g (sin beta, -cos beta): down the slope along +x for
    /// beta > 0 (a dry soil case only).
    double incline_deg = 0;
};

struct ColumnParams {
    double length = 0.06;  ///< m, against the left wall
    double height = 0.048; ///< m
    double base = 0;       ///< soil_layer: height of the layer's bottom above the floor, m
};

struct ResolutionParams {
    double dx = 0.00125;    ///< initial particle spacing, m
    double h_over_dx = 1.5; ///< kappa: h = kappa dx
    int wall_layers = 0;    ///< 0 = ceil(2h/dx), the minimum that completes the support
};

struct WaterParams {
    double density = 1000;                   ///< reference intrinsic density, kg/m^3
    double viscosity = 0.012;                ///< dynamic viscosity mu, Pa s
    double sound_speed = 10;                 ///< numerical sound speed c_f, m/s
    double gamma = 7;                        ///< Tait exponent
    double artificial_viscosity_alpha = 0.1; ///< Monaghan artificial viscosity alpha
    double artificial_viscosity_beta = 0.0;  ///< Monaghan artificial viscosity beta
    double delta = 0.1;                      ///< delta-SPH diffusion coefficient
    ViscousForm viscous_form = ViscousForm::VelocityGradient;
    ViscousStressTime viscous_stress_time = ViscousStressTime::Lagged;
    PairPrecision pair_precision = PairPrecision::Single;
    DeltaCorrection delta_correction = DeltaCorrection::Hydrostatic;
};

struct SoilParams {
    double density = 2700;          ///< true (intrinsic) density rho~_s, kg/m^3
    double youngs_modulus = 150e6;  ///< E, Pa
    double poisson_ratio = 0.3;     ///< nu
    double friction_angle_deg = 25; ///< theta
    double dilatancy_angle_deg = 0; ///< psi (non-associated flow)
    double cohesion = 0;            ///< c, Pa
    FlowRule flow_rule = FlowRule::NonAssociated;
    double volume_fraction = 0.55; ///< initial phi_s0
    double sound_speed = 215;      ///< c_s for AV, delta term and the time-step limit, m/s
    double artificial_viscosity_alpha = 0.1, artificial_viscosity_beta = 0.0, delta = 0.1;
    double k0 = 0;             ///< lateral earth pressure coefficient; 0 = 1 - sin(theta)
    double surcharge = 0;      ///< load on the top of the soil, Pa (a consolidation test's q)
    double surcharge_ramp = 0; ///< time over which the surcharge rises smoothly to q, s
    int surcharge_rows = 1;    ///< top rows of particles that share the surcharge
    SurchargeMode surcharge_mode = SurchargeMode::Rows;
    InitialStress initial_stress = InitialStress::Geostatic;
    /// Critical-state dilatancy (the paper's Eqs. (21) to (23)): tan psi = K3 (phi_s -
    /// phi_eq), per particle from its own phi_s, in place of the constant psi.
    DilatancyModel dilatancy_model = DilatancyModel::Constant;
    double critical_state_k3 = 4.09;
    double critical_state_phi_eq = 0.60;
    int stress_smoothing_every = 20; ///< stress regularisation every N steps; 0 = off
    SmoothingForm stress_smoothing = SmoothingForm::Linear;
    /// zeta of the hourglass control (mu_hg = zeta rho~_s phi_s0 c_s h); 0 = off
    double hourglass_viscosity = 0;
    SoilFloor floor = SoilFloor::Rough; ///< a rough bed
    /// delta of a Coulomb floor (soil.floor: rough): the floor's tangential traction on the
    /// soil is at most tan(delta) times its normal one. kNoFloorFriction (config `none`):
    /// no limit, the rough floor's no-slip.
    static constexpr double kNoFloorFriction = -1;
    double floor_friction_angle_deg = kNoFloorFriction;
    WallSlip side_walls = WallSlip::FreeSlip;
    /// the soil-soil rates and velocity-gradient passes (not with the hourglass control)
    PairPrecision pair_precision = PairPrecision::Single;

    /// True for a rough floor with a friction angle: a Coulomb interface.
    bool coulomb_floor() const {
        return floor == SoilFloor::Rough && floor_friction_angle_deg >= 0;
    }
    double lateral_coefficient() const;
    /// The fraction of the surcharge applied at time t: (1 - cos(pi t / t_r)) / 2 up to
    /// the ramp's end, so the load and its rate both start from zero (no acoustic shock).
    double surcharge_factor(double t) const;
};

enum class ConductivityModel { Constant, KozenyCarman };
/// How the paper's Eq. (19) turns the soil's kernel sum into phi_s at a water particle:
/// the plain summation, or divided by the soil's own kernel completeness inside the
/// soil, so that the sum's lattice error as the phases slide past each other cancels
/// (docs/coupling.md).
enum class VolumeFractionForm { Summation, Normalised };

/// Two-fluid coupling (docs/formulation.md, "Coupling"): volume fraction, pore-pressure
/// buoyancy and Darcy drag between the phases.
struct CouplingParams {
    int volume_fraction_reinit_every =
        20; ///< steps between re-initialisations of phi_f by Eq. (19)
    VolumeFractionForm volume_fraction_form = VolumeFractionForm::Summation;
    double volume_fraction_min = 0.2; ///< lower clamp of the water volume fraction
    ConductivityModel conductivity_model = ConductivityModel::Constant;
    double conductivity = 0.005;    ///< hydraulic conductivity k, m/s (constant model)
    double grain_diameter = 225e-6; ///< d of Kozeny-Carman (the paper's Eq. (24)), m
    /// storage of the soil-water pair arrays; their sums and the impulses stay double
    PairPrecision pair_precision = PairPrecision::Single;
};

struct WallParams {
    double repulsion_strength = 0.01; ///< D, m^2/s^2
    double repulsion_radius = 0;      ///< r0, m (0 = dx)
    WallSlip water_slip = WallSlip::NoSlip;
};

struct NumericsParams {
    double dt = 2.5e-6; ///< fixed time step of the soil (and of everything at substeps = 1), s
    /// Soil sub-steps of dt per water step (multi-rate stepping, docs/coupling.md): the
    /// water advances substeps dt per step; 1 is the single-rate scheme.
    int substeps = 1;
    double cfl = 0.3;      ///< acoustic Courant number on h: dt <= cfl h / (c + v_max)
    double gravity = 9.81; ///< its magnitude g; tank.incline_deg sets its direction
    /// The water's step, substeps dt: what one Simulation::step() advances, the step the
    /// run counts and a checkpoint's dt.
    double water_dt() const { return substeps * dt; }
};

struct SimulationParams {
    CaseKind kind = CaseKind::DamBreak;
    TankParams tank;
    ColumnParams column;
    ResolutionParams resolution;
    WaterParams water;
    SoilParams soil;
    CouplingParams coupling;
    WallParams walls;
    NumericsParams numerics;

    double h() const { return resolution.h_over_dx * resolution.dx; }
    double repulsion_radius() const {
        return walls.repulsion_radius > 0 ? walls.repulsion_radius : resolution.dx;
    }
    int wall_layers() const;
    /// Rows of a loading platen: ceil(2h / dx), a full kernel support above the soil's
    /// top row; 0 without one.
    int platen_rows() const;
    /// A wall particle's fixed volume: its lattice cell, dx^2 (Adami et al. 2012).
    double wall_particle_volume() const { return resolution.dx * resolution.dx; }
    /// True when both phases are present and interact.
    bool coupled() const { return has_soil(kind) && tank.water_depth > 0; }
    /// Gravity in the tank's frame, g (sin beta, -cos beta) with beta = tank.incline_deg:
    /// (0, -g) on a level floor, exactly.
    double gravity_x() const { return numerics.gravity * std::sin(incline_rad()); }
    double gravity_y() const { return -numerics.gravity * std::cos(incline_rad()); }
    double incline_rad() const { return tank.incline_deg * (M_PI / 180.0); }
    /// Density behind the soil's geostatic stress gradient at height y: rho~_s above the
    /// still water level (and in a dry tank), rho~_s - rho~_w below it (the water carries
    /// the rest through buoyancy).
    double soil_effective_density_at(double y) const {
        const bool under_water = tank.water_depth > 0 && y < tank.water_depth; // walls: y < 0
        return soil.density - (under_water ? water.density : 0.0);
    }
    /// The geostatic sigma~_yy at height y of soil whose top is at `top`: the weight of
    /// the soil above, submerged below the still water level and dry above it, so that
    /// a column standing out of the water starts in equilibrium too. On an incline, the
    /// weight's part normal to the floor, g cos beta.
    double geostatic_vertical_stress(double y, double top) const {
        const double level = std::min(std::max(tank.water_depth, y), top); // dry above, wet below
        const double g = -gravity_y();
        const double dry = soil.density * g;
        const double wet = (soil.density - water.density) * g;
        return -(dry * (top - level) + wet * (level - y));
    }
    /// The geostatic sigma~_xy of a slope (an infinite layer on the incline) at height y:
    /// -tan(beta) sigma~_yy, which carries the weight's part along the floor,
    /// g sin beta, down to the floor; zero on a level floor.
    double geostatic_shear_stress(double y, double top) const {
        if (tank.incline_deg == 0) return 0.0;
        return -std::tan(incline_rad()) * geostatic_vertical_stress(y, top);
    }
};

} // namespace mixsph
