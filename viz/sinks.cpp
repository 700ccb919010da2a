#include "viz/sinks.hpp"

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
            history.push_back({f->obs.gamma - f->strain_origin, f->obs.sigma_xy, f->plastic_event});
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

}  // namespace jam::viz
