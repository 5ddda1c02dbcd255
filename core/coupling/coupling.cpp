// The coupling's passes (docs/formulation.md "Coupling", docs/coupling.md): the water
// volume fraction (paper Eqs. (19), (20)), the pore-pressure gradient on the soil, and the implicit
// inter-phase drag (paper Eq. (17)). The soil-water sums run over the pair list
// (core/coupling/soil_water_pairs.hpp): each particle's sum is taken whole, in the list's fixed
// order, by one thread; a pair term is written once and read by both sides, never
// scatter-added (docs/formulation.md "Determinism").
#include "core/coupling/coupling.hpp"

#include <algorithm>
#include <cmath>

namespace mixsph {

namespace {
// Loops over the soil, the pairs and the water in contact with soil run on contiguous
// per-thread ranges (core/sph/thread_split.hpp: the lines stay with the core that wrote
// them, and the ranges follow the measured times); the loop over all the water for paper Eq. (19),
// whose work gathers where the soil is, is dynamic.
constexpr int kChunk = 256;

} // namespace

Coupling::Coupling(const SimulationParams& params, const CellGrid& grid,
                   const WendlandQuintic2D& kernel, std::size_t water_count, std::size_t soil_count,
                   const WallParticles& walls, const CellTable& wall_cells, StepTimings& timings)
    : params_(params), grid_(grid), kernel_(kernel), walls_(walls), wall_cells_(wall_cells),
      timings_(timings), gravity_(params.numerics.gravity) {
    wall_free_cell_.resize(static_cast<std::size_t>(grid_.num_cells()));
    for (int cy = 0; cy < grid_.ny; ++cy)
        for (int cx = 0; cx < grid_.nx; ++cx) // the row ranges depend only on the cell
            wall_free_cell_[static_cast<std::size_t>(cy * grid_.nx + cx)] =
                !wall_cells_
                     .rows_around(grid_, grid_.x0 + (cx + 0.5) * grid_.cell,
                                  grid_.y0 + (cy + 0.5) * grid_.cell)
                     .any();
    water_drag_.resize(water_count);
    soil_drag_.resize(soil_count);
    const CouplingParams& cp = params.coupling;
    conductivity_.kozeny_carman = cp.conductivity_model == ConductivityModel::KozenyCarman;
    conductivity_.k = cp.conductivity;
    conductivity_.kc_factor = cp.grain_diameter * cp.grain_diameter * params.water.density *
                              gravity_ / (150.0 * params.water.viscosity);
}

void Coupling::reserve_threads(int threads) {
    pair_split_.reserve(threads);
    contact_split_.reserve(threads);
}

void Coupling::particles_sorted() {
    pairs_current_ = false;
    stiffness_current_ = false;
}

bool Coupling::pairs_single() const {
    return params_.coupling.pair_precision == PairPrecision::Single;
}

void Coupling::volume_fraction_rate(const WaterForCoupling& water, const SoilForCoupling& soil) {
    const PassTimer pass(timings_, "volume_fraction_rate");
    if (!pairs_current_) pair_list(water, soil);
    pairs_single() ? volume_fraction_rate_with<float>(water, soil)
                   : volume_fraction_rate_with<double>(water, soil);
}

template <class Real>
void Coupling::volume_fraction_rate_with(const WaterForCoupling& water,
                                         const SoilForCoupling& soil) {
    // Paper Eq. (20) over the soil-water pairs: each pair's m_i F ((v_a - v_i) . r_ai) once, in a
    // soil-major loop that reads the pairs' geometry in one stream, then each water
    // particle's sum in water-major order. Water with no soil in its support keeps the
    // 0 the rates pass gave it.
    auto& wp = water.particles;
    const auto& s = soil.particles;
    const SoilWaterPairs& sw = pairs_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const int *soil_begin = sw.soil_begin.data(), *pair_water = sw.water.data();
    const int *water_begin = sw.water_begin.data(), *by_water = sw.by_water.data();
    const int* contact = sw.contact.data();
    const SoilWaterGeometry<Real>& g = sw.geometry<Real>();
    const Real *F = g.F.data(), *rx = g.rx.data(), *ry = g.ry.data();
    const double *wvx = water.vx.data(), *wvy = water.vy.data();
    Real* term = pair_scratch_.factors<Real>().term.data();
    const long ns = static_cast<long>(s.n), nc = static_cast<long>(sw.contact.size());
#pragma omp parallel
    {
        for (const long i : pair_split_.range(ns)) {
            const double mi = s.mass[i], vxi = soil.vx[i], vyi = soil.vy[i];
            for (int p = soil_begin[i]; p < soil_begin[i + 1]; ++p) {
                const long a = pair_water[p];
                // r_ai = -r_ia: (v_a - v_i) . r_ai = (v_i - v_a) . r_ia exactly
                term[p] = static_cast<Real>(mi * F[p] *
                                            ((vxi - wvx[a]) * rx[p] + (vyi - wvy[a]) * ry[p]));
            }
        }
#pragma omp barrier
        for (const long k : contact_split_.range(nc)) {
            const long a = contact[k];
            double sum = 0;
            for (int q = water_begin[a]; q < water_begin[a + 1]; ++q)
                sum += term[by_water[q]];
            wp.dphi[a] = -inv_rho_s * sum;
        }
    }
}

double Coupling::support_inside_tank(double x, double y, const RealColumn& wall_vol) const {
    // the walls are a fixed lattice of volume V0: what they take of the support at (x, y)
    // is sum_w V0 W; exactly 0 away from walls. Floored at 1/4 (a point deep in a corner).
    // Most points are in a cell with no wall particle in reach: the sum is empty there.
    if (wall_free_cell_[static_cast<std::size_t>(grid_.cell_of(x, y))]) return 1.0;
    const auto& w = walls_;
    const auto acc = gather(wall_cells_.rows_around(grid_, x, y),
                            KernelSumEval{kernel_, w.x.data(), w.y.data(), wall_vol.data(), x, y});
    return std::max(1.0 - acc.total(KernelSumEval::Total), 0.25);
}

void Coupling::reinitialise_volume_fraction(const WaterForCoupling& water,
                                            const SoilForCoupling& soil) {
    const PassTimer pass(timings_, "reinitialise_volume_fraction");
    // Paper Eq. (19) with the wall correction: near a wall the soil sum sees only the part of the
    // kernel support inside the tank, 1 - sum_w V0 W_aw (walls are a fixed lattice), so
    // the sum is divided by it. Away from walls the divisor is exactly 1.
    // Normalised form: divided instead by what the soil and the walls fill of the
    // support, sum_i V_i W_ai + sum_w V0 W_aw, once that is at least kInterior: a uniform
    // soil then gives its own phi_s wherever the water sits against its lattice. Below it
    // (the soil's edge, a dispersing front) the divisor stays kInterior, so the edge's
    // smooth fall to 0 is kept, 2% high at most, and continuous at the switch.
    constexpr double kInterior = 0.98;
    auto& wp = water.particles;
    const auto& s = soil.particles;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const double volume_fraction_min = params_.coupling.volume_fraction_min;
    const bool normalised = params_.coupling.volume_fraction_form == VolumeFractionForm::Normalised;
    if (normalised) {
        soil_volume_.resize(s.mass.size());
        const long ns = static_cast<long>(s.n);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < ns; ++i)
            soil_volume_[static_cast<std::size_t>(i)] = s.mass[i] / s.rho[i];
    }
    const long n = static_cast<long>(wp.n);
#pragma omp parallel for schedule(dynamic, kChunk)
    for (long a = 0; a < n; ++a) {
        const double xa = wp.x[a], ya = wp.y[a];
        const RowRanges rows = soil.cells.rows_around(grid_, xa, ya);
        const auto soil =
            gather(rows, KernelSumEval{kernel_, s.x.data(), s.y.data(), s.mass.data(), xa, ya});
        const double inside = support_inside_tank(xa, ya, water.wall_vol);
        double divisor = inside;
        if (normalised) {
            const auto filled = gather(
                rows, KernelSumEval{kernel_, s.x.data(), s.y.data(), soil_volume_.data(), xa, ya});
            divisor = std::max(filled.total(KernelSumEval::Total) + (1.0 - inside), kInterior);
        }
        const double phi_s = inv_rho_s * soil.total(KernelSumEval::Total) / divisor;
        wp.phi[a] = std::clamp(1.0 - phi_s, volume_fraction_min, 1.0);
    }
}

