// Job control, which works while a job runs: pause, resume, stop, wait, status, quit.
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/language/interpreter.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

void print_status(CommandContext& ctx, const Command& c) {
    const ProgressInfo p = ctx.progress();
    Report r;
    r.add("running", p.running).add("paused", p.paused);
    r.add("command", p.command).add("protocol", p.protocol).add("step", p.step);
    r.add("fraction", p.fraction).add("elapsed_s", p.elapsed_s).add("eta_s", p.eta_s);
    r.add("message", p.message);
    r.note("line", p.running ? p.line()
                             : "idle" + (p.command.empty() ? "" : " (last: " + p.command + ")"));
    r.text("{line}");
    ctx.print(r.render(c.flag("json")));
}

namespace {

bool job_running(CommandContext& ctx, const Command& c) {
    if (!ctx.busy()) ctx.print(c.name + ": nothing is running");
    return ctx.busy();
}

void run_pause(CommandContext& ctx, const Command& c) {
    if (!job_running(ctx, c)) return;
    ctx.control().pause();
    ctx.print("paused");
}

void run_resume(CommandContext& ctx, const Command& c) {
    if (!job_running(ctx, c)) return;
    ctx.control().resume();
    ctx.print("resumed");
}

void run_stop(CommandContext& ctx, const Command& c) {
    if (!job_running(ctx, c)) return;
    ctx.control().request_stop();
    ctx.print("stopping");
}

void run_wait(CommandContext& ctx, const Command&) { ctx.wait(); }

void run_quit(CommandContext& ctx, const Command&) {
    if (ctx.busy()) ctx.control().request_stop();
}

}  // namespace

CommandSpec pause_command() {
    return {.name = "pause",
            .summary = "pause the running command",
            .run = &run_pause,
            .while_busy = true};
}

CommandSpec resume_command() {
    return {.name = "resume",
            .summary = "resume a paused command",
            .run = &run_resume,
            .while_busy = true};
}

CommandSpec stop_command() {
    return {.name = "stop",
            .summary = "stop the running command (files stay valid)",
            .run = &run_stop,
            .while_busy = true};
}

CommandSpec wait_command() {
    return {.name = "wait",
            .summary = "wait until the running command ends",
            .run = &run_wait,
            .while_busy = true};
}

CommandSpec status_command() {
    return {.name = "status",
            .summary = "what is running, progress and ETA",
            .flags = {json_flag()},
            .run = &print_status,
            .while_busy = true};
}

// The session stops its job; the interpreter stops reading.
CommandSpec quit_command() {
    return {.name = "quit",
            .aliases = {"exit"},
            .summary = "leave jamscope (stops a running job)",
            .run = &run_quit,
            .builtin = &Interpreter::run_quit,
            .while_busy = true};
}

}  // namespace jam::tui
