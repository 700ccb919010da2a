// `analyze rigidity|d2min|forces`: the contact-network analyses of engine/analysis on the
// current state, a frame picked with `frame N`, or two frames of the loaded (or last) run.
// Reports in text and JSON; the force histogram also as a terminal plot and a PNG.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "engine/analysis/d2min.hpp"
#include "engine/analysis/force_stats.hpp"
#include "engine/analysis/rigidity.hpp"
#include "tui/outputs/braille_plot.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs/outputs.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace {

void rigidity_report(const CommandContext& ctx, const Command& c, const Frame& f,
                     std::ostream& os) {
    RigidityParams p;
    p.min_force = c.number("min_force");
    const RigidityResult r = rigid_clusters(f, p);
    std::vector<int> sizes;
    for (const RigidCluster& k : r.clusters)
        if (k.particles.size() >= 3) sizes.push_back(static_cast<int>(k.particles.size()));
    Report t;
    add_frame_number(t, ctx);
    t.add("gamma", f.obs.gamma);
    t.add("n", r.n).add("n_rattlers", r.n_rattlers).add("n_network", r.n_network);
    t.add("n_bonds", r.n_bonds).add("independent_bonds", r.independent_bonds);
    t.add("redundant_bonds", r.redundant_bonds).add("n_clusters", r.n_clusters);
    t.add("largest_cluster", r.largest_cluster);
    t.add("largest_cluster_fraction", r.largest_cluster_fraction);
    t.add("percolates", r.percolates).add("floppy_modes", r.floppy_modes);
    t.add("free_dof", r.free_dof);
    t.add("cluster_sizes", sizes);
    t.text("rigidity (pebble game on the fixed periodic box), {frame_words}, gamma = "
           "{gamma}\n");
    t.text("  network      {n_network} of {n} disks ({n_rattlers} rattlers), {n_bonds} bonds: "
           "{independent_bonds} independent, {redundant_bonds} redundant\n");
    t.note("clusters_word", r.n_clusters == 1 ? "cluster" : "clusters");
    t.text("  clusters     {n_clusters} rigid {clusters_word} of >= 3 disks");
    if (r.largest_cluster > 0)
        t.text("; largest {largest_cluster} disks ({largest_cluster_fraction} of N)");
    t.note("yes_no", r.percolates ? "yes" : "no");
    t.text("\n  percolates   {yes_no}");
    if (r.percolates && !r.clusters.empty()) {
        for (const RigidCluster& k : r.clusters)
            if (k.percolates) {
                t.note("wrap", "a cluster of " + std::to_string(k.particles.size()) +
                                   " disks wraps the box, winding (" + std::to_string(k.wrap_x) +
                                   ", " + std::to_string(k.wrap_y) + ") cells");
                t.text(" ({wrap})");
                break;
            }
    }
    t.text("\n  floppy modes {floppy_modes} (2 N' - independent bonds = {free_dof} zero modes, "
           "minus the 2 global translations)\n");
    if (sizes.size() > 1) {
        std::string list;
        for (size_t k = 0; k < sizes.size() && k < 12; ++k) list += " " + std::to_string(sizes[k]);
        if (sizes.size() > 12) list += " ... (" + std::to_string(sizes.size()) + " clusters)";
        t.note("sizes", list).text("  sizes       {sizes}\n");
    }
    os << t.render(c.flag("json"));
}

// A fabric tensor, with its text row under `label`.
Report fabric_report(const Fabric& fb, const std::string& label) {
    Report r;
    r.add("contacts", fb.contacts).add("tensor", fb.tensor);
    r.add("anisotropy", fb.anisotropy).add("angle_deg", fb.angle_deg);
    const auto num = [](double v) { return format_number(v); };
    r.note("r", "[[" + num(fb.tensor(0, 0)) + ", " + num(fb.tensor(0, 1)) + "], [" +
                    num(fb.tensor(1, 0)) + ", " + num(fb.tensor(1, 1)) + "]]");
    r.text("  " + label + " anisotropy {anisotropy}, major axis at {angle_deg} deg, R = {r}\n");
    return r;
}

// The force statistics of the frame with the command's bins= and max_ratio=.
ForceStats command_force_stats(const Command& c, const Frame& f) {
    ForceStatsParams p;
    p.bins = static_cast<int>(c.integer("bins"));
    p.max_ratio = c.number("max_ratio");
    return force_stats(f, p);
}

