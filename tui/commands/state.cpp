// Commands that make, show or move the state: packing random, show, inspect particle|contact|
// rattlers, frame, set.
#include <algorithm>
#include <cstdio>

#include "engine/observables.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/language/interpreter.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
using T = ValueType;

namespace {

// ---- packing random ----

void run_packing(CommandContext& ctx, const Command& c) {
    RandomPackingParams p;
    p.n = static_cast<int>(c.integer("n"));
    p.phi = c.number("phi");
    p.seed = static_cast<std::uint64_t>(c.integer("seed"));
    p.size_ratio = c.number("ratio");
    p.large_fraction = c.number("large_fraction");
    p.aspect = c.number("aspect");
    throw_if_problems(p.problems(), c.name);
    // On the worker, so a large packing shows progress and a stop (Ctrl-C) before it is made
    // leaves the state as it was. The message comes from the configuration, not a measured
    // frame: measuring a random, overlapping packing (neighbour list, contacts) is what took a
    // minute and gigabytes at n = 1e7; `show`, `minimize` and the rest measure when needed.
    ctx.launch(
        c,
        [p](Job& job) {
            job.ctx.report({"packing", 0, -1, "placing " + std::to_string(p.n) + " disks"});
            Configuration conf = random_packing(p);
            if (job.ctx.control && job.ctx.control->stop_requested())
                throw InputError("stopped before the packing was made; the state is unchanged");
            job.report << "packing: " << p.n << " disks, phi = " << num(conf.packing_fraction())
                       << ", L = " << num(conf.box.lx()) << ", seed " << p.seed << "\n";
            job.config = std::move(conf);
            job.protocol = "random";
            job.new_story = true;
        },
        false);
}

// ---- show ----

void show_state(CommandContext& ctx, const Command& c) {
    const bool busy = ctx.busy();
    // A running job that has not emitted a frame yet: the state it started from.
    const FramePtr live = busy ? ctx.job_frame() : nullptr;
    const FramePtr f = live ? live : ctx.current_frame();
    if (!f) ctx.require_config("show");
    const std::optional<PhiJ0> j0 = ctx.phi_j0();
    Report r;
    add_observables(r, *f);
    if (j0) r.add("phi_j0", j0->phi_j0);
    r.add("busy", busy);
    if (live)
        r.text("  (live: latest frame of the running command)\n");
    else if (busy)
        r.text("  (the state '" + ctx.progress().command +
               "' started from: it has not emitted a frame yet)\n");
    observable_rows(r, *f);
    if (j0) r.text("  phi_j0        {phi_j0}\n");
    ctx.print(r.render(c.flag("json")));
}

void show_params(CommandContext& ctx, const Command& c) {
    Report r;
    for (const ParameterSpec& p : parameter_table()) {
        r.add(p.name, p.show(ctx.params()));
        r.text("  " + p.name + " = {" + p.name + "}\n");
    }
    ctx.print(r.render(c.flag("json")));
}

void show_run(CommandContext& ctx, const Command& c) {
    const RunInfo run = ctx.run_info();
    Report r;
    r.add("source", run.source).add("frames", run.frames).add("position", run.position);
    r.add("outputs", ctx.outputs().describe());
    r.text("  frames: {source}, at frame {position}\n  outputs: {outputs}");
    ctx.print(r.render(c.flag("json")));
}

void show_history(CommandContext& ctx, const Command& c) {
    Report r;
    r.text("  strain            gamma (box)       sigma_xy          pressure          "
           "energy            z\n");
    std::vector<Report> points;
    for (const HistoryPoint& p : ctx.history()) {
        Report q;
        q.add("strain", p.strain).add("gamma", p.gamma).add("sigma_xy", p.sigma_xy);
        q.add("pressure", p.pressure).add("energy", p.energy).add("z", p.z);
        q.add("phi", p.phi).add("n_contacts", p.n_contacts).add("plastic", p.plastic);
        points.push_back(std::move(q));
        char buf[200];  // a table: the columns line up
        std::snprintf(buf, sizeof buf, "  %-17.10g %-17.10g %-17.10g %-17.10g %-17.10g %.6g%s\n",
                      // + 0.0: a -0 (a strain of zero less the origin) prints as 0
                      p.strain + 0.0, p.gamma + 0.0, p.sigma_xy + 0.0, p.pressure + 0.0,
                      p.energy + 0.0, p.z,
                      p.plastic ? "  plastic" : "");
        r.text(buf);
    }
    r.add("history", points);
    ctx.print(r.render(c.flag("json")));
}

// ---- inspect ----

// Net contact force on particle i: each contact pushes i away from j, f_i = -sum f rij/|rij|.
Vec2 net_force(const Frame& f, int i) {
    Vec2 s = Vec2::Zero();
    for (const Contact& k : f.contacts) {
        if (k.i != i && k.j != i) continue;
        const Vec2 dir = k.rij / k.rij.norm();  // from i to j for k.i == i
        s += (k.i == i ? -1.0 : 1.0) * k.force * dir;
    }
    return s;
}

FramePtr inspected_frame(CommandContext& ctx, const Command& c) {
    const FramePtr f = ctx.current_frame();
    if (!f) ctx.require_config(c.name);
    return f;
}

int particle_index(const Command& c, const Frame& f, size_t arg) {
    const long long i = c.args[arg].integer;
    const int n = f.config.size();
    if (i >= n)
        throw InputError(c.name + ": particle " + std::to_string(i) + " does not exist (0.." +
                         std::to_string(n - 1) + ")");
    return static_cast<int>(i);
}

void inspect_particle(CommandContext& ctx, const Command& c) {
    const FramePtr f = inspected_frame(ctx, c);
    const int n = f->config.size();
    const int i = particle_index(c, *f, 0);
    const auto z = contact_numbers(n, f->contacts);
    const auto rattler = find_rattlers(n, f->contacts);
    const auto pp = particle_pressure(f->config, f->contacts);
    const Vec2 pos = f->config.positions.col(i);
    const Vec2 fn = net_force(*f, i);
    Report r;
    r.add("index", i).add("position", pos).add("diameter", f->config.diameters[i]);
    r.add("species", f->config.species[i]).add("z", z[i]);
    r.add("rattler", static_cast<bool>(rattler[i])).add("pressure", pp[i]);
    r.add("net_force", fn);
    r.note("x", num(pos.x())).note("y", num(pos.y())).note("net", num(fn.norm()));
    r.note("is_rattler", rattler[i] ? ", RATTLER" : "");
    r.text("particle {index}: r = ({x}, {y}), diameter {diameter}, species {species}"
           "{is_rattler}\n  z = {z}, p_i = {pressure}, |net force| = {net}\n");
    std::vector<Report> contacts;
    for (const Contact& k : f->contacts) {
        if (k.i != i && k.j != i) continue;
        Report q;
        q.add("with", k.i == i ? k.j : k.i).add("overlap", k.overlap).add("force", k.force);
        q.text("  contact with {with}: overlap {overlap}, force {force}\n");
        r.text_from(q);
        contacts.push_back(std::move(q));
    }
    r.add("contacts", contacts);
    ctx.print(r.render(c.flag("json")));
}

void check_inspect_contact(const Command& c, std::vector<std::string>& p) {
    if (c.args.size() == 2 && c.args[0].integer == c.args[1].integer)
        p.push_back("I and J must differ");
}

void inspect_contact(CommandContext& ctx, const Command& c) {
    const FramePtr f = inspected_frame(ctx, c);
    int i = particle_index(c, *f, 0), j = particle_index(c, *f, 1);
    if (i == j) throw InputError(c.name + ": I and J must differ");
    if (i > j) std::swap(i, j);
    const Contact* hit = nullptr;
    for (const Contact& k : f->contacts)
        if (k.i == i && k.j == j) hit = &k;
    const Vec2 d = f->config.box.minimum_image(
        Vec2(f->config.positions.col(j) - f->config.positions.col(i)));
    const double s = 0.5 * (f->config.diameters[i] + f->config.diameters[j]);
    Report r;
    r.add("i", i).add("j", j).add("in_contact", hit != nullptr);
    r.add("distance", d.norm()).add("contact_distance", s).add("rij", d);
    r.add("overlap", hit ? hit->overlap : 1.0 - d.norm() / s);
    r.add("force", hit ? hit->force : 0.0);
    r.note("x", num(d.x())).note("y", num(d.y())).note("gap", num(d.norm() / s - 1.0));
    if (hit)
        r.text("contact {i}-{j}: overlap 1 - r/s = {overlap}, force {force}, rij = ({x}, {y})\n");
    else
        r.text("no contact between {i} and {j}: r = {distance}, s = {contact_distance} (gap "
               "{gap} s)\n");
    ctx.print(r.render(c.flag("json")));
}

void inspect_rattlers(CommandContext& ctx, const Command& c) {
    const FramePtr f = inspected_frame(ctx, c);
    const int n = f->config.size();
    const std::vector<bool> rattler = find_rattlers(n, f->contacts);
    std::vector<int> list;
    for (int i = 0; i < n; ++i)
        if (rattler[i]) list.push_back(i);
    Report r;
    r.add("n", n).add("n_rattlers", static_cast<int>(list.size())).add("rattlers", list);
    std::string words;
    for (int i : list) words += " " + std::to_string(i);
    r.note("list", list.empty() ? "" : ":" + words);
    r.text("rattlers: {n_rattlers} of {n} disks (fewer than 3 contacts, removed in turn){list}\n");
    ctx.print(r.render(c.flag("json")));
}

// ---- frame ----

void run_frame(CommandContext& ctx, const Command& c) {
    const RunInfo run = ctx.run_info();
    if (run.frames == 0)
        throw InputError("frame: no run loaded (load a run file, or run shear/train first)");
    const std::string& w = c.args[0].text;
    const long n = run.frames;
    long target = run.position;
    if (w == "next") target = run.position + 1;
    else if (w == "prev") target = run.position - 1;
    else if (w == "first") target = 0;
    else if (w == "last") target = n - 1;
    else target = c.args[0].integer;
    if (target < 0 || target >= n)
        throw InputError("frame: " + std::to_string(target) + " is outside 0.." +
                         std::to_string(n - 1) + " (" + run.source + ")");
    const FramePtr f = ctx.go_to_frame(target);
    Report r;
    r.add("frame", target).add("frames", n);
    add_observables(r, *f);
    r.note("last", std::to_string(n - 1));
    r.text("frame {frame}/{last} ({protocol}, step {step}): strain = {strain} (box "
           "gamma = {gamma}), phi = {phi}, sigma_xy = {sigma_xy}, P = {pressure}, z = {z}");
    ctx.print(r.render(c.flag("json")));
    // `set follow ANALYSIS`: the analysis follows the frame walk, with its default keys.
    const std::string& follow = ctx.params().follow;
    if (follow == "d2min" && target == 0)
        ctx.print("  (follow d2min: frame 0 has no frame before it)");
    else if (follow != "none")
        ctx.run(parse_statement("analyze " + follow + (c.flag("json") ? " --json" : "")).command);
}

// ---- set ----

void run_set(CommandContext& ctx, const Command& c) {
    const auto& table = parameter_table();
    // The parser accepted the name from this table (the PARAM choices).
    const auto p = std::find_if(table.begin(), table.end(),
                                [&](const ParameterSpec& q) { return q.name == c.args[0].text; });
    JAM_ASSERT(p != table.end(), "set: PARAM choices come from parameter_table()");
    ctx.set_param(*p, c.args[1]);
    ctx.print(p->name + " = " + c.args[1].text);
}

}  // namespace