void Coupling::pore_pressure_gradient(const WaterForCoupling& water, const SoilForCoupling& soil) {
    const PassTimer pass(timings_, "pore_pressure_gradient");
    if (!pairs_current_) pair_list(water, soil);
    pairs_single() ? pore_pressure_gradient_with<float>(water, soil)
                   : pore_pressure_gradient_with<double>(water, soil);
}

template <class Real>
void Coupling::pore_pressure_gradient_with(const WaterForCoupling& water,
                                           const SoilForCoupling& soil) {
    // grad p at a soil particle in the difference form sum V_b (p_b - p*) grad W, p* the
    // Shepard pore pressure, over water (the pair list) and walls (whose Adami pressure
    // completes the support at the floor, so a hydrostatic field has its exact gradient
    // there too).
    auto& s = soil.particles;
    const auto& w = walls_;
    const SoilWaterPairs& sw = pairs_;
    const int *soil_begin = sw.soil_begin.data(), *pair_water = sw.water.data();
    const SoilWaterGeometry<Real>& g = sw.geometry<Real>();
    const Real *W = g.W.data(), *F = g.F.data(), *rx = g.rx.data(), *ry = g.ry.data();
    const double *vol = water.vol.data(), *p = water.p.data();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    {
        RowRangesByCell wall_rows(wall_cells_, grid_);
        const int* cell_of = soil.cells.keys.data();
        for (const long i : pair_split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            double a[PorePressureEval::kSums] = {}; // the sums of PorePressureEval, over the water
            for (int q = soil_begin[i]; q < soil_begin[i + 1]; ++q) {
                const long j = pair_water[q];
                add_pore_pressure_terms(vol[j], p[j], W[q], F[q], rx[q], ry[q],
                                        [&](int k, double v) { a[k] += v; });
            }
            const auto b =
                gather(wall_rows.around(cell_of[i], x, y),
                       PorePressureEval{kernel_, w.x.data(), w.y.data(), water.wall_vol.data(),
                                        water.wall_p.data(), x, y});
            const auto t = [&](int k) { return a[k] + b.total(k); };
            using Sum = PorePressureSum;
            const double sum_w = t(Sum::Weight);
            double gx = 0, gy = 0;
            if (a[Sum::Weight] > 1e-6) { // no water around: no pore pressure (a dry grain)
                const double p_star = t(Sum::PressureWeight) / sum_w;
                gx = t(Sum::PressureGradientX) - p_star * t(Sum::GradientX);
                gy = t(Sum::PressureGradientY) - p_star * t(Sum::GradientY);
            }
            s.gpx[i] = gx;
            s.gpy[i] = gy;
        }
    }
}

