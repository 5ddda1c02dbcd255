#include "extract/deposit.hpp"

#include "core/sph/kernel.hpp"

#include <algorithm>
#include <cmath>

namespace mixsph::extract {

std::vector<SurfacePoint> surface_profile(const DepositGrid& g, const std::vector<double>& xs,
                                          const std::vector<double>& ys) {
    const WendlandQuintic2D kernel(g.h);
    const double reach = kernel.support;
    const double threshold = 0.5 * g.phi_bulk;
    // particles by x so that each column sees only those within the kernel's reach
    std::vector<std::size_t> order(xs.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return xs[a] < xs[b]; });
    double top = 0;
    for (double y : ys)
        top = std::max(top, y);
    const long columns = std::lround(g.length / g.dx);
    std::vector<SurfacePoint> out;
    out.reserve(static_cast<std::size_t>(columns));
    std::size_t first = 0;
    for (long c = 0; c < columns; ++c) {
        const double x = (c + 0.5) * g.dx;
        while (first < order.size() && xs[order[first]] < x - reach)
            ++first;
        std::vector<std::size_t> near;
        for (std::size_t k = first; k < order.size() && xs[order[k]] <= x + reach; ++k)
            near.push_back(order[k]);
        // Near the floor and the side walls the sum misses the part of the support
        // outside the tank: divide by the part inside, 1 - sum over the lattice sites
        // outside (the walls' lattice) of dx^2 W, as the solver does for phi (Wang et
        // al. 2017, Eq. (19)).
        const auto inside = [&](double y) {
            double out = 0;
            const long reach_cells = static_cast<long>(std::ceil(reach / g.dx)) + 1;
            const long ci = std::lround(x / g.dx - 0.5), cj = std::lround(y / g.dx - 0.5);
            for (long j = cj - reach_cells; j <= cj + reach_cells; ++j)
                for (long i = ci - reach_cells; i <= ci + reach_cells; ++i) {
                    const double px = (i + 0.5) * g.dx, py = (j + 0.5) * g.dx;
                    if (px > 0 && px < g.length && py > 0) continue; // inside the tank
                    out += g.dx * g.dx * kernel.value(std::hypot(x - px, y - py));
                }
            return std::max(1.0 - out, 0.25);
        };
        const auto fraction = [&](double y) {
            double s = 0;
            for (auto j : near)
                s += g.cell_mass * kernel.value(std::hypot(x - xs[j], y - ys[j]));
            return s / inside(y);
        };
        double height = 0;
        const double step = g.dx / 8;
        double above = fraction(top + reach);
        for (double y = top + reach - step; y >= 0.0; y -= step) {
            const double here = fraction(y);
            if (here >= threshold) {
                // linear interpolation between y (inside) and y + step (outside)
                height = y + step * (here - threshold) / (here - above);
                break;
            }
            above = here;
        }
        out.push_back({x, height});
    }
    return out;
}

DepositShape deposit_shape(const DepositGrid& g, const std::vector<SurfacePoint>& profile,
                           double min_height) {
    DepositShape d;
    for (const auto& p : profile) {
        d.height = std::max(d.height, p.height);
        // the column's right edge by one product, (c + 1) dx: the sum x_c + dx / 2 rounds
        // off it, and an unmoved front then reads as a runout of 1e-16
        if (p.height >= min_height)
            d.front = std::max(d.front, (std::floor(p.x / g.dx) + 1) * g.dx);
    }
    return d;
}

} // namespace mixsph::extract
