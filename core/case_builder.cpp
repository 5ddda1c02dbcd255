#include "core/case_builder.hpp"

#include "core/water/equation_of_state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mixsph {

double SoilParams::lateral_coefficient() const {
    return k0 > 0 ? k0 : 1.0 - std::sin(friction_angle_deg * M_PI / 180.0);
}

double SoilParams::surcharge_factor(double t) const {
    if (t >= surcharge_ramp) return 1.0;
    return 0.5 * (1.0 - std::cos(M_PI * t / surcharge_ramp));
}

int SimulationParams::wall_layers() const {
    if (resolution.wall_layers > 0) return resolution.wall_layers;
    return static_cast<int>(std::ceil(2.0 * h() / resolution.dx - 1e-9));
}

int SimulationParams::platen_rows() const {
    if (soil.surcharge_mode != SurchargeMode::Platen) return 0;
    return static_cast<int>(std::ceil(2.0 * h() / resolution.dx - 1e-9));
}

double reference_water_surface(const SimulationParams& p) {
    switch (p.kind) {
    case CaseKind::DamBreak:
        return std::max(p.column.height, p.tank.water_depth);
    case CaseKind::HydrostaticTank:
    case CaseKind::ColumnCollapse:
    case CaseKind::SoilLayer:
        return p.tank.water_depth;
    }
    return p.tank.water_depth;
}

CellGrid domain_grid(const SimulationParams& p) {
    const double wall = p.wall_layers() * p.resolution.dx;
    const double margin = 2.0 * p.h();
    if (p.tank.x_boundary == XBoundary::Periodic)
        return CellGrid::periodic_in_x(p.tank.length, -wall - margin, p.tank.height + margin,
                                       2.0 * p.h() / kReach);
    return CellGrid(-wall - margin, -wall - margin, p.tank.length + wall + margin,
                    p.tank.height + margin, 2.0 * p.h() / kReach);
}

namespace {

struct Point {
    double x, y;
};

/// Lattice points at ((i + 1/2) dx, (j + 1/2) dx) inside [x0, x1) x [y0, y1).
void lattice(double x0, double x1, double y0, double y1, double dx, std::vector<Point>& out) {
    const long i0 = std::lround(x0 / dx), i1 = std::lround(x1 / dx);
    const long j0 = std::lround(y0 / dx), j1 = std::lround(y1 / dx);
    for (long j = j0; j < j1; ++j)
        for (long i = i0; i < i1; ++i)
            out.push_back({(i + 0.5) * dx, (j + 0.5) * dx});
}

void build_walls(const SimulationParams& p, WallParticles& w) {
    const double dx = p.resolution.dx;
    const int layers = p.wall_layers();
    const double L = p.tank.length, H = p.tank.height;
    const double t = layers * dx;
    std::vector<Point> pts;
    if (p.tank.x_boundary == XBoundary::Periodic) {
        lattice(0.0, L, -t, 0.0, dx, pts); // the floor only, itself periodic
    } else {
        lattice(-t, L + t, -t, 0.0, dx, pts); // floor, corners included
        lattice(-t, 0.0, 0.0, H, dx, pts);    // left wall
        lattice(L, L + t, 0.0, H, dx, pts);   // right wall
    }
    w.resize(pts.size());
    const double m = p.water.density * dx * dx;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        w.x[k] = pts[k].x;
        w.y[k] = pts[k].y;
        w.mass[k] = m;
        // outward normal: away from the fluid region [0, L] x [0, inf)
        const double ox = pts[k].x < 0 ? -1.0 : (pts[k].x > L ? 1.0 : 0.0);
        const double oy = pts[k].y < 0 ? -1.0 : 0.0;
        const double norm = std::sqrt(ox * ox + oy * oy);
        w.nx_out[k] = ox / norm;
        w.ny_out[k] = oy / norm;
        w.id[k] = static_cast<std::int64_t>(k);
    }
}

struct WaterBody {
    double x0, x1, y0, y1; ///< extent
    double surface;        ///< its still surface height, for the hydrostatic pressure
};

void build_water(const SimulationParams& p, const std::vector<WaterBody>& bodies,
                 WaterParticles& wp) {
    const double dx = p.resolution.dx;
    const TaitEOS eos(p.water.density, p.water.sound_speed, p.water.gamma);
    std::vector<Point> pts;
    std::vector<double> surface;
    for (const auto& b : bodies) {
        const std::size_t before = pts.size();
        lattice(b.x0, b.x1, b.y0, b.y1, dx, pts);
        surface.insert(surface.end(), pts.size() - before, b.surface);
    }
    wp.resize(pts.size());
    for (std::size_t a = 0; a < pts.size(); ++a) {
        wp.x[a] = pts[a].x;
        wp.y[a] = pts[a].y;
        wp.vx[a] = wp.vy[a] = 0.0;
        wp.phi[a] = 1.0;
        const double p_h = p.water.density * p.numerics.gravity * (surface[a] - pts[a].y);
        wp.rho[a] = wp.phi[a] * eos.density(p_h);
        wp.mass[a] = wp.rho[a] * dx * dx;
        wp.ax[a] = wp.ay[a] = wp.drho[a] = wp.dphi[a] = 0.0;
        wp.id[a] = static_cast<std::int64_t>(a);
    }
}

