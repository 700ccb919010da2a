// Pieces shared by the session_*.cpp executors (not part of the console's public interface).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/protocols/protocol.hpp"
#include "tui/json.hpp"
#include "tui/report.hpp"
#include "tui/session.hpp"

namespace jam::tui {

// What a job sees: a private copy of the configuration and its protocol context.
struct Session::Job {
    Configuration config;
    double start_gamma = 0;  // box strain of `config` when the job started
    ProtocolContext ctx;
    std::string protocol = "minimize";   // protocol name of the committed state
    long iterations = 0;                  // minimiser iterations of the last relaxation
    std::string stop_reason;              // and how it stopped (empty: the protocol name)
    std::ostringstream report;            // printed when the job ends
    bool stopped = false;
    bool keep_history = true;             // false: a job that replaces the history itself
    std::vector<HistoryPoint> history;    // replaces the frames' points when non-empty
    std::optional<Configuration> at_phi_j0;  // train / jam results
    std::optional<double> phi_j0;
    // Box strain the committed state's applied strain counts from: a shear run's origin, or the
    // final box strain of a protocol that makes a new state (strain 0). Unset: unchanged.
    std::optional<double> strain_origin;
    std::map<std::string, double> results;
};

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

// `show`'s values (session_report.cpp): every observable, the applied strain (`strain`)
// beside the box strain (`gamma`); and their text rows.
void add_observables(Report& r, const Frame& f);
void observable_rows(Report& r, const Frame& f);

// A job's report: the text, or the JSON object on a line of its own.
inline void put_report(std::ostream& os, const Report& r, bool json) {
    os << r.render(json);
    if (json) os << "\n";
}

}  // namespace jam::tui
