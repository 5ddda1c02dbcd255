#include "os/signals.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

namespace mixsph::os {

namespace {
std::atomic<int> g_signal{0};
std::atomic<int> g_interrupts{0};

extern "C" void on_stop_signal(int sig) {
    g_signal.store(sig);
    if (sig == SIGINT) g_interrupts.fetch_add(1);
}
} // namespace

const std::vector<int>& stop_signals() {
    static const std::vector<int> signals = {SIGINT, SIGTERM, SIGUSR1, SIGHUP, SIGXCPU};
    return signals;
}

void install_stop_signal_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; // no SA_RESTART: a blocking write returns EINTR and we look at the flag
    for (int s : stop_signals())
        sigaction(s, &sa, nullptr);
}

std::string signal_name(int sig) {
    const char* abbrev = sigabbrev_np(sig); // glibc 2.32: "TERM"
    const std::string number = "signal " + std::to_string(sig);
    return abbrev ? "SIG" + std::string(abbrev) + " (" + number + ")" : number;
}

int stop_requested() {
    return g_signal.load();
}
int interrupt_count() {
    return g_interrupts.load();
}
void reset_stop_request() {
    g_signal.store(0);
    g_interrupts.store(0);
}

} // namespace mixsph::os
