// Session core: dispatch, printing, the worker hand-off, the live sink, and the state as the
// commands' context sees it.
#include "tui/session/session.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "engine/measure.hpp"
#include "tui/language/command_table.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/language/report.hpp"
#include "tui/session/live_sink.hpp"

namespace jam::tui {

// ---- frames and the live sink ----

bool is_shear_protocol(const std::string& p) {
    return p.find("shear") != std::string::npos || p == "cyclic";
}

HistoryPoint history_point(const Frame& f) {
    // Applied strain: what plots put on the x axis.
    return HistoryPoint(record_of(f, f.obs.dgamma, f.step), f.strain_origin);
}

void MemoryFrames::add(FramePtr f) {
    if (frames_.size() >= kMaxFrames) {  // keep every other frame (and always the newest)
        std::vector<FramePtr> kept;
        for (size_t i = 0; i < frames_.size(); i += 2) kept.push_back(frames_[i]);
        frames_.swap(kept);
    }
    frames_.push_back(std::move(f));
}

FramePtr MemoryFrames::get(long i) const {
    if (i < 0 || i >= count())
        throw InputError("frame " + std::to_string(i) + " is out of range (0.." +
                         std::to_string(count() - 1) + ")");
    return frames_[static_cast<size_t>(i)];
}

std::string MemoryFrames::describe() const {
    return "last run in memory: " + std::to_string(count()) + (count() == 1 ? " frame" : " frames");
}

void LiveSink::begin() {
    std::lock_guard lock(mutex_);
    frames_ = std::make_unique<MemoryFrames>();
    std::lock_guard slock(session_.state_mutex_);
    history_start_ = session_.history_.size();
}

void LiveSink::consume(const FramePtr& frame) {
    {
        std::lock_guard lock(mutex_);
        latest_ = frame;
        if (frames_) frames_->add(frame);
    }
    if (is_shear_protocol(frame->protocol)) {
        std::lock_guard slock(session_.state_mutex_);
        session_.history_.push_back(history_point(*frame));
    }
}

FramePtr LiveSink::latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
}

std::unique_ptr<MemoryFrames> LiveSink::take_frames() {
    std::lock_guard lock(mutex_);
    latest_.reset();
    return std::move(frames_);
}

// ---- session ----

Session::Session(std::ostream& out, std::ostream& err)
    : out_(out), err_(err), live_(std::make_unique<LiveSink>(*this)),
      outputs_(std::make_unique<Outputs>()) {}

Session::~Session() {
    if (worker_.running()) {
        worker_.control().request_stop();
        try {
            worker_.wait();
        } catch (...) {  // a failing job must not stop the files being closed
        }
    }
    close_outputs();
}

void Session::set_printer(std::function<void(const std::string&)> f) {
    std::lock_guard lock(print_mutex_);
    printer_ = std::move(f);
}

void Session::print(const std::string& text) {
    if (text.empty()) return;
    std::lock_guard lock(print_mutex_);
    if (progress_shown_) {  // the live progress line goes first; the next update redraws it
        err_ << "\r\x1b[K";
        err_.flush();
        progress_shown_ = false;
    }
    if (printer_) {
        printer_(text);
        return;
    }
    out_ << text;
    if (text.back() != '\n') out_ << '\n';
    out_.flush();
}

void Session::close_outputs() {
    try {
        outputs_->close_all();
    } catch (const std::exception& e) {
        err_ << "warning: closing outputs: " << e.what() << "\n";
    }
}

void Session::require_idle(const std::string& what) const {
    if (worker_.running())
        throw InputError(what + ": busy with '" + worker_.progress().command +
                         "' (use wait, pause, resume or stop)");
}

const Configuration& Session::require_config(const std::string& what) {
    if (!config_)
        throw InputError(what + ": no configuration yet (start with `packing random` or `load`)");
    return *config_;
}

bool Session::has_configuration() const {
    std::lock_guard lock(state_mutex_);
    return config_.has_value();
}

FramePtr Session::current_frame() {
    std::lock_guard lock(state_mutex_);
    if (!config_) return nullptr;
    if (!current_) {
        EnergyModel model = make_energy_model(params_.model);
        Configuration c = *config_;
        auto fr = build_frame(c, model, last_protocol_, frame_counter_, last_step_);
        fr->strain_origin = strain_origin_;
        fr->obs.iterations = last_iterations_;
        fr->obs.stop_reason = last_stop_reason_;
        current_ = fr;
    }
    return current_;
}

FramePtr Session::live_frame() {
    if (worker_.running()) {
        if (FramePtr f = live_->latest()) return f;
        std::lock_guard lock(state_mutex_);
        return current_;  // before the job's first frame: the state it started from, if measured
    }
    return current_frame();  // idle: the committed state, measured when it changed
}

FramePtr Session::job_frame() { return worker_.running() ? live_->latest() : nullptr; }

FramePtr Session::position_frame() const {
    std::lock_guard lock(state_mutex_);
    if (!frames_ || frame_pos_ < 0 || frame_pos_ >= frames_->count()) return nullptr;
    try {
        return frames_->get(frame_pos_);
    } catch (const std::exception&) {  // a run-file row without particle data
        return nullptr;
    }
}

