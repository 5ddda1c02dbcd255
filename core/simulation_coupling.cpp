// The coupling passes of Simulation (FORMULATION.md §5, docs/coupling.md): the water
// volume fraction (P-19, P-20), the pore-pressure gradient on the soil, and the implicit
// inter-phase drag (P-17). The soil-water sums run over the pair list
// (core/soil_water_pairs.hpp): each particle's sum is taken whole, in the list's fixed
// order, by one thread; a pair term is written once and read by both sides, never
// scatter-added (§8).
#include "core/coupling_terms.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace mixsph {

namespace {
// Loops over the soil, the pairs and the water in contact with soil run on contiguous
// per-thread ranges (core/thread_split.hpp: the lines stay with the core that wrote
// them, and the ranges follow the measured times); the loop over all the water for P-19,
// whose work gathers where the soil is, is dynamic.
constexpr int kChunk = 256;

} // namespace

bool Simulation::coupling_pairs_single() const {
    return params_.coupling.pair_precision == PairPrecision::Single;
}

void Simulation::volume_fraction_rate() {
    const PassTimer pass(timings_, "volume_fraction_rate");
    if (!soil_water_pairs_current_) soil_water_pair_list();
    coupling_pairs_single() ? volume_fraction_rate_with<float>()
                            : volume_fraction_rate_with<double>();
}

