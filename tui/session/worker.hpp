// The engine worker: one background thread that runs one long command at a time, with the
// RunControl that pause/resume/stop (and Ctrl-C) act on, and the progress it reports.
#pragma once

#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "engine/protocols/protocol.hpp"
#include "engine/run_control.hpp"

namespace jam::tui {

struct ProgressInfo {
    bool running = false;
    bool paused = false;
    std::string command;   // console command that started the job ("shear")
    std::string protocol;  // from jam::Progress
    long step = 0;
    double fraction = -1;  // 0..1, or -1 when unknown
    std::string message;
    double elapsed_s = 0;  // running time, pauses left out
    double paused_s = 0;   // time spent paused
    double eta_s = -1;     // -1: unknown

    // "shear  42%  step 120  gamma = 0.42  [1:02 elapsed, ETA 0:13]"
    std::string line() const;
    // The same in at most `width` columns: the message is shortened first, so the command,
    // percentage, step, ETA and PAUSED stay in sight.
    std::string line(size_t width) const;
};

std::string format_duration(double seconds);

class Worker {
public:
    Worker() = default;
    ~Worker();
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    // Starts `job` on the worker thread. JAM_ASSERTs that nothing is running.
    void start(const std::string& command, std::function<void()> job);
    bool running() const;
    // Waits for the job; rethrows an exception it ended with (once).
    void wait();
    // Waits up to `timeout`; true if the job has ended.
    bool wait_for(std::chrono::milliseconds timeout);

    RunControl& control() { return control_; }
    // The callback protocols report to (thread-safe).
    void report(const Progress& p);
    ProgressInfo progress() const;

private:
    mutable std::mutex mutex_;
    std::thread thread_;
    bool running_ = false;
    std::exception_ptr error_;
    RunControl control_;
    ProgressInfo progress_;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace jam::tui
