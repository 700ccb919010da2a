// Session: the state the console works on (current configuration, parameters, the loaded or
// last run for frame navigation, open outputs) and the job runner. It is the context every
// command runs against (tui/commands/context.hpp); the commands themselves live in
// tui/commands/, the language's in interpreter.hpp.
//
// Threads: long commands run on the Worker with a private copy of the configuration, which is
// committed back when they end (also when stopped). Reports and job messages go through
// print(), which is safe from any thread. While a job runs, commands that need the state are
// refused with a message that says what to do (wait, pause, stop), except `show`, which reports
// the latest frame the job emitted.
#pragma once

#include <atomic>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <ostream>
#include <string>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/fire.hpp"
#include "engine/model_params.hpp"
#include "engine/frame.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "tui/language/parser.hpp"
#include "tui/commands/context.hpp"
#include "tui/session/history.hpp"
#include "tui/session/worker.hpp"

namespace jam::tui {

// Session parameters (`set NAME VALUE`); defaults are parameter_table()'s.
struct SessionParams {
    FireParams fire;
    NewtonParams newton;  // `set minimizer fire` disables the Newton finish
    ModelParams model;    // potential (alpha, eps) and Verlet skin of every command
    bool progress = true;
    bool overwrite = false;
    std::string color = "auto";
    std::string plot_log = "none";
    std::string follow = "none";  // analyze rigidity|d2min|forces after every `frame` move
};

class LiveSink;
class Outputs;
class Renderer;

class Session : public CommandContext {
public:
    // out: reports; err: progress lines and warnings.
    Session(std::ostream& out, std::ostream& err);
    ~Session() override;
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Executes one parsed command through its table entry (CommandSpec::run), after its value
    // checks. Input errors throw jam::InputError (or ParseError) with a message naming the
    // command; the caller adds file:line.
    void execute(const Command& cmd);

    // Long commands return at once when async (dashboard; REPL lines ending in '&').
    void set_async(bool on) { async_ = on; }
    bool async() const { return async_; }
    // Called every ~50 ms while a foreground command runs: the REPL reads the lines typed
    // meanwhile there (and runs pause, show, ...). It returns the line being typed, which is
    // shown after the progress line.
    void set_foreground_poll(std::function<std::string()> f) { foreground_poll_ = std::move(f); }
    // Progress lines overwrite each other with '\r' when err is a terminal; `columns` gives its
    // width (a line is cut to fit, so that '\r' returns to its start).
    void set_progress_tty(bool on, std::function<int()> columns = {}) {
        progress_tty_ = on;
        progress_columns_ = std::move(columns);
    }
    // Redirects print() (the dashboard's log pane); empty: back to `out`.
    void set_printer(std::function<void(const std::string&)> f);

    bool busy() const override { return worker_.running(); }
    void wait() override;  // waits for the job; rethrows its error
    RunControl& control() override { return worker_.control(); }
    ProgressInfo progress() const override { return worker_.progress(); }
    // True if the last job ended because of a stop request (stop, Ctrl-C).
    bool last_job_stopped() const { return last_stopped_; }
    // Closes open outputs (movie, run file) so they are valid files. Idempotent.
    void close_outputs();

    // Thread-safe snapshots for display.
    // The latest frame of a running job, else the current state (measured if it changed:
    // after a job ends, the state it committed). Console thread only when idle.
    FramePtr live_frame();
    // The frame that `frame` navigation is at (the last run's or the loaded run file's), or
    // null; the dashboard shows it when it is the current state (it names run, step, strain).
    FramePtr position_frame() const;
    std::vector<HistoryPoint> history() const override;
    bool has_configuration() const;
    // Values that scripts can use as ${name}: phi_j0, g, yield_stress, ... (after commands).
    std::map<std::string, std::string> results() const;
    void set_script_text(std::string s) { script_text_ = std::move(s); }
    const SessionParams& params() const override { return params_; }

    // Writes text (a complete line or more) to the output, from any thread.
    void print(const std::string& text) override;

    // ---- the context of the commands (tui/commands/context.hpp) ----
    void set_param(const ParameterSpec& p, const Value& v) override;
    bool set_explicitly(const std::string& name) const override;
    void adopt_params(const SessionParams& p) override;
    // The current state measured (contacts, observables), recomputed after a change.
    FramePtr current_frame() override;
    FramePtr job_frame() override;
    const Configuration& require_config(const std::string& what) override;
    std::optional<PhiJ0> phi_j0() const override;
    void replace_state(NewState s) override;
    void continue_from(const Configuration& c, std::optional<long> frame_counter) override;
    long take_frame_index() override;
    RunInfo run_info() const override;
    const FrameSource* run_frames() const override { return frames_.get(); }
    FramePtr run_frame(long i) const override;
    FramePtr go_to_frame(long i) override;
    // Runs `body` on the worker with a copy of the configuration (committed at the end).
    void launch(const Command& c, std::function<void(Job&)> body,
                bool needs_config = true) override;
    Outputs& outputs() override { return *outputs_; }
    Renderer& renderer() override;
    std::string script() const override { return script_text_; }

private:
    friend class LiveSink;

    void wait_foreground();
    // The live line of a foreground job: its progress (when on) and what is being typed.
    std::string foreground_line(const std::string& typed) const;
    void commit(Job& job);
    void require_idle(const std::string& what) const;

    std::ostream& out_;
    std::ostream& err_;
    mutable std::mutex print_mutex_;
    std::function<void(const std::string&)> printer_;
    std::atomic<bool> async_{false};
    std::function<std::string()> foreground_poll_;
    bool progress_tty_ = false;
    std::function<int()> progress_columns_;
    bool in_foreground_wait_ = false;  // wait_foreground() is on the stack (console thread)
    bool progress_shown_ = false;  // a '\r' progress line is on the terminal (print_mutex_)
    bool last_stopped_ = false;

    SessionParams params_;
    std::set<std::string> explicit_params_;  // parameters the user `set` in this session
    mutable std::mutex state_mutex_;  // guards everything below that a job or display touches
    std::optional<Configuration> config_;
    FramePtr current_;                 // measured current state (null: recompute)
    long last_iterations_ = 0;
    std::string last_stop_reason_;
    std::vector<HistoryPoint> history_;
    std::map<std::string, std::string> results_;
    std::optional<double> phi_j0_;     // from the last train / jam
    std::optional<Configuration> at_phi_j0_;  // the state train / jam found at phi_J0
    std::string script_text_;
    long frame_counter_ = 0;           // run-wide frame index (run files need it increasing)
    // What the current state reports as its run position: the applied strain counts from
    // strain_origin_ (the last shear run's origin, or the state's own box strain after a
    // protocol that makes a new state), and step / protocol are those of the last frame.
    double strain_origin_ = 0;
    long last_step_ = 0;
    std::string last_protocol_ = "state";

    std::unique_ptr<FrameSource> frames_;
    long frame_pos_ = -1;
    bool at_frame_pos_ = false;  // config_ is frame frame_pos_ of frames_
    std::unique_ptr<LiveSink> live_;
    std::unique_ptr<Outputs> outputs_;
    std::shared_ptr<Renderer> renderer_;  // GL context made on first use, console thread only
    Worker worker_;                    // last member: its thread is joined before the rest dies
};

}  // namespace jam::tui