void Coupling::pair_list(const WaterForCoupling& water, const SoilForCoupling& soil) {
    const PassTimer pass(timings_, "soil_water_pair_list");
    // the pairs and the walls' share of each support: positions only, so once per drift
    auto& wp = water.particles;
    auto& s = soil.particles;
    pairs_.build(kernel_, grid_, s.x.data(), s.y.data(), soil.cells.keys.data(),
                 static_cast<long>(s.n), wp.x.data(), wp.y.data(), static_cast<long>(wp.n),
                 water.cells, pair_split_, params_.coupling.pair_precision);
    // Near a wall the kernel sums of the other phase miss the part of the support the
    // wall takes, s = 1 - sum_w V0 W (as for phi, paper Eq. (19)), and the drag would lose that
    // share: water would slip past a layer along the walls. Each weight is divided by
    // sqrt(s), so K_ai gains 1 / sqrt(s_a s_i), symmetric in the pair and exactly 1 away
    // from walls.
    const auto wall_share = [&](double x, double y) {
        return 1.0 / std::sqrt(support_inside_tank(x, y, water.wall_vol));
    };
    const long ns = static_cast<long>(s.n);
    const long nc = static_cast<long>(pairs_.contact.size());
    const int* contact = pairs_.contact.data();
#pragma omp parallel
    {
        for (const long i : pair_split_.range(ns))
            soil_drag_.share[i] = wall_share(s.x[i], s.y[i]);
        for (const long k : contact_split_.range(nc)) {
            const long a = contact[k];
            water_drag_.share[a] = wall_share(wp.x[a], wp.y[a]);
        }
    }
    pair_scratch_.resize(pairs_.size(), params_.coupling.pair_precision);
    pairs_current_ = true;
}

