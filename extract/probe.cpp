#include "extract/probe.hpp"
#include "extract/csv_format.hpp"

#include "core/sph/kernel.hpp"
#include "io/text_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace mixsph::extract {

namespace {

/// More points than any sensor layout or profile line needs; a bound, since the count
/// comes from the command line.
constexpr long kMaxPoints = 100000;

/// The phase and dataset a --field names, in frame f.
struct FieldRef {
    std::string phase, name;
};

FieldRef resolve_field(const io::FrameData& f, const std::string& field, const std::string& file) {
    const auto slash = field.find('/');
    if (slash != std::string::npos) {
        FieldRef ref{field.substr(0, slash), field.substr(slash + 1)};
        const auto it = f.phases.find(ref.phase);
        if (it == f.phases.end()) throw ExtractError(file + ": no phase '" + ref.phase + "'");
        if (!it->second.has(ref.name))
            throw ExtractError(file + ": /" + ref.phase + " has no field '" + ref.name + "'");
        return ref;
    }
    std::vector<std::string> in;
    for (const auto& [phase, ph] : f.phases)
        if (ph.has(field)) in.push_back(phase);
    if (in.empty()) throw ExtractError(file + ": no phase has a field '" + field + "'");
    if (in.size() > 1)
        throw ExtractError("--field " + field + " is a field of " + io::joined(in, ", ", " and ") +
                           ": say which, e.g. " + in.front() + "/" + field);
    return {in.front(), field};
}

std::vector<std::string> component_names(const std::string& name, int comps) {
    static const std::vector<std::string> kVector = {"_x", "_y"};
    static const std::vector<std::string> kStress = {"_xx", "_yy", "_xy", "_zz"};
    std::vector<std::string> out;
    for (int c = 0; c < comps; ++c) {
        const auto k = static_cast<std::size_t>(c);
        if (comps == 1)
            out.push_back(name);
        else if (comps == 2)
            out.push_back(name + kVector[k]);
        else if (comps == 4 && name == "stress")
            out.push_back(name + kStress[k]);
        else
            out.push_back(name + "_" + std::to_string(c));
    }
    return out;
}

/// Each particle's SPH volume m / (density volume_fraction), or dx^2 where the frame has
/// no mass (written before it was).
std::vector<double> volumes(const io::FramePhase& ph, double dx) {
    std::vector<double> v(ph.count, dx * dx);
    if (ph.has("mass") && ph.has("density") && ph.has("volume_fraction"))
        for (std::size_t i = 0; i < ph.count; ++i)
            v[i] = ph.at("mass", i) / (ph.at("density", i) * ph.at("volume_fraction", i));
    return v;
}

} // namespace

std::vector<ProbePoint> parse_points(const std::string& text) {
    std::vector<ProbePoint> points;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ';')) {
        const std::vector<double> v = parse_numbers(item, "--points");
        if (v.size() != 2)
            throw ExtractError("--points '" + text + "': '" + item +
                               "' is not a point x,y (two numbers, m)");
        points.push_back({v[0], v[1]});
        if (static_cast<long>(points.size()) > kMaxPoints)
            throw ExtractError("--points: more than " + std::to_string(kMaxPoints) + " points");
    }
    if (points.empty()) throw ExtractError("--points '" + text + "': expected x,y;x,y;... (m)");
    return points;
}

std::vector<ProbePoint> parse_line(const std::string& text) {
    const std::vector<double> v = parse_numbers(text, "--line");
    if (v.size() != 5)
        throw ExtractError("--line '" + text + "': expected x0,y0,x1,y1,N (m, and a count)");
    const double n = v[4];
    if (n != std::floor(n) || n < 2 || n > static_cast<double>(kMaxPoints))
        throw ExtractError("--line '" + text + "': N must be a whole number from 2 to " +
                           std::to_string(kMaxPoints));
    const long count = static_cast<long>(n);
    std::vector<ProbePoint> points;
    for (long k = 0; k < count; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(count - 1);
        points.push_back({v[0] + s * (v[2] - v[0]), v[1] + s * (v[3] - v[1])});
    }
    return points;
}

std::string probe_csv(const RunFrames& r, const std::string& field,
                      const std::vector<ProbePoint>& points, std::optional<std::size_t> only) {
    if (field.empty()) throw ExtractError("probe needs --field NAME (or PHASE/NAME)");
    const double dx = r.config.sim.resolution.dx;
    const WendlandQuintic2D kernel(r.config.sim.h());
    const std::size_t first = only ? *only : 0, last = only ? *only + 1 : r.files.size();
    std::ostringstream o;
    std::optional<FieldRef> ref;
    int comps = 0;
    for (std::size_t k = first; k < last; ++k) {
        const auto f = r.read(k);
        if (!ref) {
            ref = resolve_field(f, field, r.files[k]);
            comps = f.phases.at(ref->phase).components.at(ref->name);
            o << "time,point,x,y,kernel_sum";
            for (const auto& c : component_names(ref->name, comps))
                o << "," << c;
            o << "\n";
        }
        const auto it = f.phases.find(ref->phase);
        if (it == f.phases.end() || !it->second.has(ref->name) ||
            it->second.components.at(ref->name) != comps)
            throw ExtractError(r.files[k] + ": no field " + ref->phase + "/" + ref->name + " of " +
                               std::to_string(comps) + " component(s)");
        const io::FramePhase& ph = it->second;
        const std::vector<double> vol = volumes(ph, dx);
        // particles by x, so that each point sums over those within the kernel's reach
        std::vector<std::size_t> order(ph.count);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            const double xa = ph.at("position", a, 0), xb = ph.at("position", b, 0);
            return xa < xb || (xa == xb && a < b);
        });
        std::vector<double> xs(ph.count);
        for (std::size_t q = 0; q < ph.count; ++q)
            xs[q] = ph.at("position", order[q], 0);
        std::vector<double> sum(static_cast<std::size_t>(comps));
        for (std::size_t p = 0; p < points.size(); ++p) {
            const ProbePoint pt = points[p];
            double weight = 0;
            std::fill(sum.begin(), sum.end(), 0.0);
            const auto from = std::lower_bound(xs.begin(), xs.end(), pt.x - kernel.support);
            for (auto q = static_cast<std::size_t>(from - xs.begin());
                 q < xs.size() && xs[q] <= pt.x + kernel.support; ++q) {
                const std::size_t j = order[q];
                const double w =
                    vol[j] * kernel.value(std::hypot(pt.x - xs[q], pt.y - ph.at("position", j, 1)));
                if (w == 0) continue;
                weight += w;
                for (int c = 0; c < comps; ++c)
                    sum[static_cast<std::size_t>(c)] += w * ph.at(ref->name, j, c);
            }
            o << csv_number(f.time) << "," << p << "," << csv_number(pt.x) << ","
              << csv_number(pt.y) << "," << csv_number(weight);
            for (const double s : sum)
                o << "," << (weight > 0 ? csv_number(s / weight) : std::string());
            o << "\n";
        }
    }
    return o.str();
}

} // namespace mixsph::extract