CommandSpec packing_command() {
    return {.name = "packing random",
            .summary = "a random binary packing (overlaps allowed; minimise or train next)",
            .keys = to_value_specs(packing_keys()),
            .example = "packing random n=400 phi=0.84 seed=7",
            .run = &run_packing};
}

CommandSpec show_command() {
    return {.name = "show",
            .summary = "observables of the current state (or params, vars, progress, run)",
            .args = {word("WHAT", T::Enum, "state", "what to show",
                          {"state", "params", "vars", "progress", "run", "history"})},
            .flags = {json_flag()},
            .example = "show --json",
            .while_busy = true,
            // `show vars` is the language's (the variables live in the interpreter).
            .forms = {{"state", &show_state},
                      {"params", &show_params},
                      {"vars", nullptr, &Interpreter::run_show_vars},
                      {"progress", &print_status},
                      {"run", &show_run},
                      {"history", &show_history}}};
}

CommandSpec inspect_particle_command() {
    return {.name = "inspect particle",
            .summary = "one particle: position, diameter, contacts, forces, rattler",
            .args = {required(integer("I", "", "particle index (0-based)", 0))},
            .flags = {json_flag()},
            .run = &inspect_particle};
}

CommandSpec inspect_contact_command() {
    return {.name = "inspect contact",
            .summary = "the contact between particles I and J: overlap, force, branch vector",
            .args = {required(integer("I", "", "first particle", 0)),
                     required(integer("J", "", "second particle", 0))},
            .flags = {json_flag()},
            .run = &inspect_contact,
            .check = &check_inspect_contact};
}

