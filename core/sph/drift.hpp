#pragma once
// The drift of the kick-drift-kick, x += dt v, for any phase.
#include "core/sph/thread_split.hpp"

namespace mixsph {

/// x += dt v for the particles [part.first, part.last) of a phase.
template <class Phase>
void drift_range(Phase& p, double dt, double period, const ThreadSplit::Range part) {
    double *x = p.x.data(), *y = p.y.data();
    const double *vx = p.vx.data(), *vy = p.vy.data();
    if (period > 0) {
#pragma omp simd
        for (long i = part.first; i < part.last; ++i) {
            double xi = x[i] + dt * vx[i];
            xi = xi < 0 ? xi + period : xi;
            x[i] = xi >= period ? xi - period : xi; // also catches x + period rounding up to it
            y[i] += dt * vy[i];
        }
        return;
    }
#pragma omp simd
    for (long i = part.first; i < part.last; ++i) {
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
    }
}

/// x += dt v for every particle of a phase (velocities already at the half step); in a
/// periodic grid x is brought back into [0, period). An orphaned loop: inside the
/// caller's parallel region, without a barrier, so that it meets each particle on the
/// thread that kicked it (the same split of the same count).
template <class Phase> void drift(Phase& p, double dt, double period, const ThreadSplit& split) {
    drift_range(p, dt, period, split.range(static_cast<long>(p.n)));
}

} // namespace mixsph