void forces_report(const CommandContext& ctx, const Command& c, const Frame& f,
                   const ForceStats& s, std::ostream& os) {
    std::vector<Report> tail;
    for (size_t k = 0; k < s.tail_thresholds.size(); ++k) {
        Report q;
        q.add("above", s.tail_thresholds[k]).add("fraction", s.tail_fraction[k]);
        q.text(std::string(k ? ", " : "") + "P(f/<f> > {above}) = {fraction}");
        tail.push_back(std::move(q));
    }
    const Report all = fabric_report(s.all, "fabric all  ");
    const Report strong = fabric_report(s.strong, "fabric strong");
    const Report weak = fabric_report(s.weak, "fabric weak ");
    Report t;
    add_frame_number(t, ctx);
    t.add("gamma", f.obs.gamma);
    t.add("n_contacts", s.n_contacts).add("mean_force", s.mean);
    t.add("max_force", s.max).add("max_ratio", s.max_ratio);
    t.add("edges", s.edges).add("density", s.density).add("count", s.count);
    t.add("tail", tail).add("tail_beta", s.tail_beta);
    t.add("n_strong", s.n_strong).add("n_weak", s.n_weak);
    t.add("strong_force_share", s.strong_force_share);
    t.add("strong_pressure_share", s.strong_pressure_share);
    t.add("fabric", all).add("fabric_strong", strong).add("fabric_weak", weak);
    t.text("contact forces, {frame_words}, gamma = {gamma}: {n_contacts} contacts, <f> = "
           "{mean_force} eps/sigma_S, max f/<f> = {max_ratio}\n");
    if (s.n_contacts > 0) {
        t.text("  tail         ");
        for (const Report& q : tail) t.text_from(q);
        t.text("; exponential rate above <f>: beta = {tail_beta}\n");
        t.text("  strong       {n_strong} contacts (f > <f>) carry {strong_force_share} of the "
               "force, {strong_pressure_share} of the pressure; weak {n_weak}\n");
        t.text_from(all).text_from(strong).text_from(weak);
        std::vector<double> xs, ys;
        for (size_t k = 0; k < s.density.size(); ++k) {
            xs.push_back(0.5 * (s.edges[k] + s.edges[k + 1]));
            ys.push_back(s.density[k]);
        }
        BrailleOptions o;
        o.cols = static_cast<int>(c.integer("width"));
        o.rows = static_cast<int>(c.integer("height"));
        o.log_y = c.str("log") == "y";
        o.title = std::string("P(f/<f>)") + (o.log_y ? " (log)" : "") + " against f/<f>";
        std::string plot;
        for (const auto& line : braille_plot(xs, ys, o)) plot += line + "\n";
        t.note("plot", plot).text("{plot}");
    }
    os << t.render(c.flag("json"));
}

// The current state, or the frame `frame N` moved to.
FramePtr analysed_frame(CommandContext& ctx, const Command& c) {
    const FramePtr f = ctx.current_frame();
    if (!f) ctx.require_config(c.name);
    return f;
}

void analyze_rigidity(CommandContext& ctx, const Command& c) {
    const FramePtr f = analysed_frame(ctx, c);
    std::ostringstream os;
    rigidity_report(ctx, c, *f, os);
    ctx.print(os.str());
}

void analyze_d2min(CommandContext& ctx, const Command& c) {
    const RunInfo run = ctx.run_info();
    if (run.frames == 0)
        throw InputError(
            "analyze d2min: no frames to compare (load a run file, or run shear first; "
            "from= and to= are frame numbers as in `frame N`)");
    const long count = run.frames;
    const long to = c.given("to") ? static_cast<long>(c.integer("to"))
                                  : (run.position >= 0 ? run.position : count - 1);
    if (to == 0 && !c.given("from"))
        throw InputError("analyze d2min: frame 0 is the first frame of the run (" + run.source +
                         "): there is no frame before it to compare with; move on (`frame "
                         "next`) or give to=N, or from= and to=");
    const long from = c.given("from") ? static_cast<long>(c.integer("from")) : to - 1;
    for (const auto& [key, v] : {std::pair<const char*, long>{"to", to}, {"from", from}})
        if (v < 0 || v >= count)
            throw InputError(
                "analyze d2min: " + std::string(key) + "=" + std::to_string(v) +
                " is outside the frames 0.." + std::to_string(count - 1) + " (" +
                run.source + ")");
    const FramePtr a = ctx.run_frame(from), b = ctx.run_frame(to);
    D2minParams p;
    p.radius = c.number("radius");
    const D2minResult r = d2min(*a, *b, p);
    const int n = static_cast<int>(r.d2min.size());
    const std::vector<int> order = largest_d2min(r, static_cast<int>(c.integer("top")));
    const int top = static_cast<int>(order.size());
    const double umean = r.nonaffine_mean, umax = r.nonaffine_max;
    Report t;
    t.add("from", from).add("to", to);
    t.add("gamma_from", a->obs.gamma).add("gamma_to", b->obs.gamma);
    t.add("radius", p.radius).add("n", n).add("d2min_mean", r.mean);
    t.add("d2min_max", r.max).add("d2min_argmax", r.argmax);
    t.add("nonaffine_mean", umean).add("nonaffine_max", umax);
    t.add("contacts_made", static_cast<int>(r.made.size()));
    t.add("contacts_broken", static_cast<int>(r.broken.size()));
    std::vector<Report> largest;
    std::string largest_text;
    for (int k = 0; k < top; ++k) {
        Report q;
        q.add("index", order[k]).add("d2min", r.d2min[order[k]]);
        largest_text += " " + q.text_of("index") + " (" + q.text_of("d2min") + ")";
        largest.push_back(std::move(q));
    }
    t.add("top", largest).add("made", r.made).add("broken", r.broken);
    t.text("d2min: frames {from} -> {to} (gamma {gamma_from} -> {gamma_to}), radius {radius} "
           "sigma_S, {n} disks\n");
    t.text("  D2_min       mean {d2min_mean}, max {d2min_max} (disk {d2min_argmax})  "
           "sigma_S^2\n");
    t.text("  non-affine   |u| mean {nonaffine_mean}, max {nonaffine_max}  sigma_S\n");
    t.text("  contacts     made {contacts_made}, broken {contacts_broken}\n");
    if (top > 0) t.note("largest", largest_text).text("  largest     {largest}\n");
    ctx.print(t.render(c.flag("json")));
}

