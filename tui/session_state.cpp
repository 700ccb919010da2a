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
    std::ostringstream os;
    JsonWriter w(os);
    if (what == "params") {
        if (json) w.begin_object();
        for (const ParameterSpec& p : parameter_table()) {
            const std::string v = p.show(params_);
            if (json) w.field(p.name, v);
            else os << "  " << p.name << " = " << v << "\n";
        }
        if (json) w.end_object();
        print(os.str());
        return;
    }
    if (what == "run") {
        std::lock_guard lock(state_mutex_);
        const std::string d = frames_ ? frames_->describe() : "no run loaded";
        if (json) {
            w.begin_object().field("source", d);
            w.field("frames", frames_ ? frames_->count() : 0L).field("position", frame_pos_);
            w.field("outputs", outputs_->describe());
            w.end_object();
        } else {
            os << "  frames: " << d << ", at frame " << frame_pos_ << "\n  outputs: "
               << outputs_->describe();
        }
        print(os.str());
        return;
    }
    if (what == "history") {
        const auto h = history();
        if (json) {
            w.begin_object().key("history").begin_array();
            for (const auto& p : h) {
                w.begin_object().field("strain", p.strain).field("gamma", p.gamma);
                w.field("sigma_xy", p.sigma_xy);
                w.field("pressure", p.pressure).field("energy", p.energy).field("z", p.z);
                w.field("phi", p.phi).field("n_contacts", p.n_contacts);
                w.field("plastic", p.plastic).end_object();
            }
            w.end_array().end_object();
        } else {
            os << "  strain            gamma (box)       sigma_xy          pressure          "
                  "energy            z\n";
            char buf[200];
            for (const auto& p : h) {
                std::snprintf(buf, sizeof buf,
                              "  %-17.10g %-17.10g %-17.10g %-17.10g %-17.10g %.6g%s\n",
                              p.strain, p.gamma, p.sigma_xy, p.pressure, p.energy, p.z,
                              p.plastic ? "  plastic" : "");
                os << buf;
            }
        }
        print(os.str());
        return;
    }
    if (what == "vars") throw InputError("show vars: handled by the interpreter");
    // state
    // A running job that has not emitted a frame yet: the state it started from.
    const bool live = worker_.running() && live_->latest() != nullptr;
    FramePtr f = live ? live_frame() : current_frame();
    if (!f) require_config("show");
    if (json) {
        w.begin_object();
        write_observables_json(w, *f);
        {
            std::lock_guard lock(state_mutex_);
            if (phi_j0_) w.field("phi_j0", *phi_j0_);
        }
        w.field("busy", worker_.running());
        w.end_object();
    } else {
        if (live) os << "  (live: latest frame of the running command)\n";
        else if (worker_.running())
            os << "  (the state '" << worker_.progress().command
               << "' started from: it has not emitted a frame yet)\n";
        write_observables_text(os, *f);
        std::lock_guard lock(state_mutex_);
        if (phi_j0_) os << "  phi_j0       " << num(*phi_j0_) << "\n";
    }
    print(os.str());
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
    const bool json = c.flag("json");
    std::ostringstream os;
    JsonWriter w(os);
    if (c.name == "inspect particle") {
        const int i = index(0);
        const auto z = contact_numbers(n, f->contacts);
        const auto rattler = find_rattlers(n, f->contacts);
        const auto pp = particle_pressure(f->config, f->contacts);
        const Vec2 r = f->config.positions.col(i);
        const Vec2 fn = net_force(*f, i);
        if (json) {
            w.begin_object().field("index", i).key("position").begin_array().value(r.x());
            w.value(r.y()).end_array().field("diameter", f->config.diameters[i]);
            w.field("species", f->config.species[i]).field("z", z[i]);
            w.field("rattler", static_cast<bool>(rattler[i])).field("pressure", pp[i]);
            w.key("net_force").begin_array().value(fn.x()).value(fn.y()).end_array();
            w.key("contacts").begin_array();
        } else {
            os << "particle " << i << ": r = (" << num(r.x()) << ", " << num(r.y())
               << "), diameter " << num(f->config.diameters[i]) << ", species "
               << f->config.species[i] << (rattler[i] ? ", RATTLER" : "") << "\n  z = " << z[i]
               << ", p_i = " << num(pp[i]) << ", |net force| = " << num(fn.norm()) << "\n";
        }
        for (const Contact& k : f->contacts) {
            if (k.i != i && k.j != i) continue;
            const int other = k.i == i ? k.j : k.i;
            if (json) {
                w.begin_object().field("with", other).field("overlap", k.overlap);
                w.field("force", k.force).end_object();
            } else {
                os << "  contact with " << other << ": overlap " << num(k.overlap) << ", force "
                   << num(k.force) << "\n";
            }
        }
        if (json) w.end_array().end_object();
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
        if (json) {
            w.begin_object().field("i", i).field("j", j).field("in_contact", hit != nullptr);
            w.field("distance", d.norm()).field("contact_distance", s);
            w.key("rij").begin_array().value(d.x()).value(d.y()).end_array();
            w.field("overlap", hit ? hit->overlap : 1.0 - d.norm() / s);
            w.field("force", hit ? hit->force : 0.0).end_object();
        } else if (hit) {
            os << "contact " << i << "-" << j << ": overlap 1 - r/s = " << num(hit->overlap)
               << ", force " << num(hit->force) << ", rij = (" << num(d.x()) << ", "
               << num(d.y()) << ")\n";
        } else {
            os << "no contact between " << i << " and " << j << ": r = " << num(d.norm())
               << ", s = " << num(s) << " (gap " << num(d.norm() / s - 1.0) << " s)\n";
        }
    }
    print(os.str());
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
    std::ostringstream os;
    if (c.flag("json")) {
        JsonWriter w(os);
        w.begin_object().field("running", p.running).field("paused", p.paused);
        w.field("command", p.command).field("protocol", p.protocol).field("step", p.step);
        w.field("fraction", p.fraction).field("elapsed_s", p.elapsed_s).field("eta_s", p.eta_s);
        w.field("message", p.message).end_object();
    } else if (p.running) {
        os << p.line();
    } else {
        os << "idle" << (p.command.empty() ? "" : " (last: " + p.command + ")");
    }
    print(os.str());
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
    std::ostringstream os;
    if (c.flag("json")) {
        JsonWriter jw(os);
        jw.begin_object().field("frame", target).field("frames", n).field("index", f->index);
        write_observables_json(jw, *f);
        jw.end_object();
    } else {
        os << "frame " << target << "/" << n - 1 << " (index " << f->index << ", " << f->protocol
           << ", step " << f->step << "): strain = " << num(f->obs.gamma - f->strain_origin)
           << " (box gamma = " << num(f->obs.gamma) << "), phi = " << num(f->obs.phi)
           << ", sigma_xy = " << num(f->obs.sigma_xy) << ", P = " << num(f->obs.pressure)
           << ", z = " << num(f->obs.z);
    }
    print(os.str());
    // `set follow ANALYSIS`: the analysis follows the frame walk, with its default keys.
    if (params_.follow == "d2min" && target == 0)
        print("  (follow d2min: frame 0 has no frame before it)");
    else if (params_.follow != "none")
        cmd_analyze(parse_statement("analyze " + params_.follow + (c.flag("json") ? " --json" : ""))
                        .command);
}

}  // namespace jam::tui
