// Cooperative pause/stop shared between the thread that runs the engine and the one that drives
// it (console, signal handler). The engine polls it at safe points (every few hundred minimiser
// iterations and between protocol steps), so a stop takes effect well within a second and leaves
// the configuration at a consistent state.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

namespace jam {

class RunControl {
  public:
    void request_stop() { stop_.store(true); }
    // pause() and resume() also keep the time spent paused, so a progress ETA can leave it out.
    void pause() {
        if (!pause_.exchange(true)) paused_at_ns_.store(now_ns());
    }
    void resume() {
        if (pause_.exchange(false)) paused_total_ns_.fetch_add(now_ns() - paused_at_ns_.load());
    }
    void reset() {
        stop_.store(false);
        pause_.store(false);
        paused_total_ns_.store(0);
    }
    // Seconds spent paused since the last reset(), including a pause still in progress.
    double paused_seconds() const {
        long long ns = paused_total_ns_.load();
        if (paused()) ns += now_ns() - paused_at_ns_.load();
        return 1e-9 * static_cast<double>(ns);
    }
    bool stop_requested() const { return stop_.load(std::memory_order_relaxed); }
    bool paused() const { return pause_.load(std::memory_order_relaxed); }
    // Blocks while paused (returns early on stop). Returns true if a stop was requested.
    bool checkpoint() const {
        while (paused() && !stop_requested())
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return stop_requested();
    }

  private:
    static long long now_ns() {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }
    std::atomic<bool> stop_{false};
    std::atomic<bool> pause_{false};
    std::atomic<long long> paused_at_ns_{0};
    std::atomic<long long> paused_total_ns_{0};
};

}  // namespace jam
