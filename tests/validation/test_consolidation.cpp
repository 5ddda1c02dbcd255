// One-dimensional consolidation (Terzaghi; issue 4; configs/consolidation.yaml):
// a saturated column loaded through a rigid, frictionless, permeable platen, drained at
// the top only. The excess pore pressure at the base follows Terzaghi's series, with
// the compressible numerical water:
//   u(z, T_v) = B q sum_m (2 / M) sin(M z / H) exp(-M^2 T_v),  M = pi (2m + 1) / 2,
// z measured down from the drained top, B and c_v as in the config's header.
//
// Asserted from T_v = 0.05 to 1:
// - the base excess pore pressure within 0.05 B q of the series: 0.015 for the load's
//   10 ms rise (a series started half the rise later differs by that where it falls
//   fastest), 0.02 for the row-to-row ripple of the pore pressure (0.02 B q with no delta
//   term), 0.015 for the ringing after the rise (the base pressure swings by up to 0.02 B q
//   over 0.02-0.06 s). Measured: at most 0.045 B q (above the series at T_v 0.1-0.2,
//   below it at 0.85-1);
//   the series with c_v 6% larger and its origin moved by T_v = 0.03 comes within 0.022.
// - the degree of consolidation, U = 1 - mean u / (B q), from the pore pressure of the
//   water in the column within 0.05 of the series: the same 0.025 for the load's rise
//   (the series started half the rise later is 0.023 lower at T_v = 0.05) and 0.025
//   for the faster drainage late (the c_v 6% larger of the fit above moves U by up to
//   0.018). Measured: at most 0.029 (behind it at T_v = 0.1, 0.014-0.015 ahead late).
//   With the hydrostatic delta form at the same delta it drains twice as fast (base
//   pressure 0.60 B q at T_v = 0.2, series 0.77); with no delta a pressure ripple at the
//   soil's top (the water's zero-energy mode) put U up to 0.054 ahead.
// - the degree of consolidation from the settlement of a gauge, the top two rows:
//   (s - s_0) / (s_inf - s_0) within 0.05 of the series' degree of the column below the
//   gauge (what a point's settlement measures: the strain above it is not in it).
//   s_0 = (1 - B) q y_g / M' is the undrained settlement, s_inf = q y_g / M'. Two rows, an
//   even and an odd one, because the rows settle by alternating amounts (the soil's
//   zero-energy mode: the top row alone lagged the series by 0.10 at T_v = 0.05, the row
//   under it led). The same budget as U from the pressure. Measured: at most 0.037
//   (ahead of it at T_v = 0.9), 0.020 behind at T_v = 0.05.
// At dx = 2.5 mm two errors partly cancel: the summation's lattice error (Eq. (19)) drains the
// column fast, the coarse column's Darcy flux deficit slows it. At dx = 1.25 mm the config drains
// about 18% fast; the second test runs that column with the normalised summation,
// which removes the lattice error (docs/coupling.md, "The lattice error of the summation").
#include "../test_support.hpp"

#include "extract/consolidation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace mixsph;

namespace {

/// Mean height of the soil particles whose ids are in `ids`.
double mean_height(const SoilParticles& s, const std::set<std::int64_t>& ids) {
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < s.n; ++i)
        if (ids.count(s.id[i])) {
            sum += s.y[i];
            ++count;
        }
    return sum / count;
}

} // namespace

namespace {
/// Runs the column of configs/consolidation.yaml (with `sets`) to T_v = 1 and
/// checks, every 0.05 of T_v from 0.05: the base excess, U from the mean pore pressure,
/// and U from the settlement of the gauge, each within 0.05 of the series.
void follows_terzaghi_to_tv1(const std::vector<std::string>& sets) {
    const auto cc = test::shipped_config("consolidation.yaml", sets);
    const auto& p = cc.sim;
    ASSERT_EQ(p.soil.surcharge_mode, SurchargeMode::Platen);
    auto sim = test::make_simulation(p);
    const double H = p.column.height, dx = p.resolution.dx;
    const auto c = extract::TerzaghiColumn::of(p);
    const double Bq = c.B * c.surcharge;
    const double dt = p.numerics.water_dt(); // the step Simulation::step() takes

    // the gauge: the top two rows, by id (an even and an odd row, so that the rows'
    // alternating settlement, the soil's zero-energy mode, averages out), and the
    // settlements Terzaghi expects of it
    std::set<std::int64_t> gauge;
    double top = 0;
    const auto& s = sim->state().soil;
    for (std::size_t i = 0; i < s.n; ++i)
        top = std::max(top, s.y[i]);
    for (std::size_t i = 0; i < s.n; ++i)
        if (s.y[i] > top - 1.1 * dx) gauge.insert(s.id[i]);
    const double y_gauge = mean_height(s, gauge);
    const SoilParams& sp = p.soil;
    const double nu = sp.poisson_ratio;
    const double M_skeleton = sp.volume_fraction * sp.youngs_modulus * (1 - nu) /
                              ((1 + nu) * (1 - 2 * nu)); // M' = phi_s (K + 4G/3)
    const double s_inf = c.surcharge * y_gauge / M_skeleton;
    const double s_0 = (1 - c.B) * s_inf;

    long n = 0;
    int checked = 0;
    for (int k = 1; k <= 20; ++k) {
        const double Tv = 0.05 * k;
        const long until = std::lround(Tv * H * H / c.cv / dt);
        for (; n < until; ++n)
            ASSERT_TRUE(sim->step().ok()) << "step " << n;
        // the bottom two rows of water, each against the series at its own depth
        const auto& w = sim->state().water;
        double measured = 0, series = 0, mean = 0;
        int count = 0, in_column = 0;
        for (std::size_t a = 0; a < w.n; ++a) {
            const double u =
                sim->eos().pressure(w.rho[a] / w.phi[a]) - sim->hydrostatic_pressure(w.y[a]);
            if (w.y[a] < H) mean += u / Bq, ++in_column;
            if (w.y[a] >= 2 * dx) continue;
            measured += u / Bq;
            series += c.excess(H - w.y[a], Tv);
            ++count;
        }
        ASSERT_GT(count, 0);
        measured /= count;
        series /= count;
        mean /= in_column;
        const double settlement = y_gauge - mean_height(sim->state().soil, gauge);
        const double U = (settlement - s_0) / (s_inf - s_0);
        const double U_series = c.degree_below(H - y_gauge, Tv);
        std::printf("T_v %.2f: base excess %.3f B q (series %.3f), U from pressure %.3f "
                    "(series %.3f), from settlement %.3f (series %.3f)\n",
                    Tv, measured, series, 1 - mean, c.degree(Tv), U, U_series);
        EXPECT_NEAR(measured, series, 0.05) << "T_v " << Tv;
        EXPECT_NEAR(1 - mean, c.degree(Tv), 0.05) << "T_v " << Tv;
        EXPECT_NEAR(U, U_series, 0.05) << "T_v " << Tv;
        ++checked;
    }
    EXPECT_EQ(checked, 20);
}

} // namespace

