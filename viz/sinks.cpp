#include "viz/sinks.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"
#include "viz/renderer.hpp"

namespace jam::viz {

RenderSink::RenderSink(RenderSinkParams params) : params_(std::move(params)) {
    if (params_.queue_capacity < 1) throw InputError("render queue capacity must be >= 1");
}

RenderSink::~RenderSink() { stop_noexcept(); }

void RenderSink::start() {
    worker_ = std::thread([this] { run(); });
}

void RenderSink::stop_noexcept() {
    try {
        finish();
    } catch (...) {
    }
}

void RenderSink::consume(const FramePtr& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (error_) std::rethrow_exception(error_);
    if (closing_) throw InputError("render sink already finished");
    cv_.wait(lock, [&] { return int(queue_.size()) < params_.queue_capacity || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(frame);
    cv_.notify_all();
}

void RenderSink::finish() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (finished_) return;
        finished_ = true;
        closing_ = true;
        cv_.notify_all();
    }
    if (worker_.joinable()) worker_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_) std::rethrow_exception(error_);
}

long RenderSink::frames_written() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_;
}

void RenderSink::run() {
    try {
        Renderer renderer(params_.backend);  // the GL context lives on this thread
        StressStrainHistory history;
        FramePtr reference;
        Image img;
        for (;;) {
            FramePtr f;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                cv_.wait(lock, [&] { return !queue_.empty() || closing_; });
                if (queue_.empty()) break;
                f = queue_.front();
                queue_.pop_front();
                cv_.notify_all();
            }
            const Observables& o = f->obs;
            history.push_back({o.gamma - f->strain_origin, o.sigma_xy, o.plastic});
            if (!reference || params_.reference == ReferenceFrame::None) reference = f;
            const Frame* ref =
                params_.reference == ReferenceFrame::None ? nullptr : reference.get();
            renderer.render_into(img, *f, params_.style, &history, ref);
            write(img, *f);
            if (params_.reference == ReferenceFrame::Previous) reference = f;
            std::lock_guard<std::mutex> lock(mutex_);
            ++written_;
        }
        close();
    } catch (...) {
        try {
            close();
        } catch (...) {
        }
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
        cv_.notify_all();
    }
}

MovieSink::MovieSink(MovieParams movie, RenderSinkParams params)
    : RenderSink(params), encoder_([&] {
          movie.width = params.style.width;
          movie.height = params.style.height;
          return movie;
      }()) {
    start();
}

MovieSink::~MovieSink() { stop_noexcept(); }

void MovieSink::write(const Image& image, const Frame&) { encoder_.add(image); }

void MovieSink::close() { encoder_.finish(); }

PngSequenceSink::PngSequenceSink(std::string pattern, RenderSinkParams params)
    : RenderSink(std::move(params)), pattern_(std::move(pattern)) {
    (void)sequence_path(pattern_, 0);  // reject a bad pattern here, not on the worker
    start();
}

PngSequenceSink::~PngSequenceSink() { stop_noexcept(); }

void PngSequenceSink::write(const Image& image, const Frame&) {
    write_png(image, sequence_path(pattern_, index_++));
}

std::vector<long> pick_frames(const std::vector<double>& increments, double log_until,
                              long budget) {
    const long n = static_cast<long>(increments.size());
    std::vector<long> out;
    if (budget <= 0 || n + 1 <= budget) {
        for (long k = 0; k <= n; ++k) out.push_back(k);
        return out;
    }
    // Accumulated |strain| after each step (cyclic runs go back and forth).
    std::vector<double> s(static_cast<size_t>(n + 1), 0.0);
    for (long k = 0; k < n; ++k) s[k + 1] = s[k] + std::fabs(increments[k]);
    // m: the last step of the log-spaced part.
    long m = 0;
    while (m < n && s[m + 1] <= log_until * (1 + 1e-9)) ++m;
    // A tenth to the log part; what the linear part cannot use (fewer steps than its share)
    // goes back to the log part, so the movie has exactly `budget` frames.
    const long k_log0 = std::min(m + 1, std::max(1L, std::lround(0.1 * double(budget))));
    const long k_lin = std::min(budget - k_log0, n - m);
    const long k_log = std::min(m + 1, budget - k_lin);
    for (long j = 0; j < k_log; ++j)  // steps 0..m, evenly in step number (log in strain)
        out.push_back(k_log == 1 ? 0 : std::lround(double(j) * m / double(k_log - 1)));
    const double s0 = s[m], s1 = s[n];
    long k = m;
    for (long j = 1; j <= k_lin; ++j) {  // targets evenly in strain over (s0, s1]
        const double target = s0 + (s1 - s0) * double(j) / double(k_lin);
        while (k < n && s[k + 1] <= target) ++k;
        long best = k;
        if (k < n && std::fabs(s[k + 1] - target) < std::fabs(s[k] - target)) best = k + 1;
        out.push_back(best);
    }
    out.push_back(n);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

FrameBudgetSink::FrameBudgetSink(std::unique_ptr<FrameSink> inner, long budget)
    : inner_(std::move(inner)), budget_(budget) {}

void FrameBudgetSink::set_plan(std::string protocol, const std::vector<double>& increments,
                               double log_until) {
    protocol_ = std::move(protocol);
    keep_.assign(increments.size() + 1, 0);
    for (long k : pick_frames(increments, log_until, budget_)) keep_[static_cast<size_t>(k)] = 1;
}

void FrameBudgetSink::consume(const FramePtr& f) {
    if (protocol_.empty() || f->protocol != protocol_) {
        if (!protocol_.empty() && f->step == 0) protocol_.clear();  // another run began
        inner_->consume(f);
        return;
    }
    const auto k = static_cast<size_t>(std::max(0L, f->step));
    if (k < keep_.size() && keep_[k]) inner_->consume(f);
}

}  // namespace jam::viz
