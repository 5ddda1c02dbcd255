#pragma once
// Wall time spent in each group of passes of a step, and in each pass by name, for
// `mixsph bench` (--passes) and profiling. Off by default: then a timer is one
// predictable branch per pass.
#include <omp.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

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
    /// each pass's seconds, in the order the passes first ran (a pass that runs several
    /// times a step, such as the drag half-step, sums them)
    std::vector<std::pair<std::string, double>> pass_seconds;
    void reset() {
        for (double& s : seconds)
            s = 0;
        pass_seconds.clear();
    }
    void add_pass(const char* name, double s) {
        for (auto& [n, t] : pass_seconds)
            if (std::strcmp(n.c_str(), name) == 0) {
                t += s;
                return;
            }
        pass_seconds.emplace_back(name, s);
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

/// Adds the wall time of its scope to one named pass (when timings are enabled). Inside
/// a part's timer: the parts say where the step goes, the passes which loop in it.
class PassTimer {
  public:
    PassTimer(StepTimings& t, const char* name)
        : t_(t), name_(name), start_(t.enabled ? omp_get_wtime() : 0) {}
    ~PassTimer() {
        if (t_.enabled) t_.add_pass(name_, omp_get_wtime() - start_);
    }
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

  private:
    StepTimings& t_;
    const char* name_;
    double start_;
};

} // namespace mixsph
