// Executors that read or set the state directly: packing, show, inspect, set, status, frame.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/observables.hpp"
#include "tui/outputs.hpp"
#include "tui/session_internal.hpp"

namespace jam::tui {

namespace {

std::string num(double v) { return format_number(v); }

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

}  // namespace

void Session::cmd_packing(const Command& c) {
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
    launch(
        c,
        [this, p](Job& job) {
            job.ctx.report({"packing", 0, -1, "placing " + std::to_string(p.n) + " disks"});
            Configuration conf = random_packing(p);
            if (job.ctx.control && job.ctx.control->stop_requested())
                throw InputError("stopped before the packing was made; the state is unchanged");
            job.report << "packing: " << p.n << " disks, phi = " << num(conf.packing_fraction())
                       << ", L = " << num(conf.box.lx()) << ", seed " << p.seed << "\n";
            job.config = std::move(conf);
            job.protocol = "random";
            std::lock_guard lock(state_mutex_);  // a new packing starts a new story
            history_.clear();
            phi_j0_.reset();
            at_phi_j0_.reset();
            frames_.reset();
            frame_pos_ = -1;
        },
        false);
}

void Session::cmd_show(const Command& c) {
    const std::string what = c.args.empty() ? "state" : c.args[0].text;
    if (what == "progress") return cmd_status(c);
    const bool json = c.flag("json");
    Report r;
    if (what == "params") {
        for (const ParameterSpec& p : parameter_table()) {
            r.add(p.name, p.show(params_));
            r.text("  " + p.name + " = {" + p.name + "}\n");
        }
        print(r.render(json));
        return;
    }
    if (what == "run") {
        std::lock_guard lock(state_mutex_);
        r.add("source", frames_ ? frames_->describe() : "no run loaded");
        r.add("frames", frames_ ? frames_->count() : 0L).add("position", frame_pos_);
        r.add("outputs", outputs_->describe());
        r.text("  frames: {source}, at frame {position}\n  outputs: {outputs}");
        print(r.render(json));
        return;
    }
    if (what == "history") {
        std::vector<Report> points;
        r.text("  strain            gamma (box)       sigma_xy          pressure          "
               "energy            z\n");
        for (const auto& p : history()) {
            Report q;
            q.add("strain", p.strain).add("gamma", p.gamma).add("sigma_xy", p.sigma_xy);
            q.add("pressure", p.pressure).add("energy", p.energy).add("z", p.z);
            q.add("phi", p.phi).add("n_contacts", p.n_contacts).add("plastic", p.plastic);
            points.push_back(std::move(q));
            char buf[200];
            std::snprintf(buf, sizeof buf, "  %-17.10g %-17.10g %-17.10g %-17.10g %-17.10g %.6g%s\n",
                          p.strain, p.gamma, p.sigma_xy, p.pressure, p.energy, p.z,
                          p.plastic ? "  plastic" : "");
            r.text(buf);
        }
        r.add("history", points);
        print(r.render(json));
        return;
    }
    if (what == "vars") throw InputError("show vars: handled by the interpreter");
    // state
    // A running job that has not emitted a frame yet: the state it started from.
    const bool live = worker_.running() && live_->latest() != nullptr;
    FramePtr f = live ? live_frame() : current_frame();
    if (!f) require_config("show");
    std::optional<double> phi_j0;
    {
        std::lock_guard lock(state_mutex_);
        phi_j0 = phi_j0_;
    }
    add_observables(r, *f);
    if (phi_j0) r.add("phi_j0", *phi_j0);
    r.add("busy", worker_.running());
    if (live)
        r.text("  (live: latest frame of the running command)\n");
    else if (worker_.running())
        r.text("  (the state '" + worker_.progress().command +
               "' started from: it has not emitted a frame yet)\n");
    observable_rows(r, *f);
    if (phi_j0) r.text("  phi_j0       {phi_j0}\n");
    print(r.render(json));
}

void Session::check_inspect_contact(const Command& c, std::vector<std::string>& p) {
    if (c.args.size() == 2 && c.args[0].integer == c.args[1].integer)
        p.push_back("I and J must differ");
}

void Session::cmd_inspect(const Command& c) {
    const FramePtr f = current_frame();
    if (!f) require_config(c.name);
    const int n = f->config.size();
    auto index = [&](size_t a) {
        const long long i = c.args[a].integer;
        if (i >= n)
            throw InputError(c.name + ": particle " + std::to_string(i) + " does not exist (0.." +
                             std::to_string(n - 1) + ")");
        return static_cast<int>(i);
    };
    Report r;
    if (c.name == "inspect particle") {
        const int i = index(0);
        const auto z = contact_numbers(n, f->contacts);
        const auto rattler = find_rattlers(n, f->contacts);
        const auto pp = particle_pressure(f->config, f->contacts);
        const Vec2 pos = f->config.positions.col(i);
        const Vec2 fn = net_force(*f, i);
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
    } else {
        int i = index(0), j = index(1);
        if (i == j) throw InputError(c.name + ": I and J must differ");
        if (i > j) std::swap(i, j);
        const Contact* hit = nullptr;
        for (const Contact& k : f->contacts)
            if (k.i == i && k.j == j) hit = &k;
        const Vec2 d = f->config.box.minimum_image(
            Vec2(f->config.positions.col(j) - f->config.positions.col(i)));
        const double s = 0.5 * (f->config.diameters[i] + f->config.diameters[j]);
        r.add("i", i).add("j", j).add("in_contact", hit != nullptr);
        r.add("distance", d.norm()).add("contact_distance", s).add("rij", d);
        r.add("overlap", hit ? hit->overlap : 1.0 - d.norm() / s);
        r.add("force", hit ? hit->force : 0.0);
        r.note("x", num(d.x())).note("y", num(d.y())).note("gap", num(d.norm() / s - 1.0));
        if (hit)
            r.text("contact {i}-{j}: overlap 1 - r/s = {overlap}, force {force}, rij = ({x}, "
                   "{y})\n");
        else
            r.text("no contact between {i} and {j}: r = {distance}, s = {contact_distance} (gap "
                   "{gap} s)\n");
    }
    print(r.render(c.flag("json")));
}

void Session::cmd_set_param(const Command& c) {
    const Value& v = c.args[1];
    const auto& table = parameter_table();
    // The parser accepted the name from this table (the PARAM choices).
    const auto p = std::find_if(table.begin(), table.end(),
                                [&](const ParameterSpec& q) { return q.name == c.args[0].text; });
    JAM_ASSERT(p != table.end(), "set: PARAM choices come from parameter_table()");
    p->assign(params_, v);
    explicit_params_.insert(p->name);
    if (p->energy_model) {
        std::lock_guard lock(state_mutex_);
        current_.reset();  // the energy model changed: re-measure
    }
    print(p->name + " = " + v.text);
}

void Session::cmd_status(const Command& c) {
    const ProgressInfo p = worker_.progress();
    Report r;
    r.add("running", p.running).add("paused", p.paused);
    r.add("command", p.command).add("protocol", p.protocol).add("step", p.step);
    r.add("fraction", p.fraction).add("elapsed_s", p.elapsed_s).add("eta_s", p.eta_s);
    r.add("message", p.message);
    r.note("line", p.running ? p.line()
                             : "idle" + (p.command.empty() ? "" : " (last: " + p.command + ")"));
    r.text("{line}");
    print(r.render(c.flag("json")));
}

void Session::cmd_frame(const Command& c) {
    std::unique_lock lock(state_mutex_);
    if (!frames_ || frames_->count() == 0)
        throw InputError("frame: no run loaded (load a run file, or run shear/train first)");
    const std::string& w = c.args[0].text;
    long target = frame_pos_;
    const long n = frames_->count();
    if (w == "next") target = frame_pos_ + 1;
    else if (w == "prev") target = frame_pos_ - 1;
    else if (w == "first") target = 0;
    else if (w == "last") target = n - 1;
    else target = c.args[0].integer;
    if (target < 0 || target >= n)
        throw InputError("frame: " + std::to_string(target) + " is outside 0.." +
                         std::to_string(n - 1) + " (" + frames_->describe() + ")");
    FramePtr f = frames_->get(target);
    frame_pos_ = target;
    config_ = f->config;
    current_ = f;
    strain_origin_ = f->strain_origin;
    last_step_ = f->step;
    last_protocol_ = f->protocol;
    last_iterations_ = f->obs.iterations;
    last_stop_reason_ = f->obs.stop_reason;
    lock.unlock();
    Report r;
    r.add("frame", target).add("frames", n).add("index", f->index);
    add_observables(r, *f);
    r.note("last", std::to_string(n - 1));
    r.text("frame {frame}/{last} (index {index}, {protocol}, step {step}): strain = {strain} (box "
           "gamma = {gamma}), phi = {phi}, sigma_xy = {sigma_xy}, P = {pressure}, z = {z}");
    print(r.render(c.flag("json")));
    // `set follow ANALYSIS`: the analysis follows the frame walk, with its default keys.
    if (params_.follow == "d2min" && target == 0)
        print("  (follow d2min: frame 0 has no frame before it)");
    else if (params_.follow != "none")
        cmd_analyze(parse_statement("analyze " + params_.follow + (c.flag("json") ? " --json" : ""))
                        .command);
}

}  // namespace jam::tui
