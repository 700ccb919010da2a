#include "tui/commands/checkpoints.hpp"

#include "tui/outputs.hpp"
#include "tui/session.hpp"
#if JAM_TUI_HAVE_IO
#include "storage/checkpoint.hpp"
#endif

namespace jam::tui {

#if JAM_TUI_HAVE_IO
void stamp_run_position(const Outputs* outputs, io::Checkpoint& ck) {
    if (const auto pos = outputs->run_position()) {
        ck.texts["run_path"] = pos->path;
        ck.integers["run_every"] = pos->every;
        ck.run_frames = pos->frames;
    }
}

void put_physics_settings(const SessionParams& s, io::Checkpoint& ck) {
    for (const ParameterSpec& p : parameter_table())
        if (p.physics()) ck.numbers["setting." + p.name] = p.number(s);
    ck.texts["minimizer"] = minimizer_name(s.newton);  // for a reader of the file
}

io::Checkpoint read_continue_checkpoint(CommandContext& ctx, const Command& c,
                                        const std::string& protocol, const std::string& run_kind,
                                        std::initializer_list<const char*> from_file) {
    const std::string path = c.str("continue");
    for (const char* k : from_file)
        if (c.given(k))
            throw InputError(protocol + " continue: " + k + "= comes from the checkpoint; drop it");
    io::Checkpoint ck = io::read_checkpoint(path);
    if (ck.protocol != protocol)
        throw InputError(protocol + " continue: " + path + " is a checkpoint of '" + ck.protocol +
                         "', not of " + run_kind);
    // The continued run uses the settings it started with. One the user set explicitly in this
    // session to something else is a conflict, not something to override silently.
    SessionParams adopted = ctx.params();
    std::string changed;
    bool recorded = false;
    for (const ParameterSpec& s : parameter_table()) {
        if (!s.physics()) continue;
        const auto it = ck.numbers.find("setting." + s.name);
        if (it == ck.numbers.end()) continue;
        recorded = true;
        if (it->second == s.number(ctx.params())) continue;
        if (ctx.set_explicitly(s.name))
            throw InputError(protocol + " continue: " + path + " was run with " + s.name + " = " +
                             s.text(it->second) + ", but `set " + s.name + " " +
                             s.text(s.number(ctx.params())) + "` is in force; `set " + s.name + " " +
                             s.text(it->second) + "` to continue it, or start a new run");
        try {
            s.set_number(adopted, it->second);
        } catch (const InputError& e) {
            throw InputError(protocol + " continue: " + path + ": " + e.what());
        }
        changed += std::string(changed.empty() ? "" : ", ") + s.name + " = " + s.text(it->second);
    }
    if (!recorded)
        ctx.print(protocol + " continue: " + path +
              " does not record its pair potential and minimiser settings (an older "
              "jamscope wrote it); continuing with this session's");
    if (!changed.empty()) {
        ctx.adopt_params(adopted);
        ctx.print(protocol + " continue: using the checkpoint's settings: " + changed);
    }
    return ck;
}

void restore_checkpoint(CommandContext& ctx, const io::Checkpoint& ck, const std::string& protocol) {
    const auto run = ck.texts.find("run_path");
    if (run != ck.texts.end()) {
        const auto every = ck.integers.find("run_every");
        ctx.outputs().append_run(run->second, ck.run_frames,
                             every == ck.integers.end() ? 1 : every->second);
        ctx.print(protocol + " continue: " + run->second + " cut back to " +
              std::to_string(ck.run_frames) + " rows and continued");
    }
    const auto fc = ck.integers.find("frame_counter");
    ctx.continue_from(ck.config, fc != ck.integers.end() ? std::optional<long>(fc->second)
                                                         : std::nullopt);
}
#endif

}  // namespace jam::tui
