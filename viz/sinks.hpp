// Frame sinks that render (and encode) off the engine thread.
// consume() copies nothing heavy: it queues the shared_ptr<const Frame> on a bounded queue and
// returns; a worker thread owns the GL context, the Renderer and the output, renders each frame
// with the stress-strain history gathered so far and writes it. When the queue is full consume()
// blocks (back-pressure rather than unbounded memory). finish() drains the queue, closes the
// output (movie trailer written) and rethrows the first worker error; the destructor finishes
// too, so an AQS run stopped early still leaves a playable movie.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/frame.hpp"
#include "viz/gl_context.hpp"
#include "viz/movie.hpp"
#include "viz/overlay.hpp"
#include "viz/style.hpp"

namespace jam::viz {

class Renderer;

enum class ReferenceFrame { None, First, Previous };  // for non-affine arrows and colours

struct RenderSinkParams {
    RenderStyle style;
    int queue_capacity = 4;  // frames waiting before consume() blocks
    ReferenceFrame reference = ReferenceFrame::None;
    GlBackend backend = GlBackend::Auto;
};

class RenderSink : public FrameSink {
  public:
    ~RenderSink() override;
    void consume(const FramePtr& frame) override;
    void finish() override;
    long frames_written() const;

  protected:
    explicit RenderSink(RenderSinkParams params);
    // Called on the worker thread for every rendered image, in order.
    virtual void write(const Image& image, const Frame& frame) = 0;
    // Called on the worker thread once, after the last write (also after an error).
    virtual void close() {}
    // Derived classes start the worker at the end of their constructor (their members exist).
    void start();
    void stop_noexcept();

  private:
    void run();

    RenderSinkParams params_;
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<FramePtr> queue_;
    bool closing_ = false;
    bool finished_ = false;
    std::exception_ptr error_;
    long written_ = 0;
    std::thread worker_;
};

class MovieSink final : public RenderSink {
  public:
    // The movie size is params.style's width x height (even for yuv420p codecs; checked here).
    MovieSink(MovieParams movie, RenderSinkParams params);
    ~MovieSink() override;

  private:
    void write(const Image& image, const Frame& frame) override;
    void close() override;
    MovieEncoder encoder_;
};

class PngSequenceSink final : public RenderSink {
  public:
    // `pattern`: see sequence_path() ("out/frame_%05d.png" or a prefix). Frame k of the sink
    // (0, 1, ...) goes to sequence_path(pattern, k).
    PngSequenceSink(std::string pattern, RenderSinkParams params);
    ~PngSequenceSink() override;

  private:
    void write(const Image& image, const Frame& frame) override;
    std::string pattern_;
    long index_ = 0;
};

// ---- frame budgets: a movie whose time runs with strain ----

// The steps of a run to draw when a movie may have `budget` frames (step k = the state after
// k increments; 0 = the start state). `increments` is the run's strain schedule
// (ShearSchedule::increments()). Steps up to applied strain `log_until` (the paper's
// log-spaced part, gamma_switch; 0 for a run without one) are log-spaced in strain, so they
// are evenly spaced in step number there: they get a tenth of the budget (at least the start
// state). The rest is evenly spaced in accumulated |strain| over the remainder of the run, and
// the last step is always drawn. Sorted, unique; all steps when they fit in the budget.
std::vector<long> pick_frames(const std::vector<double>& increments, double log_until, long budget);

// Passes on the frames pick_frames() chose for the current run (set_plan() before each run);
// frames of runs without a plan (training, minimisation), or of another protocol than the
// plan's, pass through unchanged. consume() runs on the engine thread and only compares.
class FrameBudgetSink final : public FrameSink {
  public:
    FrameBudgetSink(std::unique_ptr<FrameSink> inner, long budget);
    // The run about to start: its protocol name ("shear", "cyclic", "npshear") and schedule.
    void set_plan(std::string protocol, const std::vector<double>& increments, double log_until);
    void consume(const FramePtr& frame) override;
    void finish() override { inner_->finish(); }
    long budget() const { return budget_; }
    FrameSink& inner() { return *inner_; }

  private:
    std::unique_ptr<FrameSink> inner_;
    long budget_;
    std::string protocol_;
    std::vector<char> keep_;  // by step
};

}  // namespace jam::viz