void analyze_forces(CommandContext& ctx, const Command& c) {
    const FramePtr f = analysed_frame(ctx, c);
    std::ostringstream os;
    const bool png = c.given("plot");
    if (png) check_writable(ctx, c.str("plot"), c.flag("force"), c.name);
    const ForceStats s = command_force_stats(c, *f);
    forces_report(ctx, c, *f, s, os);
    if (png) {
        if (s.n_contacts == 0) throw InputError(c.name + ": no contacts to plot");
        Report words;
        add_frame_number(words, ctx);
        const std::string frame_words = words.text_of("frame_words");
        XYSeries hist{"P(f/<f>)", {}, {}, true}, fit{"exp. tail fit", {}, {}, false};
        for (size_t k = 0; k < s.density.size(); ++k) {
            hist.x.push_back(0.5 * (s.edges[k] + s.edges[k + 1]));
            hist.y.push_back(s.density[k]);
        }
        // P(x) = P(x > 1) beta exp(-beta (x - 1)) above x = 1: the fitted tail.
        const double p1 = double(s.n_strong) / s.n_contacts;
        for (int k = 0; k <= 40 && s.tail_beta > 0; ++k) {
            const double x = 1.0 + k * (s.edges.back() - 1.0) / 40.0;
            fit.x.push_back(x);
            fit.y.push_back(p1 * s.tail_beta * std::exp(-s.tail_beta * (x - 1.0)));
        }
        std::vector<XYSeries> series = {hist};
        if (!fit.x.empty()) series.push_back(fit);
        plot_xy_png(ctx.renderer(),
                    "contact forces, " + frame_words + " (" +
                        std::to_string(s.n_contacts) + " contacts)",
                    "f/<f>", "P(f/<f>)", c.str("log") == "y", series, c.str("plot"));
        os << "analyze forces: wrote " << c.str("plot") << "\n";
    }
    ctx.print(os.str());
}

}  // namespace

CommandSpec analyze_rigidity_command() {
    return {.name = "analyze rigidity",
            .summary = "rigid clusters (pebble game): largest cluster, percolation, floppy modes",
            .keys = to_value_specs(rigidity_keys()),
            .flags = {json_flag()},
            .details =
                "The current state or frame. Rattlers removed; counted on the fixed periodic "
                "box\n(Ross matroid): floppy_modes excludes the 2 global translations; clusters "
                "of\n>= 3 disks count, and percolate when they wrap the box.",
            .example = "analyze rigidity --json",
            .run = &analyze_rigidity};
}

CommandSpec analyze_d2min_command() {
    return {.name = "analyze d2min",
            .summary = "D2_min (Falk & Langer) and non-affine displacements between two frames",
            .keys = to_value_specs(d2min_keys()),
            .flags = {json_flag()},
            .details =
                "Frames are those `frame N` moves through (a loaded run file, or the last run).",
            .example = "analyze d2min from=10 to=11 radius=2.5",
            .run = &analyze_d2min};
}

CommandSpec analyze_forces_command() {
    std::vector<ValueSpec> keys = to_value_specs(force_keys());
    for (ValueSpec k : {word("plot", ValueType::Path, "", "also write the histogram as a PNG"),
                        enumeration("log", "y", "terminal and PNG plot axes", {"none", "y"}),
                        integer("width", "60", "terminal: columns", 10, 1000),
                        integer("height", "12", "terminal: rows", 4, 500)})
        keys.push_back(std::move(k));
    return {.name = "analyze forces",
            .summary = "contact forces: P(f/<f>), tail, strong/weak network, fabric anisotropy",
            .keys = keys,
            .flags = {json_flag(), force_flag()},
            .example = "analyze forces plot=forces.png",
            .run = &analyze_forces};
}

}  // namespace jam::tui