void Coupling::drag_stiffness(double tau, const WaterForCoupling& water,
                              const SoilForCoupling& soil) {
    if (!pairs_current_) pair_list(water, soil);
    const PassTimer pass(timings_, "drag_stiffness"); // the pair list timed on its own
    pairs_single() ? drag_stiffness_with<float>(tau, water, soil)
                   : drag_stiffness_with<double>(tau, water, soil);
}

template <class Real>
void Coupling::drag_stiffness_with(double tau, const WaterForCoupling& water,
                                   const SoilForCoupling& soil) {
    // Lambda_a = w_a sum_i w_i W_ai / m_a and its mirror for the soil, with w = C V for
    // water and V for soil (each times its wall share), so that K_ai = w_a w_i W_ai;
    // then each pair's relaxation factor and forcing lead, which depend on
    // lambda_ai = Lambda_a + Lambda_i.
    auto& wp = water.particles;
    auto& s = soil.particles;
    const SoilWaterPairs& sw = pairs_;
    const double rho_f = params_.water.density;
    const long ns = static_cast<long>(s.n), nc = static_cast<long>(sw.contact.size());
    const long np = static_cast<long>(sw.size());
    auto& dw = water_drag_;
    auto& ds = soil_drag_;
    const int *contact = sw.contact.data(), *pair_water = sw.water.data();
    const int *pair_soil = sw.soil.data(), *soil_begin = sw.soil_begin.data();
    const int *water_begin = sw.water_begin.data(), *by_water = sw.by_water.data();
    const Real* W = sw.geometry<Real>().W.data();
    const double *w_weight = dw.weight.data(), *w_lambda = dw.lambda.data();
    const double *w_decay = dw.decay.data(), *s_weight = ds.weight.data();
    const double *s_lambda = ds.lambda.data(), *s_decay = ds.decay.data();
    PairFactors<Real>& factors = pair_scratch_.factors<Real>();
    Real *relax = factors.relax.data(), *lead = factors.lead.data();
#pragma omp parallel
    {
        // only the water in contact is set: the pairs and the contact list, the only
        // readers, name no other water particle
        for (const long i : pair_split_.range(ns))
            ds.weight[i] = s.mass[i] / s.rho[i] * ds.share[i];
#pragma omp barrier
        for (const long k : contact_split_.range(nc)) {
            const long a = contact[k];
            const double phi = wp.phi[a];
            dw.weight[a] = drag_coefficient(phi, rho_f, gravity_, conductivity_(phi)) *
                           (wp.mass[a] / wp.rho[a]) * dw.share[a];
            double sum = 0;
            for (int q = water_begin[a]; q < water_begin[a + 1]; ++q) {
                const int p = by_water[q];
                sum += ds.weight[pair_soil[p]] * W[p];
            }
            dw.lambda[a] = dw.weight[a] * sum / wp.mass[a];
            dw.decay[a] = std::exp(-dw.lambda[a] * tau);
        }
#pragma omp barrier
        for (const long i : pair_split_.range(ns)) {
            double sum = 0;
            for (int p = soil_begin[i]; p < soil_begin[i + 1]; ++p)
                sum += dw.weight[pair_water[p]] * W[p];
            ds.lambda[i] = ds.weight[i] * sum / s.mass[i];
            ds.decay[i] = std::exp(-ds.lambda[i] * tau);
        }
#pragma omp barrier
        // simd: raw pointers and branch-free factors; GCC cannot prove the arrays distinct
        const ThreadSplit::Range part = pair_split_.range(np);
#pragma omp simd
        for (long p = part.first; p < part.last; ++p) {
            const long a = pair_water[p], i = pair_soil[p];
            const double K = (w_weight[a] * s_weight[i]) * W[p];
            const double lam = w_lambda[a] + s_lambda[i];
            relax[p] = static_cast<Real>(K * drag_relaxation(lam, tau, w_decay[a], s_decay[i]));
            lead[p] = static_cast<Real>(drag_forcing_lead(lam, tau, w_decay[a], s_decay[i]));
        }
    }
}

