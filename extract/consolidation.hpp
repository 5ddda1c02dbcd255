#pragma once
// One-dimensional consolidation (Terzaghi) of a loaded soil column drained at the top:
// the analytic series with the compressible numerical water, and what a run's frames
// say beside it (`mixsph extract consolidation`, docs/tools.md).
#include "core/params.hpp"
#include "extract/run_reader.hpp"

#include <string>

namespace mixsph::extract {

/// Terzaghi's column for a case's parameters: skeleton M' = phi_s (K + 4G/3) (the
/// partial stress is the effective stress), water K_w = rho~_w c_f^2, so
/// B = 1 / (1 + phi_f M' / K_w) and c_v = (k / gamma_w) / (1 / M' + phi_f / K_w).
struct TerzaghiColumn {
    double height = 0;    ///< H, the drainage path, m
    double surcharge = 0; ///< q, Pa
    double B = 0;         ///< share of q the pore water takes at once
    double cv = 0;        ///< coefficient of consolidation, m^2/s

    static TerzaghiColumn of(const SimulationParams& p);
    double time_factor(double t) const { return cv * t / (height * height); }
    /// u / (B q) at depth z below the drained top.
    double excess(double z, double Tv) const;
    /// Degree of consolidation U = 1 - mean u / (B q).
    double degree(double Tv) const { return degree_below(0, Tv); }
    /// The same over the part of the column below depth z: 1 - mean u / (B q) over
    /// (z, H), what the settlement of a point at depth z measures.
    double degree_below(double z, double Tv) const;
};

/// CSV per frame: time, T_v, the base excess pore pressure (the bottom two rows of
/// water) over B q and the series at the same particles, the column's mean excess over
/// B q and 1 - U. ExtractError if the run has no soil or no surcharge.
std::string consolidation_csv(const RunFrames& r);

} // namespace mixsph::extract
