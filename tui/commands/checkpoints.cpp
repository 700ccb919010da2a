#include "tui/commands/checkpoints.hpp"

#include "engine/newton.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

CheckpointStamp checkpoint_stamp(CommandContext& ctx) {
    CheckpointStamp st;
    for (const ParameterSpec& p : parameter_table())
        if (p.physics()) st.settings[p.name] = p.number(ctx.params());
    st.minimizer = minimizer_name(ctx.params().newton);
    st.outputs = &ctx.outputs();
    return st;
}

RunCheckpoint read_continue_checkpoint(CommandContext& ctx, const Command& c,
                                       const std::string& protocol, const std::string& run_kind,
                                       std::initializer_list<const char*> from_file) {
    const std::string path = c.str("continue");
    for (const char* k : from_file)
        if (c.given(k))
            throw InputError(protocol + " continue: " + k + "= comes from the checkpoint; drop it");
    RunCheckpoint ck = read_run_checkpoint(path, protocol + " continue");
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
        const auto it = ck.settings.find(s.name);
        if (it == ck.settings.end()) continue;
        recorded = true;
        if (it->second == s.number(ctx.params())) continue;
        if (ctx.set_explicitly(s.name))
            throw InputError(protocol + " continue: " + path + " was run with " + s.name + " = " +
                             s.text(it->second) + ", but `set " + s.name + " " +
                             s.text(s.number(ctx.params())) + "` is in force; `set " + s.name +
                             " " + s.text(it->second) + "` to continue it, or start a new run");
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

void restore_checkpoint(CommandContext& ctx, const RunCheckpoint& ck,
                        const std::string& protocol) {
    if (ck.run_path) {
        ctx.outputs().append_run(*ck.run_path, ck.run_frames, ck.run_every);
        ctx.print(protocol + " continue: " + *ck.run_path + " cut back to " +
                  std::to_string(ck.run_frames) + " rows and continued");
    }
    ctx.continue_from(ck.config, ck.frame_counter);
}

}  // namespace jam::tui