void Coupling::drag_step(double tau, DragPlacement placement, const WaterForCoupling& water,
                         const SoilForCoupling& soil, bool soil_step) {
    if (!stiffness_current_ || (soil_step && tau != stiffness_tau_)) {
        drag_stiffness(tau, water, soil);
        stiffness_tau_ = tau;
    }
    const PassTimer pass(timings_, "drag_step");
    pairs_single() ? drag_step_with<float>(tau, placement, water, soil)
                   : drag_step_with<double>(tau, placement, water, soil);
    pair_split_.rebalance();
    contact_split_.rebalance();
    // the drag that closes a step leaves a stiffness the next step's first drag may use;
    // inside a water step the positions move by a small part of a spacing between its
    // soil steps and the pairs stay listed until its sort: the stiffness holds for them
    stiffness_current_ = soil_step || placement == DragPlacement::AfterKick;
}

template <class Real>
void Coupling::drag_step_with(double tau, DragPlacement placement, const WaterForCoupling& water,
                              const SoilForCoupling& soil) {
    // Implicit Darcy drag over tau (docs/coupling.md): every pair's relative velocity is
    // relaxed with the exact exponential of its stiffness lambda_ai = Lambda_a + Lambda_i,
    // Lambda = sum K / m the particle's own. A two-body pair then relaxes exactly as the
    // analytic solution, a uniform mixture relaxes its mean relative velocity exactly, and
    // no k, however small, makes the step overshoot. Jacobi: all changes from the old
    // velocities.
    auto& wp = water.particles;
    auto& s = soil.particles;
    const bool predicted = placement == DragPlacement::OnPrediction;
    double* wvx = predicted ? water.vx.data() : wp.vx.data();
    double* wvy = predicted ? water.vy.data() : wp.vy.data();
    double* svx = predicted ? soil.vx.data() : s.vx.data();
    double* svy = predicted ? soil.vy.data() : s.vy.data();
    const double *wax = wp.ax.data(), *way = wp.ay.data(), *sax = s.ax.data(), *say = s.ay.data();
    // the rates' accelerations a lead the relative velocity (drag_forcing_lead); a kick
    // by a that already happened (the closing kick, or the prediction's) is taken back
    // out of it
    const double shift = placement == DragPlacement::BeforeKick ? 0.0 : tau;
    const SoilWaterPairs& sw = pairs_;
    const int *contact = sw.contact.data(), *pair_water = sw.water.data();
    const int *soil_begin = sw.soil_begin.data(), *water_begin = sw.water_begin.data();
    const int* by_water = sw.by_water.data();
    const PairFactors<Real>& factors = pair_scratch_.factors<Real>();
    const Real *relax = factors.relax.data(), *lead = factors.lead.data();
    double *jx = pair_scratch_.jx.data(), *jy = pair_scratch_.jy.data();
    const long ns = static_cast<long>(s.n), nc = static_cast<long>(sw.contact.size());
#pragma omp parallel
    {
        // Each pair's impulse J = f(lambda) K ((v_a + c a_a) - (v_i + c a_i)) once, from
        // the old velocities: the water particle receives -J, the soil particle +J. A soil
        // particle's change needs its own velocity and the water's, which this loop does
        // not change, so it is applied at once; the water's sums then read only the J.
        { // the two loops time the pair and contact splits for all the coupling passes
            const ThreadSplit::Busy busy(pair_split_);
            for (const long i : pair_split_.range(ns)) {
                const double vxi = svx[i], vyi = svy[i], axi = sax[i], ayi = say[i];
                double sx = 0, sy = 0;
                for (int p = soil_begin[i]; p < soil_begin[i + 1]; ++p) {
                    const long a = pair_water[p];
                    const double c = lead[p] - shift;
                    const double ux = (wvx[a] + c * wax[a]) - (vxi + c * axi);
                    const double uy = (wvy[a] + c * way[a]) - (vyi + c * ayi);
                    jx[p] = relax[p] * ux;
                    jy[p] = relax[p] * uy;
                    sx += jx[p];
                    sy += jy[p];
                }
                svx[i] += sx / s.mass[i];
                svy[i] += sy / s.mass[i];
            }
        }
#pragma omp barrier
        const ThreadSplit::Busy busy(contact_split_);
        for (const long k : contact_split_.range(nc)) {
            const long a = contact[k];
            double sx = 0, sy = 0;
            for (int q = water_begin[a]; q < water_begin[a + 1]; ++q) {
                sx += jx[by_water[q]];
                sy += jy[by_water[q]];
            }
            wvx[a] -= sx / wp.mass[a];
            wvy[a] -= sy / wp.mass[a];
        }
    }
}

} // namespace mixsph
