#pragma once
// Plain parameter structs: what core needs to build and advance a case. io/ fills
// them from YAML; core never sees a file.
#include <string>

namespace mixsph {

enum class CaseKind { DamBreak, HydrostaticTank, ColumnCollapse, SoilLayer };
enum class WallSlip { NoSlip, FreeSlip };

/// True for the cases that have a soil phase.
inline bool has_soil(CaseKind k) {
    return k == CaseKind::ColumnCollapse || k == CaseKind::SoilLayer;
}

struct TankParams {
    double length = 0.30;      ///< inner length, m
    double height = 0.12;      ///< inner height (walls reach this high), m
    double water_depth = 0.08; ///< ambient water depth, m (0 = dry)
};

struct ColumnParams {
    double length = 0.06;  ///< m, against the left wall
    double height = 0.048; ///< m
};

struct ResolutionParams {
    double dx = 0.00125;    ///< initial particle spacing, m
    double h_over_dx = 1.5; ///< kappa: h = kappa dx
    int wall_layers = 0;    ///< 0 = ceil(2h/dx), the minimum that completes the support
};

struct WaterParams {
    double density = 1000;    ///< reference intrinsic density, kg/m^3
    double viscosity = 0.012; ///< dynamic viscosity mu, Pa s
    double sound_speed = 10;  ///< numerical sound speed c_f, m/s
    double gamma = 7;         ///< Tait exponent
    double av_alpha = 0.1;    ///< Monaghan artificial viscosity alpha
    double av_beta = 0.0;     ///< Monaghan artificial viscosity beta
    double delta = 0.1;       ///< delta-SPH diffusion coefficient
};

struct SoilParams {
    double density = 2700;          ///< true (intrinsic) density rho~_s, kg/m^3
    double youngs_modulus = 150e6;  ///< E, Pa
    double poisson_ratio = 0.3;     ///< nu
    double friction_angle_deg = 25; ///< theta
    double dilatancy_angle_deg = 0; ///< psi (non-associated flow)
    double cohesion = 0;            ///< c, Pa
    bool associated = false;        ///< flow rule: associated (H = F) or not
    double volume_fraction = 0.55;  ///< initial phi_s0
    double sound_speed = 215;       ///< c_s for AV, delta term and the time-step limit, m/s
    double av_alpha = 0.1, av_beta = 0.0, delta = 0.1;
    double k0 = 0; ///< lateral earth pressure coefficient; 0 = 1 - sin(theta)
    int stress_smoothing_every =
        20; ///< Shepard regularisation of the stress every N steps; 0 = off
    WallSlip floor = WallSlip::NoSlip; ///< rough bed
    WallSlip side_walls = WallSlip::FreeSlip;

    double lateral_coefficient() const;
};

struct WallParams {
    double repulsion_strength = 0.01; ///< D, m^2/s^2
    double repulsion_radius = 0;      ///< r0, m (0 = dx)
    WallSlip water_slip = WallSlip::NoSlip;
};

struct NumericsParams {
    double dt = 2.5e-6; ///< fixed time step, s
    double cfl = 0.3;   ///< acoustic Courant number on h: dt <= cfl h / (c + v_max)
    double gravity = 9.81;
};

struct SimulationParams {
    CaseKind kind = CaseKind::DamBreak;
    TankParams tank;
    ColumnParams column;
    ResolutionParams resolution;
    WaterParams water;
    SoilParams soil;
    WallParams walls;
    NumericsParams numerics;

    double h() const { return resolution.h_over_dx * resolution.dx; }
    double repulsion_radius() const {
        return walls.repulsion_radius > 0 ? walls.repulsion_radius : resolution.dx;
    }
    int wall_layers() const;
    /// A wall particle's fixed volume: its lattice cell, dx^2 (Adami et al. 2012).
    double wall_particle_volume() const { return resolution.dx * resolution.dx; }
    /// Density behind the soil's geostatic stress gradient: rho~_s, or rho~_s - rho~_w
    /// when the soil is submerged (the water carries the rest through buoyancy).
    double soil_effective_density() const {
        return soil.density - (tank.water_depth > 0 ? water.density : 0.0);
    }
};

} // namespace mixsph
