// One open output of the session (the run file of `dump`, the movie of `record`).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/frame.hpp"
#include "tui/outputs/outputs.hpp"

namespace jam::tui {

struct Outputs::Slot {
    std::string kind;  // "dump" or "record"
    std::string path;
    std::unique_ptr<FrameSink> sink;
    std::function<std::string()> summary;  // what has been written so far
    std::function<long()> frames;          // observable rows written (run files only)
    long every = 1;                        // particle-frame schedule (run files)
};

// Passes every k-th frame on (movies of long runs).
class EveryKSink : public FrameSink {
  public:
    EveryKSink(std::unique_ptr<FrameSink> inner, long k) : inner_(std::move(inner)), k_(k) {}
    void consume(const FramePtr& f) override {
        if (seen_++ % k_ == 0) inner_->consume(f);
    }
    void finish() override { inner_->finish(); }
    FrameSink& inner() { return *inner_; }

  private:
    std::unique_ptr<FrameSink> inner_;
    long k_;
    long seen_ = 0;
};

}  // namespace jam::tui