CommandSpec inspect_rattlers_command() {
    return {.name = "inspect rattlers",
            .summary = "the rattlers of the current state: disks left out of the contact network",
            .flags = {json_flag()},
            .details = "A rattler has fewer than 3 contacts once the other rattlers are "
                       "removed;\n`show` counts them (n_rattlers), `render` draws them grey.",
            .example = "inspect rattlers --json",
            .run = &inspect_rattlers};
}

CommandSpec frame_command() {
    return {.name = "frame",
            .summary = "move through the frames of the loaded or last run",
            .args = {required(word("WHICH", T::Int, "",
                                   "frame number (0, 1, ...) or next|prev|first|last",
                                   {"next", "prev", "first", "last"}))},
            .flags = {json_flag()},
            .example = "frame next",
            .run = &run_frame};
}

CommandSpec set_command() {
    CommandSpec s{.name = "set",
                  .summary = "set a session parameter (see `show params`)",
                  .example = "set ftol 1e-12"};
    ValueSpec p = required(word("PARAM", T::Enum, "", "parameter name"));
    for (const ValueSpec& q : parameter_table()) p.choices.push_back(q.name);
    s.args = {p, required(word("VALUE", T::String, "", "new value"))};
    s.run = &run_set;
    return s;
}

}  // namespace jam::tui