std::vector<HistoryPoint> Session::history() const {
    std::lock_guard lock(state_mutex_);
    return history_;
}

std::map<std::string, std::string> Session::results() const {
    std::lock_guard lock(state_mutex_);
    return results_;
}

void Session::execute(const Command& c) {
    JAM_ASSERT(c.spec != nullptr, "Session::execute: a Command comes from parse_statement");
    const CommandSpec& spec = *c.spec;
    const CommandExecutor executor = spec.executor(c);
    if (executor == nullptr) throw InputError(c.name + ": not available in this context");
    if (spec.check) {
        std::vector<std::string> problems;
        spec.check(c, problems);
        throw_if_problems(problems, c.name);
    }
    if (!spec.while_busy) require_idle(c.name);
    executor(*this, c);
}

// ---- jobs ----

void Session::launch(const Command& c, std::function<void(Job&)> body, bool needs_config) {
    auto job = std::make_shared<Job>();
    {
        if (needs_config) require_config(c.name);
        std::lock_guard lock(state_mutex_);
        if (config_) job->config = *config_;
        job->start_gamma = job->config.box.strain();
        job->ctx.model = make_energy_model(params_.model);
        job->ctx.frame_counter = frame_counter_;
    }
    job->ctx.fire = params_.fire;
    job->ctx.newton = params_.newton;
    job->ctx.control = &worker_.control();
    job->ctx.progress = [this](const Progress& p) { worker_.report(p); };
    job->ctx.sinks.push_back(live_.get());
    for (FrameSink* s : outputs_->sinks()) job->ctx.sinks.push_back(s);
    live_->begin();
    last_stopped_ = false;
    const bool async = async_;
    worker_.start(c.name, [this, job, async, name = c.name, spec = c.spec,
                           body = std::move(body)] {
        try {
            body(*job);
            for (const auto& [k, v] : job->results)  // `check` knows only the declared ones
                JAM_ASSERT(std::find(spec->results.begin(), spec->results.end(), k) !=
                               spec->results.end(),
                           "a result variable must be declared in its command's .results "
                           "(tui/commands/)");
        } catch (const std::exception& e) {
            live_->take_frames();
            {
                std::lock_guard lock(state_mutex_);
                frame_counter_ = job->ctx.frame_counter;  // run files need increasing indices
            }
            if (!async) throw;
            print(name + ": " + e.what());  // nobody waits for an async job
            return;
        }
        job->stopped = job->stopped || worker_.control().stop_requested();
        commit(*job);
    });
    if (!async_) wait_foreground();
}

void Session::commit(Job& job) {
    auto frames = live_->take_frames();
    {
        std::lock_guard lock(state_mutex_);
        config_ = job.config;
        current_.reset();
        at_frame_pos_ = false;
        frame_counter_ = job.ctx.frame_counter;
        last_iterations_ = job.iterations;
        last_stop_reason_ = job.stop_reason.empty() ? job.protocol : job.stop_reason;
        if (!job.history.empty()) {
            history_.resize(std::min(history_.size(), live_->history_start()));
            history_.insert(history_.end(), job.history.begin(), job.history.end());
        }
        if (job.new_story) {  // a new packing
            history_.clear();
            phi_j0_.reset();
            at_phi_j0_.reset();
            frames_.reset();
            frame_pos_ = -1;
        }
        if (job.at_phi_j0) at_phi_j0_ = job.at_phi_j0;
        if (job.phi_j0) phi_j0_ = job.phi_j0;
        if (job.strain_origin) strain_origin_ = *job.strain_origin;
        for (const auto& [k, v] : job.results) results_[k] = format_number(v);
        if (frames && !frames->empty()) {
            const FramePtr last = frames->get(frames->count() - 1);
            last_step_ = last->step;
            last_protocol_ = last->protocol;
            frames_ = std::move(frames);
            frame_pos_ = frames_->count() - 1;
            at_frame_pos_ = !job.stopped;  // a stopped run's state can be past its last frame
        }
    }
    last_stopped_ = job.stopped;
    if (job.stopped) job.report << job.protocol << ": stopped; the state is where it stopped\n";
    print(job.report.str());
}

std::string Session::foreground_line(const std::string& typed) const {
    // One row (or '\r' would miss its start); the typed text stays whole at the end, where
    // the cursor is, and the progress gives way.
    const int cols = progress_columns_ ? progress_columns_() : 0;
    const size_t room = cols > 1 ? static_cast<size_t>(cols) - 1 : std::string::npos;
    const std::string tail = typed.empty() ? "" : "> " + typed;
    if (!params_.progress || (!tail.empty() && tail.size() + 12 >= room)) return tail;
    const std::string line = worker_.progress().line(tail.empty() ? room : room - 2 - tail.size());
    return tail.empty() ? line : line + "  " + tail;
}