template <class Real> void Simulation::volume_fraction_rate_with() {
    // P-20 over the soil-water pairs: each pair's m_i F ((v_a - v_i) . r_ai) once, in a
    // soil-major loop that reads the pairs' geometry in one stream, then each water
    // particle's sum in water-major order. Water with no soil in its support keeps the
    // 0 the rates pass gave it.
    auto& wp = state_.water;
    const auto& s = state_.soil;
    const SoilWaterPairs& sw = soil_water_pairs_;
    const double inv_rho_s = 1.0 / params_.soil.density;
    const int *soil_begin = sw.soil_begin.data(), *pair_water = sw.water.data();
    const int *water_begin = sw.water_begin.data(), *by_water = sw.by_water.data();
    const int* contact = sw.contact.data();
    const SoilWaterGeometry<Real>& g = sw.geometry<Real>();
    const Real *F = g.F.data(), *rx = g.rx.data(), *ry = g.ry.data();
    const double *wvx = wsc_.vx.data(), *wvy = wsc_.vy.data();
    Real* term = pair_scratch_.factors<Real>().term.data();
    const long ns = static_cast<long>(s.n), nc = static_cast<long>(sw.contact.size());
#pragma omp parallel
    {
        for (const long i : pair_split_.range(ns)) {
            const double mi = s.mass[i], vxi = ssc_.vx[i], vyi = ssc_.vy[i];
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

double Simulation::support_inside_tank(double x, double y) const {
    // the walls are a fixed lattice of volume V0: what they take of the support at (x, y)
    // is sum_w V0 W; exactly 0 away from walls. Floored at 1/4 (a point deep in a corner).
    // Most points are in a cell with no wall particle in reach: the sum is empty there.
    if (wall_free_cell_[static_cast<std::size_t>(grid_.cell_of(x, y))]) return 1.0;
    const auto& w = state_.walls;
    const auto acc = gather(wall_cells_.rows_around(grid_, x, y),
                            KernelSumEval{kernel_, w.x.data(), w.y.data(), wlsc_.vol.data(), x, y});
    return std::max(1.0 - acc.total(0), 0.25);
}

void Simulation::reinitialise_volume_fraction() {
    const PassTimer pass(timings_, "reinitialise_volume_fraction");
    // P-19 with the wall correction: near a wall the soil sum sees only the part of the
    // kernel support inside the tank, 1 - sum_w V0 W_aw (walls are a fixed lattice), so
    // the sum is divided by it. Away from walls the divisor is exactly 1.
    // Normalised form: divided instead by what the soil and the walls fill of the
    // support, sum_i V_i W_ai + sum_w V0 W_aw, once that is at least kInterior: a uniform
    // soil then gives its own phi_s wherever the water sits against its lattice. Below it
    // (the soil's edge, a dispersing front) the divisor stays kInterior, so the edge's
    // smooth fall to 0 is kept, 2% high at most, and continuous at the switch.
    constexpr double kInterior = 0.98;
    auto& wp = state_.water;
    const auto& s = state_.soil;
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
        const RowRanges rows = soil_cells_.rows_around(grid_, xa, ya);
        const auto soil =
            gather(rows, KernelSumEval{kernel_, s.x.data(), s.y.data(), s.mass.data(), xa, ya});
        const double inside = support_inside_tank(xa, ya);
        double divisor = inside;
        if (normalised) {
            const auto filled = gather(
                rows, KernelSumEval{kernel_, s.x.data(), s.y.data(), soil_volume_.data(), xa, ya});
            divisor = std::max(filled.total(0) + (1.0 - inside), kInterior);
        }
        const double phi_s = inv_rho_s * soil.total(0) / divisor;
        wp.phi[a] = std::clamp(1.0 - phi_s, volume_fraction_min, 1.0);
    }
}

void Simulation::initial_mixture() {
    // Fresh start (FORMULATION.md §3, §6): phi_a from P-19, then the hydrostatic partial
    // density phi_a rho~^H(y) and the mass that goes with the lattice volume dx^2.
    auto& wp = state_.water;
    reinitialise_volume_fraction();
    const double v0 = params_.resolution.dx * params_.resolution.dx;
    for (std::size_t a = 0; a < wp.n; ++a) {
        wp.rho[a] = wp.phi[a] * hydrostatic_density(wp.y[a]);
        wp.mass[a] = wp.rho[a] * v0;
        wp.dphi[a] = 0.0;
    }
}

void Simulation::pore_pressure_gradient() {
    const PassTimer pass(timings_, "pore_pressure_gradient");
    if (!soil_water_pairs_current_) soil_water_pair_list();
    coupling_pairs_single() ? pore_pressure_gradient_with<float>()
                            : pore_pressure_gradient_with<double>();
}

template <class Real> void Simulation::pore_pressure_gradient_with() {
    // grad p at a soil particle in the difference form sum V_b (p_b - p*) grad W, p* the
    // Shepard pore pressure, over water (the pair list) and walls (whose Adami pressure
    // completes the support at the floor, so a hydrostatic field has its exact gradient
    // there too).
    const auto& s = state_.soil;
    const auto& w = state_.walls;
    const SoilWaterPairs& sw = soil_water_pairs_;
    const int *soil_begin = sw.soil_begin.data(), *pair_water = sw.water.data();
    const SoilWaterGeometry<Real>& g = sw.geometry<Real>();
    const Real *W = g.W.data(), *F = g.F.data(), *rx = g.rx.data(), *ry = g.ry.data();
    const double *vol = wsc_.vol.data(), *p = wsc_.p.data();
    const long n = static_cast<long>(s.n);
#pragma omp parallel
    {
        RowRangesByCell wall_rows(wall_cells_, grid_);
        const int* cell_of = soil_cells_.keys.data();
        for (const long i : pair_split_.range(n)) {
            const double x = s.x[i], y = s.y[i];
            double a[PorePressureEval::kSums] = {}; // the sums of PorePressureEval, over the water
            for (int q = soil_begin[i]; q < soil_begin[i + 1]; ++q) {
                const long j = pair_water[q];
                add_pore_pressure_terms(vol[j], p[j], W[q], F[q], rx[q], ry[q],
                                        [&](int k, double v) { a[k] += v; });
            }
            const auto b = gather(wall_rows.around(cell_of[i], x, y),
                                  PorePressureEval{kernel_, w.x.data(), w.y.data(),
                                                   wlsc_.vol.data(), wlsc_.p.data(), x, y});
            const auto t = [&](int k) { return a[k] + b.total(k); };
            const double sum_w = t(0);
            double gx = 0, gy = 0;
            if (a[0] > 1e-6) { // no water around: no pore pressure (a dry grain)
                const double p_star = t(1) / sum_w;
                gx = t(2) - p_star * t(4);
                gy = t(3) - p_star * t(5);
            }
            ssc_.gpx[i] = gx;
            ssc_.gpy[i] = gy;
        }
    }
}

void Simulation::soil_water_pair_list() {
    const PassTimer pass(timings_, "soil_water_pair_list");
    // the pairs and the walls' share of each support: positions only, so once per drift
    auto& wp = state_.water;
    auto& s = state_.soil;
    soil_water_pairs_.build(kernel_, grid_, s.x.data(), s.y.data(), soil_cells_.keys.data(),
                            static_cast<long>(s.n), wp.x.data(), wp.y.data(),
                            static_cast<long>(wp.n), water_cells_, pair_split_,
                            params_.coupling.pair_precision);
    // Near a wall the kernel sums of the other phase miss the part of the support the
    // wall takes, s = 1 - sum_w V0 W (as for phi, P-19), and the drag would lose that
    // share: water would slip past a layer along the walls. Each weight is divided by
    // sqrt(s), so K_ai gains 1 / sqrt(s_a s_i), symmetric in the pair and exactly 1 away
    // from walls.
    const auto wall_share = [&](double x, double y) {
        return 1.0 / std::sqrt(support_inside_tank(x, y));
    };
    const long ns = static_cast<long>(s.n);
    const long nc = static_cast<long>(soil_water_pairs_.contact.size());
    const int* contact = soil_water_pairs_.contact.data();
#pragma omp parallel
    {
        for (const long i : pair_split_.range(ns))
            soil_drag_.share[i] = wall_share(s.x[i], s.y[i]);
        for (const long k : contact_split_.range(nc)) {
            const long a = contact[k];
            water_drag_.share[a] = wall_share(wp.x[a], wp.y[a]);
        }
    }
    pair_scratch_.resize(soil_water_pairs_.size(), params_.coupling.pair_precision);
    soil_water_pairs_current_ = true;
}

void Simulation::drag_stiffness(double tau) {
    if (!soil_water_pairs_current_) soil_water_pair_list();
    const PassTimer pass(timings_, "drag_stiffness"); // the pair list timed on its own
    coupling_pairs_single() ? drag_stiffness_with<float>(tau) : drag_stiffness_with<double>(tau);
}

template <class Real> void Simulation::drag_stiffness_with(double tau) {
    // Lambda_a = w_a sum_i w_i W_ai / m_a and its mirror for the soil, with w = C V for
    // water and V for soil (each times its wall share), so that K_ai = w_a w_i W_ai;
    // then each pair's relaxation factor and forcing lead, which depend on
    // lambda_ai = Lambda_a + Lambda_i.
    auto& wp = state_.water;
    auto& s = state_.soil;
    const SoilWaterPairs& sw = soil_water_pairs_;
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

void Simulation::drag_step(double tau, DragPlacement placement) {
    if (!drag_stiffness_current_) drag_stiffness(tau);
    const PassTimer pass(timings_, "drag_step");
    coupling_pairs_single() ? drag_step_with<float>(tau, placement)
                            : drag_step_with<double>(tau, placement);
    pair_split_.rebalance();
    contact_split_.rebalance();
}

template <class Real> void Simulation::drag_step_with(double tau, DragPlacement placement) {
    // Implicit Darcy drag over tau (docs/coupling.md): every pair's relative velocity is
    // relaxed with the exact exponential of its stiffness lambda_ai = Lambda_a + Lambda_i,
    // Lambda = sum K / m the particle's own. A two-body pair then relaxes exactly as the
    // analytic solution, a uniform mixture relaxes its mean relative velocity exactly, and
    // no k, however small, makes the step overshoot. Jacobi: all changes from the old
    // velocities.
    auto& wp = state_.water;
    auto& s = state_.soil;
    const bool predicted = placement == DragPlacement::OnPrediction;
    double* wvx = predicted ? wsc_.vx.data() : wp.vx.data();
    double* wvy = predicted ? wsc_.vy.data() : wp.vy.data();
    double* svx = predicted ? ssc_.vx.data() : s.vx.data();
    double* svy = predicted ? ssc_.vy.data() : s.vy.data();
    const double *wax = wp.ax.data(), *way = wp.ay.data(), *sax = s.ax.data(), *say = s.ay.data();
    // the rates' accelerations a lead the relative velocity (drag_forcing_lead); a kick
    // by a that already happened (the closing kick, or the prediction's) is taken back
    // out of it
    const double shift = placement == DragPlacement::BeforeKick ? 0.0 : tau;
    const SoilWaterPairs& sw = soil_water_pairs_;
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
