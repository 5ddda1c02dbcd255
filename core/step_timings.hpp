#pragma once
// Wall time spent in each group of passes of a step, for `mixsph bench` and profiling.
// Off by default: then a timer is one predictable branch per pass.
#include <omp.h>

namespace mixsph {

enum class StepPart { Sort, Water, Soil, Coupling, Update, Count };

inline const char* step_part_name(StepPart p) {
    switch (p) {
    case StepPart::Sort:
        return "sort";
    case StepPart::Water:
        return "water";
    case StepPart::Soil:
        return "soil";
    case StepPart::Coupling:
        return "coupling";
    case StepPart::Update:
        return "update";
    case StepPart::Count:
        break;
    }
    return "?";
}

struct StepTimings {
    bool enabled = false;
    double seconds[static_cast<int>(StepPart::Count)] = {};
    void reset() {
        for (double& s : seconds)
            s = 0;
    }
};

/// Adds the wall time of its scope to one part (when timings are enabled).
class PartTimer {
  public:
    PartTimer(StepTimings& t, StepPart p) : t_(t), p_(p), start_(t.enabled ? omp_get_wtime() : 0) {}
    ~PartTimer() {
        if (t_.enabled) t_.seconds[static_cast<int>(p_)] += omp_get_wtime() - start_;
    }
    PartTimer(const PartTimer&) = delete;
    PartTimer& operator=(const PartTimer&) = delete;

  private:
    StepTimings& t_;
    StepPart p_;
    double start_;
};

} // namespace mixsph
