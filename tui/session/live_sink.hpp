// The session's own pieces: the frames of the last run in memory and the sink every job's
// frames go through.
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/protocols/protocol.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

// Frames of the last run, kept in memory for `frame` (decimated beyond kMaxFrames).
class MemoryFrames : public FrameSource {
public:
    static constexpr size_t kMaxFrames = 4000;
    void add(FramePtr f);
    long count() const override { return static_cast<long>(frames_.size()); }
    FramePtr get(long i) const override;
    std::string describe() const override;
    bool empty() const { return frames_.empty(); }

private:
    std::vector<FramePtr> frames_;
};

// Receives every frame of a job: the live state for `show` and the dashboard, the history and
// the frames of the run.
class LiveSink : public FrameSink {
public:
    explicit LiveSink(Session& s) : session_(s) {}
    void begin();  // a new job
    void consume(const FramePtr& frame) override;
    FramePtr latest() const;
    std::unique_ptr<MemoryFrames> take_frames();
    size_t history_start() const { return history_start_; }

private:
    Session& session_;
    mutable std::mutex mutex_;
    FramePtr latest_;
    std::unique_ptr<MemoryFrames> frames_;
    size_t history_start_ = 0;
};

HistoryPoint history_point(const Frame& f);
bool is_shear_protocol(const std::string& protocol);

}  // namespace jam::tui
