#include "extract/pore_pressure.hpp"
#include "extract/csv_format.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace mixsph::extract {

namespace {

struct BoxStats {
    std::size_t count = 0;
    double sum = 0, min = INFINITY, max = -INFINITY;
    double mean() const { return count ? sum / static_cast<double>(count) : std::nan(""); }
};

BoxStats stats_in(const io::FramePhase& w, const Box& b) {
    BoxStats s;
    for (std::size_t i = 0; i < w.count; ++i) {
        if (!b.contains(w.at("position", i, 0), w.at("position", i, 1))) continue;
        const double p = w.at("pressure_excess", i);
        ++s.count;
        s.sum += p;
        s.min = std::min(s.min, p);
        s.max = std::max(s.max, p);
    }
    return s;
}

// An empty box has no mean: an empty cell, not a made-up number.
std::string num(double v) {
    return csv_number(v, "");
}

} // namespace

Box parse_box(const std::string& text, const std::string& option) {
    const std::vector<double> v = parse_numbers(text, option);
    if (v.size() != 4)
        throw ExtractError(option + " '" + text + "': expected x0,x1,y0,y1 (four numbers, m)");
    const Box b{v[0], v[1], v[2], v[3]};
    if (!(b.x0 < b.x1) || !(b.y0 < b.y1))
        throw ExtractError(option + " '" + text + "': needs x0 < x1 and y0 < y1");
    return b;
}

Box column_box(const RunFrames& r) {
    return {0, r.config.sim.column.length, 0, r.config.sim.column.height};
}

std::string pore_pressure_csv(const RunFrames& r, const Box& box,
                              const std::optional<Box>& reference,
                              std::optional<std::size_t> only) {
    std::ostringstream o;
    o << "time,count,mean,min,max" << (reference ? ",reference_count,reference_mean,relative" : "")
      << "\n";
    const std::size_t first = only ? *only : 0, last = only ? *only + 1 : r.files.size();
    for (std::size_t k = first; k < last; ++k) {
        const auto f = r.read(k);
        const auto it = f.phases.find("water");
        if (it == f.phases.end() || !it->second.has("pressure_excess"))
            throw ExtractError(r.files[k] + ": no water pressure in the frame");
        const BoxStats s = stats_in(it->second, box);
        o << num(f.time) << "," << s.count << "," << num(s.mean()) << ","
          << num(s.count ? s.min : NAN) << "," << num(s.count ? s.max : NAN);
        if (reference) {
            const BoxStats ref = stats_in(it->second, *reference);
            o << "," << ref.count << "," << num(ref.mean()) << "," << num(s.mean() - ref.mean());
        }
        o << "\n";
    }
    return o.str();
}

} // namespace mixsph::extract
