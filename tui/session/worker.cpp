#include "tui/session/worker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/errors.hpp"

namespace jam::tui {

std::string format_duration(double s) {
    if (!(s >= 0) || !std::isfinite(s)) return "?";
    const long t = std::lround(s);
    char buf[32];
    if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

std::string ProgressInfo::line() const { return line(std::string::npos); }

std::string ProgressInfo::line(size_t width) const {
    std::string head = command.empty() ? protocol : command;
    if (fraction >= 0) {
        char buf[16];
        std::snprintf(buf, sizeof buf, " %5.1f%%", 100.0 * fraction);
        head += buf;
    }
    head += "  step " + std::to_string(step);
    std::string tail = "  [" + format_duration(elapsed_s) + " elapsed";
    if (eta_s >= 0) tail += ", ETA " + format_duration(eta_s);
    tail += paused ? ", PAUSED]" : "]";
    std::string msg = message.empty() ? "" : "  " + message;
    if (head.size() + tail.size() + msg.size() > width && eta_s >= 0)  // elapsed goes first
        tail = "  [ETA " + format_duration(eta_s) + (paused ? ", PAUSED]" : "]");
    const size_t fixed = head.size() + tail.size();
    if (fixed + msg.size() > width) {
        if (fixed + 5 <= width) msg = msg.substr(0, width - fixed - 3) + "...";
        else msg.clear();
    }
    std::string s = head + msg + tail;
    if (s.size() > width) s.resize(width);
    return s;
}

Worker::~Worker() {
    control_.request_stop();
    if (thread_.joinable()) thread_.join();
}

void Worker::start(const std::string& command, std::function<void()> job) {
    std::lock_guard lock(mutex_);
    JAM_ASSERT(!running_, "a job is already running; check Worker::running() before start()");
    if (thread_.joinable()) thread_.join();
    control_.reset();
    error_ = nullptr;
    running_ = true;
    started_ = std::chrono::steady_clock::now();
    progress_ = ProgressInfo{};
    progress_.running = true;
    progress_.command = command;
    thread_ = std::thread([this, job = std::move(job)] {
        std::exception_ptr err;
        try {
            job();
        } catch (...) {
            err = std::current_exception();
        }
        std::lock_guard lk(mutex_);
        error_ = err;
        running_ = false;
        progress_.running = false;
    });
}

bool Worker::running() const {
    std::lock_guard lock(mutex_);
    return running_;
}

void Worker::wait() {
    if (thread_.joinable()) thread_.join();
    std::exception_ptr err;
    {
        std::lock_guard lock(mutex_);
        std::swap(err, error_);
    }
    if (err) std::rethrow_exception(err);
}

bool Worker::wait_for(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
        if (!running()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return !running();
}

void Worker::report(const Progress& p) {
    std::lock_guard lock(mutex_);
    progress_.protocol = p.protocol;
    progress_.step = p.step;
    progress_.fraction = p.fraction;
    progress_.message = p.message;
}

ProgressInfo Worker::progress() const {
    std::lock_guard lock(mutex_);
    ProgressInfo p = progress_;
    const auto now = std::chrono::steady_clock::now();
    p.paused = control_.paused();
    // Running time only: time spent paused counts neither in elapsed nor in the rate, so the
    // ETA holds still while paused.
    p.paused_s = control_.paused_seconds();
    p.elapsed_s = std::max(0.0, std::chrono::duration<double>(now - started_).count() - p.paused_s);
    // ETA from the planned fraction at the average rate so far: t_left = t (1 - f) / f.
    if (p.running && p.fraction > 1e-3 && p.fraction <= 1)
        p.eta_s = p.elapsed_s * (1 - p.fraction) / p.fraction;
    return p;
}

}  // namespace jam::tui
