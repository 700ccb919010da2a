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
    void pause() { pause_.store(true); }
    void resume() { pause_.store(false); }
    void reset() {
        stop_.store(false);
        pause_.store(false);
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
    std::atomic<bool> stop_{false};
    std::atomic<bool> pause_{false};
};

}  // namespace jam