/// Soil on the lattice in [x0, x1) x [y0, y0 + height), at rest under its own weight:
/// sigma~_yy = -(rho~_s - rho~_w) g (top - y) under water (docs/formulation.md "Walls and initial
/// state"), the dry rho~_s g above the still water level, sigma~_xx = sigma~_zz = K0 sigma~_yy;
/// on an incline g cos beta in place of g, and sigma~_xy = -tan(beta) sigma~_yy;
/// partial density phi_s0 rho~_s, m = rho dx^2.
void build_soil(const SimulationParams& p, double x0, double x1, double y0, double height,
                SoilParticles& s) {
    const double dx = p.resolution.dx;
    std::vector<Point> pts;
    lattice(x0, x1, y0, y0 + height, dx, pts);
    s.resize(pts.size());
    const auto& sp = p.soil;
    const double K0 = sp.lateral_coefficient();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        s.x[i] = pts[i].x;
        s.y[i] = pts[i].y;
        s.vx[i] = s.vy[i] = 0.0;
        s.rho[i] = sp.volume_fraction * sp.density;
        s.mass[i] = s.rho[i] * dx * dx;
        const bool geostatic = sp.initial_stress == InitialStress::Geostatic;
        s.syy[i] = geostatic ? p.geostatic_vertical_stress(pts[i].y, y0 + height) : 0.0;
        s.sxx[i] = s.szz[i] = K0 * s.syy[i];
        s.sxy[i] = geostatic ? p.geostatic_shear_stress(pts[i].y, y0 + height) : 0.0;
        s.eps_p[i] = 0.0;
        // a surcharge q shared by the top N rows: force q dx / N per particle (per unit
        // depth). Carried by one row, the load is a stress jump of q over one spacing,
        // which the top rows do not hold (docs/coupling.md)
        const int rows = sp.surcharge_rows;
        const bool top =
            sp.surcharge_mode == SurchargeMode::Rows && y0 + height - pts[i].y < rows * dx;
        s.load_ay[i] = top ? -sp.surcharge / (s.rho[i] * dx * rows) : 0.0;
        s.ax[i] = s.ay[i] = s.drho[i] = s.dsxx[i] = s.dsyy[i] = s.dsxy[i] = s.dszz[i] =
            s.deps_p[i] = 0.0;
        s.id[i] = static_cast<std::int64_t>(i);
    }
}

/// The loading platen on the layer's top (soil.surcharge_mode: platen): the soil's
/// lattice continued upwards for platen_rows() rows, each particle of the soil's mass.
void build_platen(const SimulationParams& p, double top, PlatenParticles& pl) {
    const double dx = p.resolution.dx;
    std::vector<Point> pts;
    lattice(0.0, p.tank.length, top, top + p.platen_rows() * dx, dx, pts);
    pl.resize(pts.size());
    const double mass = p.soil.volume_fraction * p.soil.density * dx * dx;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        pl.x[i] = pts[i].x;
        pl.y[i] = pts[i].y;
        pl.vx[i] = pl.vy[i] = pl.ax[i] = pl.ay[i] = 0.0;
        pl.mass[i] = mass;
        pl.id[i] = static_cast<std::int64_t>(i);
    }
}

} // namespace

SimulationState build_case(const SimulationParams& p) {
    SimulationState s;
    build_walls(p, s.walls);
    std::vector<WaterBody> bodies;
    const double L = p.tank.length, d = p.tank.water_depth;
    switch (p.kind) {
    case CaseKind::DamBreak: {
        const double a = p.column.length, hc = p.column.height;
        if (d >= hc) { // column fully submerged: one still body
            bodies.push_back({0.0, L, 0.0, d, d});
        } else {
            bodies.push_back({0.0, a, 0.0, hc, hc});
            if (d > 0) bodies.push_back({a, L, 0.0, d, d}); // wet bed
        }
        break;
    }
    case CaseKind::HydrostaticTank:
        bodies.push_back({0.0, L, 0.0, d, d});
        break;
    case CaseKind::ColumnCollapse:
        build_soil(p, 0.0, p.column.length, 0.0, p.column.height, s.soil);
        // the water fills the tank, the column's pores included: a mixture there, whose
        // volume fraction and partial density Simulation::prepare derives (paper Eq. (19))
        if (d > 0) bodies.push_back({0.0, L, 0.0, d, d});
        break;
    case CaseKind::SoilLayer:
        build_soil(p, 0.0, L, p.column.base, p.column.height, s.soil);
        if (p.platen_rows() > 0) build_platen(p, p.column.base + p.column.height, s.platen);
        if (d > 0) bodies.push_back({0.0, L, 0.0, d, d});
        break;
    }
    build_water(p, bodies, s.water);
    return s;
}

double estimated_particle_count(const SimulationParams& p) {
    const double dx = p.resolution.dx;
    if (!(dx > 0)) return 0;
    const double L = p.tank.length, H = p.tank.height;
    double area = L * p.tank.water_depth; // the ambient water (the dam break's wet bed)
    switch (p.kind) {
    case CaseKind::DamBreak:
    case CaseKind::ColumnCollapse:
        area += p.column.length * p.column.height;
        break;
    case CaseKind::SoilLayer:
        area += L * p.column.height;
        break;
    case CaseKind::HydrostaticTank:
        break;
    }
    const double wall = p.wall_layers() * dx;
    area += (L + 2 * wall) * wall + 2 * H * wall + L * p.platen_rows() * dx;
    // each region rounds to whole rows and columns of the lattice: a margin for that
    return 1.05 * area / (dx * dx) + 2 * (L + 2 * H) / dx;
}

} // namespace mixsph