TEST(Consolidation, BasePressureAndSettlementFollowTerzaghiToTv1) {
    follows_terzaghi_to_tv1({});
}

// The same with the soil and its platen sub-stepped inside the water's step (auto: 2 soil
// steps of the config's dt in each water step, the water's acoustic limit at c_f = 50 m/s)
TEST(Consolidation, MultiRateFollowsTerzaghiToTv1) {
    follows_terzaghi_to_tv1({"numerics.substeps=auto"});
}

// The same column at half the spacing with the normalised summation and no soil delta
// term (docs/coupling.md, "The lattice error of the summation"): with the config's summation it
// drains about 18% fast here (base up to 0.076 B q below the series), the water reading
// half the soil's compaction as it slides past the soil's lattice. Measured with the
// normalised form: base within 0.039 B q (below the series at T_v = 0.05, above it at
// 0.15-0.45), U from the pressure within 0.020, from the settlement within 0.015. About
// 6 minutes on one core.
TEST(Consolidation, FineColumnWithTheNormalisedVolumeFractionFollowsTerzaghiToTv1) {
    follows_terzaghi_to_tv1({"resolution.dx=0.00125", "numerics.dt=5e-6",
                             "coupling.volume_fraction_form=normalised", "soil.delta=0"});
}

// The platen on its own: the Terzaghi column without water, the load raised over 50 ms
// (6 periods of the column's elastic wave; over 10 ms the dry column rings by 7% for
// longer than 0.3 s). The skeleton carries all of the load at once, so every row's
// vertical stress is the load plus the weight above it, and the top settles by
// q z_top / M'. Asserted at 0.15 s: every row's stress within 3% of that (the tolerance
// of the dry geostatic layer: on a lattice the SPH stress divergence transmits a force
// with a stress 1-2% off; measured +0.9 to +2.8%) and the settlement within 5% of
// q z_top / M' (measured 1.1%).
TEST(Platen, DryLayerCarriesTheLoadAndSettlesAsItsModulusSays) {
    // a dry layer under the platen is a plain soil_layer: case consolidation needs water
    const auto cc =
        test::shipped_config("consolidation.yaml",
                             {"case=soil_layer", "tank.water_depth=0", "soil.surcharge_ramp=0.05"});
    const auto& p = cc.sim;
    auto sim = test::make_simulation(p);
    const double dx = p.resolution.dx, q = p.soil.surcharge;
    const auto& s0 = sim->state().soil;
    double top = 0;
    for (std::size_t i = 0; i < s0.n; ++i)
        top = std::max(top, s0.y[i]);
    std::set<std::int64_t> top_row;
    for (std::size_t i = 0; i < s0.n; ++i)
        if (s0.y[i] > top - 0.1 * dx) top_row.insert(s0.id[i]);
    const double y_top = mean_height(s0, top_row);
    const long steps = std::lround(0.15 / p.numerics.dt);
    for (long n = 0; n < steps; ++n)
        ASSERT_TRUE(sim->step().ok()) << "step " << n;
    const auto& s = sim->state().soil;
    const SoilParams& sp = p.soil;
    const double nu = sp.poisson_ratio;
    const double M_skeleton =
        sp.volume_fraction * sp.youngs_modulus * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    const double weight = sp.volume_fraction * sp.density * p.numerics.gravity;
    for (int row = 0; row < 20; ++row) {
        double stress = 0, depth = 0;
        int count = 0;
        for (std::size_t i = 0; i < s.n; ++i) {
            if (std::fabs(s.y[i] - (row + 0.5) * dx) > 0.4 * dx) continue;
            stress += sp.volume_fraction * s.syy[i];
            depth += p.column.height - s.y[i];
            ++count;
        }
        ASSERT_GT(count, 0) << "row " << row;
        const double expected = -(q + weight * depth / count);
        EXPECT_NEAR(stress / count, expected, 0.03 * q) << "row " << row;
    }
    const double settlement = y_top - mean_height(s, top_row);
    const double expected_settlement = q * y_top / M_skeleton;
    std::printf("top row settles %.1f um (q z / M' = %.1f um)\n", settlement * 1e6,
                expected_settlement * 1e6);
    EXPECT_NEAR(settlement, expected_settlement, 0.05 * expected_settlement);
}