void Session::wait_foreground() {
    using namespace std::chrono;
    in_foreground_wait_ = true;
    auto last_print = steady_clock::now();
    std::string shown_typed;
    while (!worker_.wait_for(milliseconds(50))) {
        const std::string typed = foreground_poll_ ? foreground_poll_() : std::string();
        const auto now = steady_clock::now();
        // A terminal gets a live line twice a second (and at once when a key is typed); a
        // log file a progress line every 10 s.
        const auto period = progress_tty_ ? milliseconds(500) : milliseconds(10000);
        const bool due = params_.progress && now - last_print >= period;
        if (!due && typed == shown_typed) continue;
        if (due) last_print = now;
        shown_typed = typed;
        std::lock_guard lock(print_mutex_);
        if (progress_tty_) {
            const std::string line = foreground_line(typed);
            err_ << "\r" << line << "\x1b[K";
            progress_shown_ = !line.empty();
        } else if (due) {
            err_ << worker_.progress().line() << "\n";
        }
        err_.flush();
    }
    in_foreground_wait_ = false;
    {
        std::lock_guard lock(print_mutex_);
        if (progress_shown_) {
            err_ << "\r\x1b[K";
            err_.flush();
            progress_shown_ = false;
        }
    }
    worker_.wait();
}

void Session::wait() {
    if (in_foreground_wait_) {  // typed while a foreground job runs: the console waits already
        print("wait: the running command is in the foreground; the console waits for it already");
        return;
    }
    if (async_) {
        // An explicit wait in the dashboard or REPL: block here until the job ends.
        while (!worker_.wait_for(std::chrono::milliseconds(100))) {
        }
    }
    wait_foreground();
}

// ---- the context of the commands ----

void Session::set_param(const ParameterSpec& p, const Value& v) {
    p.assign(params_, v);
    explicit_params_.insert(p.name);
    if (p.energy_model) {
        std::lock_guard lock(state_mutex_);
        current_.reset();  // the energy model changed: re-measure
    }
}

bool Session::set_explicitly(const std::string& name) const {
    return explicit_params_.count(name) != 0;
}

void Session::adopt_params(const SessionParams& p) {
    params_ = p;
    std::lock_guard lock(state_mutex_);
    current_.reset();
}

std::optional<PhiJ0> Session::phi_j0() const {
    std::lock_guard lock(state_mutex_);
    if (!phi_j0_) return std::nullopt;
    return PhiJ0{*phi_j0_, at_phi_j0_};
}

void Session::replace_state(NewState s) {
    std::lock_guard lock(state_mutex_);
    const FramePtr& f = s.frame;
    config_ = std::move(s.config);
    current_ = f;
    at_frame_pos_ = s.frames != nullptr;
    // A frame read back reports what the session that wrote it reported.
    strain_origin_ = f ? f->strain_origin : config_->box.strain();
    last_step_ = f ? f->step : 0;
    last_protocol_ = f ? f->protocol : "state";
    last_iterations_ = f ? f->obs.iterations : 0;
    last_stop_reason_ = f ? f->obs.stop_reason : s.stop_reason;
    history_ = std::move(s.history);
    phi_j0_.reset();
    at_phi_j0_.reset();
    if (s.phi_j0) {
        phi_j0_ = s.phi_j0->phi_j0;
        at_phi_j0_ = s.phi_j0->state;
    }
    if (s.frames) {
        frames_ = std::move(s.frames);
        frame_pos_ = s.position;
        // Continue frame numbering after the loaded frame so a later dump stays monotone.
        if (f) frame_counter_ = std::max(frame_counter_, f->index + 1);
    }
}

void Session::continue_from(const Configuration& c, std::optional<long> frame_counter) {
    std::lock_guard lock(state_mutex_);
    config_ = c;
    current_.reset();
    at_frame_pos_ = false;
    if (frame_counter) frame_counter_ = *frame_counter;
}

long Session::take_frame_index() {
    std::lock_guard lock(state_mutex_);
    return frame_counter_++;
}

RunInfo Session::run_info() const {
    std::lock_guard lock(state_mutex_);
    RunInfo r;
    if (frames_) {
        r.source = frames_->describe();
        r.frames = frames_->count();
    }
    r.position = frame_pos_;
    r.at_position = at_frame_pos_ && frames_ && frame_pos_ >= 0;
    return r;
}

FramePtr Session::run_frame(long i) const {
    std::lock_guard lock(state_mutex_);
    if (!frames_) throw InputError("no run loaded (load a run file, or run shear/train first)");
    return frames_->get(i);
}

FramePtr Session::go_to_frame(long i) {
    std::lock_guard lock(state_mutex_);
    JAM_ASSERT(frames_ != nullptr, "go_to_frame: check run_info() first");
    FramePtr f = frames_->get(i);
    frame_pos_ = i;
    at_frame_pos_ = true;
    config_ = f->config;
    current_ = f;
    strain_origin_ = f->strain_origin;
    last_step_ = f->step;
    last_protocol_ = f->protocol;
    last_iterations_ = f->obs.iterations;
    last_stop_reason_ = f->obs.stop_reason;
    return f;
}

Renderer& Session::renderer() {
    if (!renderer_) renderer_ = make_renderer();
    return *renderer_;
}

}  // namespace jam::tui
