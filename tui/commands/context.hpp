// What a command sees of the console: the narrow interface every executor is written against
// (the Session implements it; tests may too). The current configuration and its frame, the
// frames of the loaded or last run, the parameters, launching a job, printing, the outputs
// that stay open (run file, movie), the renderer, the result variables.
//
// Threads: executors run on the console thread; a long command hands its work to launch(),
// whose body runs on the worker with a private copy of the configuration (a Job) and is
// committed back when it ends. The body talks to the Job only, never to the context.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/frame.hpp"
#include "engine/protocols/protocol.hpp"
#include "engine/run_control.hpp"
#include "tui/language/parser.hpp"
#include "tui/session/history.hpp"
#include "tui/session/worker.hpp"

namespace jam::tui {

struct SessionParams;
class Outputs;
class Renderer;

// What a job sees: a private copy of the configuration and its protocol context, and what it
// hands back when it ends.
struct Job {
    Configuration config;
    double start_gamma = 0;  // box strain of `config` when the job started
    ProtocolContext ctx;
    std::string protocol = "minimize";   // protocol name of the committed state
    long iterations = 0;                  // minimiser iterations of the last relaxation
    std::string stop_reason;              // and how it stopped (empty: the protocol name)
    std::ostringstream report;            // printed when the job ends
    bool stopped = false;
    std::vector<HistoryPoint> history;    // replaces the frames' points when non-empty
    std::optional<Configuration> at_phi_j0;  // train / jam results
    std::optional<double> phi_j0;
    // Box strain the committed state's applied strain counts from: a shear run's origin, or the
    // final box strain of a protocol that makes a new state (strain 0). Unset: unchanged.
    std::optional<double> strain_origin;
    // A new packing: the history, phi_J0 and the frames of the last run are forgotten.
    bool new_story = false;
    std::map<std::string, double> results;  // script variables (declared in .results)
};

// The phi_J0 that train / jam found (or a loaded phi_J0 state), and the state there.
struct PhiJ0 {
    double phi_j0 = 0;
    std::optional<Configuration> state;  // null: only the value is known
};

// The state a command puts in place of the current one (load).
struct NewState {
    Configuration config;
    FramePtr frame;                      // the measured state when known (a run-file frame)
    std::string stop_reason = "loaded";  // when `frame` is null
    std::vector<HistoryPoint> history;   // replaces the history
    std::optional<PhiJ0> phi_j0;         // replaces the phi_J0 state (unset: none)
    std::unique_ptr<FrameSource> frames;  // replaces the run's frames when set
    long position = -1;                   // into `frames`
};

// The frames `frame N` walks, described.
struct RunInfo {
    std::string source = "no run loaded";
    long frames = 0;
    long position = -1;
    // The state the commands look at is frame `position` of the run (not changed since a
    // `frame N`, a load or the run that made it).
    bool at_position = false;
};

class CommandContext {
public:
    virtual ~CommandContext() = default;

    // ---- printing ----
    // Writes text (a complete line or more) to the output, from any thread.
    virtual void print(const std::string& text) = 0;

    // ---- parameters (`set`) ----
    virtual const SessionParams& params() const = 0;
    // `set NAME VALUE`: assigns it and remembers that the user chose it.
    virtual void set_param(const struct ParameterSpec& p, const Value& v) = 0;
    virtual bool set_explicitly(const std::string& name) const = 0;
    // Replaces the parameters (a continued run adopts its checkpoint's settings).
    virtual void adopt_params(const SessionParams& p) = 0;

    // ---- the current state ----
    // The current state measured (contacts, observables), or null without a configuration.
    virtual FramePtr current_frame() = 0;
    // The latest frame of the running job (null: none runs, or it has not emitted one yet).
    virtual FramePtr job_frame() = 0;
    // The configuration, or an InputError "WHAT: no configuration yet ...".
    virtual const Configuration& require_config(const std::string& what) = 0;
    virtual std::optional<PhiJ0> phi_j0() const = 0;
    virtual void replace_state(NewState s) = 0;
    // A continued run: its checkpoint's configuration and next frame index.
    virtual void continue_from(const Configuration& c, std::optional<long> frame_counter) = 0;
    // Takes the next run-wide frame index (run files need increasing indices).
    virtual long take_frame_index() = 0;

    // ---- frames of the loaded or last run ----
    virtual RunInfo run_info() const = 0;
    virtual const FrameSource* run_frames() const = 0;  // null: none
    // Frame i of the run (InputError if out of range or no run).
    virtual FramePtr run_frame(long i) const = 0;
    // The state becomes frame i of the run, which `frame` is now at.
    virtual FramePtr go_to_frame(long i) = 0;
    virtual std::vector<HistoryPoint> history() const = 0;

    // ---- jobs ----
    // Runs `body` on the worker with a copy of the configuration (committed at the end);
    // returns when it ends unless the console is asynchronous.
    virtual void launch(const Command& c, std::function<void(Job&)> body,
                        bool needs_config = true) = 0;
    virtual bool busy() const = 0;
    virtual RunControl& control() = 0;
    virtual ProgressInfo progress() const = 0;
    virtual void wait() = 0;  // waits for the job; rethrows its error

    // ---- outputs ----
    virtual Outputs& outputs() = 0;
    virtual Renderer& renderer() = 0;  // made on first use
    // The commands run so far (run files record them).
    virtual std::string script() const = 0;

    // Runs another command through its table entry (`set follow`: the analysis after `frame`).
    void run(const Command& c);
};

// "WHAT: 'PATH' exists (add --force ...)" unless force or `set overwrite on`; the directory
// must exist.
void check_writable(const CommandContext& ctx, const std::string& path, bool force,
                    const std::string& what);

}  // namespace jam::tui
