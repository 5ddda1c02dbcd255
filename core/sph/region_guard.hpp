#pragma once
// An exception must not leave an OpenMP parallel region: the runtime calls
// std::terminate, and a run that ran out of memory while a pair list grew died with
// "terminate called" instead of a message. A RegionGuard made before the region keeps
// the first exception its threads throw and rethrows it after the region ends.
//
// Work between two barriers goes through run(); a thread that failed still reaches
// every barrier (no deadlock), and later segments ask ok() before they touch what the
// failed one should have made.
#include <exception>
#include <mutex>

namespace mixsph {

class RegionGuard {
  public:
    /// Runs `work` on this thread; an exception is kept (the first one) instead of thrown.
    template <class Work> void run(Work&& work) noexcept {
        try {
            work();
        } catch (...) {
            const std::lock_guard<std::mutex> hold(mutex_);
            if (!first_) first_ = std::current_exception();
        }
    }
    /// No thread has failed so far (call after a barrier for a settled answer).
    bool ok() {
        const std::lock_guard<std::mutex> hold(mutex_);
        return !first_;
    }
    /// After the region: the kept exception, if any, is thrown here.
    void rethrow() const {
        if (first_) std::rethrow_exception(first_);
    }

  private:
    std::mutex mutex_;
    std::exception_ptr first_;
};

} // namespace mixsph
