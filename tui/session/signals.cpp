#include "tui/session/signals.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

namespace jam::tui {

namespace {

// The one process-wide hook a signal handler can reach: the RunControl of the session that
// runs (a lock-free atomic pointer; request_stop() is an atomic store).
std::atomic<RunControl*> g_target{nullptr};
std::atomic<int> g_interrupts{0};
std::atomic<int> g_terminate{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<RunControl*>::is_always_lock_free);

extern "C" void on_signal(int sig) {
    if (sig == SIGINT) g_interrupts.fetch_add(1);
    else g_terminate.store(sig);
    if (RunControl* c = g_target.load()) c->request_stop();
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_old[3];

}  // namespace

SignalScope::SignalScope(RunControl& control) {
    g_target.store(&control);
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;  // no SA_RESTART: a blocking read or select returns EINTR
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &g_old[i]);
}

SignalScope::~SignalScope() {
    for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_old[i], nullptr);
    g_target.store(nullptr);
}

int interrupt_count() { return g_interrupts.load(); }
int termination_signal() { return g_terminate.load(); }

}  // namespace jam::tui
