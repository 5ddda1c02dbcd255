#include "os/machine_load.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <omp.h>

namespace mixsph::os {

namespace {

std::string advice(const MachineLoad& m, int threads, const char* what) {
    char b[512];
    std::snprintf(b, sizeof b,
                  "%s: a load of %.1f (%d runnable now) on %d core(s), with this run's %d "
                  "thread(s). Threads that "
                  "share cores with other work make every step several times slower (OpenMP "
                  "spins at its barriers); give --threads to fit the free cores, or set "
                  "OMP_WAIT_POLICY=passive (docs/performance.md, \"Shared machines\")",
                  what, m.load_1min, m.runnable, m.cores, threads);
    return b;
}

} // namespace

double MachineLoad::others() const {
    return std::min(load_1min, static_cast<double>(runnable - 1));
}

std::optional<MachineLoad> read_machine_load() {
    // "0.52 0.58 0.59 2/115 32438": averages over 1, 5, 15 min; runnable/all tasks; last pid
    std::ifstream in("/proc/loadavg");
    MachineLoad m;
    double five = 0, fifteen = 0;
    char slash = 0;
    if (!(in >> m.load_1min >> five >> fifteen >> m.runnable >> slash) || slash != '/')
        return std::nullopt;
    m.cores = usable_cores();
    return m;
}

int usable_cores() {
    return std::max(1, omp_get_num_procs());
}

std::string oversubscription_warning(const MachineLoad& m, int threads) {
    if (m.others() + threads < m.cores + 1.0) return "";
    if (threads > m.cores) {
        char what[128];
        std::snprintf(what, sizeof what, "%d threads are more than the %d usable core(s)", threads,
                      m.cores);
        return advice(m, threads, what);
    }
    return advice(m, threads, "the machine is busy");
}

std::string start_warning(int threads) {
    const auto load = read_machine_load();
    return load ? oversubscription_warning(*load, threads) : "";
}

std::string busy_machine_warning(const MachineLoad& m, int threads) {
    if (std::min(m.load_1min, static_cast<double>(m.runnable)) < m.cores + 1.0) return "";
    return advice(m, threads, "the machine has become busy");
}

} // namespace mixsph::os
