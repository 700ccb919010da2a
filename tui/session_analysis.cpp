// Executors of `analyze rigidity|d2min|forces`: the contact-network analyses of
// engine/analysis on the current state, a frame picked with `frame N`, or two frames of the
// loaded (or last) run. Reports in text and JSON; the force histogram also as a terminal plot
// and a PNG.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/analysis/d2min.hpp"
#include "engine/analysis/force_stats.hpp"
#include "engine/analysis/rigidity.hpp"
#include "tui/braille.hpp"
#include "tui/outputs.hpp"
#include "tui/session_internal.hpp"

namespace jam::tui {

namespace {

std::string num(double v) { return format_number(v); }

void rigidity_report(const Command& c, const Frame& f, std::ostream& os) {
    RigidityParams p;
    p.min_force = c.number("min_force");
    const RigidityResult r = rigid_clusters(f, p);
    std::vector<int> sizes;
    for (const RigidCluster& k : r.clusters)
        if (k.particles.size() >= 3) sizes.push_back(static_cast<int>(k.particles.size()));
    if (c.flag("json")) {
        JsonWriter w(os);
        w.begin_object().field("index", f.index).field("gamma", f.obs.gamma);
        w.field("n", r.n).field("n_rattlers", r.n_rattlers).field("n_network", r.n_network);
        w.field("n_bonds", r.n_bonds).field("independent_bonds", r.independent_bonds);
        w.field("redundant_bonds", r.redundant_bonds).field("n_clusters", r.n_clusters);
        w.field("largest_cluster", r.largest_cluster);
        w.field("largest_cluster_fraction", r.largest_cluster_fraction);
        w.field("percolates", r.percolates).field("floppy_modes", r.floppy_modes);
        w.field("free_dof", r.free_dof);
        w.key("cluster_sizes").begin_array();
        for (int s : sizes) w.value(s);
        w.end_array().end_object();
        return;
    }
    os << "rigidity (pebble game on the fixed periodic box), frame index " << f.index
       << ", gamma = " << num(f.obs.gamma) << "\n";
    os << "  network      " << r.n_network << " of " << r.n << " disks (" << r.n_rattlers
       << " rattlers), " << r.n_bonds << " bonds: " << r.independent_bonds << " independent, "
       << r.redundant_bonds << " redundant\n";
    os << "  clusters     " << r.n_clusters << " rigid clusters of >= 3 disks";
    if (r.largest_cluster > 0)
        os << "; largest " << r.largest_cluster << " disks (" << num(r.largest_cluster_fraction)
           << " of N)";
    os << "\n  percolates   " << (r.percolates ? "yes" : "no");
    if (r.percolates && !r.clusters.empty()) {
        for (const RigidCluster& k : r.clusters)
            if (k.percolates) {
                os << " (a cluster of " << k.particles.size() << " disks wraps the box, winding ("
                   << k.wrap_x << ", " << k.wrap_y << ") cells)";
                break;
            }
    }
    os << "\n  floppy modes " << r.floppy_modes << " (2 N' - independent bonds = " << r.free_dof
       << " zero modes, minus the 2 global translations)\n";
    if (sizes.size() > 1) {
        os << "  sizes       ";
        for (size_t k = 0; k < sizes.size() && k < 12; ++k) os << " " << sizes[k];
        if (sizes.size() > 12) os << " ... (" << sizes.size() << " clusters)";
        os << "\n";
    }
}

void forces_report(const Command& c, const Frame& f, std::ostream& os) {
    ForceStatsParams p;
    p.bins = static_cast<int>(c.integer("bins"));
    p.max_ratio = c.number("max_ratio");
    const ForceStats s = force_stats(f, p);
    if (c.flag("json")) {
        JsonWriter w(os);
        w.begin_object().field("index", f.index).field("gamma", f.obs.gamma);
        w.field("n_contacts", s.n_contacts).field("mean_force", s.mean);
        w.field("max_force", s.max).field("max_ratio", s.max_ratio);
        w.key("edges").begin_array();
        for (double e : s.edges) w.value(e);
        w.end_array().key("density").begin_array();
        for (double d : s.density) w.value(d);
        w.end_array().key("count").begin_array();
        for (int k : s.count) w.value(k);
        w.end_array().key("tail").begin_array();
        for (size_t k = 0; k < s.tail_thresholds.size(); ++k)
            w.begin_object()
                .field("above", s.tail_thresholds[k])
                .field("fraction", s.tail_fraction[k])
                .end_object();
        w.end_array().field("tail_beta", s.tail_beta);
        w.field("n_strong", s.n_strong).field("n_weak", s.n_weak);
        w.field("strong_force_share", s.strong_force_share);
        w.field("strong_pressure_share", s.strong_pressure_share);
        for (const auto& [name, fb] : {std::pair<const char*, const Fabric*>{"fabric", &s.all},
                                       {"fabric_strong", &s.strong},
                                       {"fabric_weak", &s.weak}}) {
            w.key(name).begin_object().field("contacts", fb->contacts);
            w.key("tensor").begin_array();
            for (int a = 0; a < 2; ++a)
                w.begin_array().value(fb->tensor(a, 0)).value(fb->tensor(a, 1)).end_array();
            w.end_array().field("anisotropy", fb->anisotropy).field("angle_deg", fb->angle_deg);
            w.end_object();
        }
        w.end_object();
        return;
    }
    os << "contact forces, frame index " << f.index << ", gamma = " << num(f.obs.gamma) << ": "
       << s.n_contacts << " contacts, <f> = " << num(s.mean)
       << " eps/sigma_S, max f/<f> = " << num(s.max_ratio) << "\n";
    if (s.n_contacts == 0) return;
    os << "  tail         ";
    for (size_t k = 0; k < s.tail_thresholds.size(); ++k)
        os << (k ? ", " : "") << "P(f/<f> > " << num(s.tail_thresholds[k])
           << ") = " << num(s.tail_fraction[k]);
    os << "; exponential rate above <f>: beta = " << num(s.tail_beta) << "\n";
    os << "  strong       " << s.n_strong << " contacts (f > <f>) carry "
       << num(s.strong_force_share) << " of the force, " << num(s.strong_pressure_share)
       << " of the pressure; weak " << s.n_weak << "\n";
    for (const auto& [name, fb] : {std::pair<const char*, const Fabric*>{"fabric all  ", &s.all},
                                   {"fabric strong", &s.strong},
                                   {"fabric weak ", &s.weak}})
        os << "  " << name << " anisotropy " << num(fb->anisotropy) << ", major axis at "
           << num(fb->angle_deg) << " deg, R = [[" << num(fb->tensor(0, 0)) << ", "
           << num(fb->tensor(0, 1)) << "], [" << num(fb->tensor(1, 0)) << ", "
           << num(fb->tensor(1, 1)) << "]]\n";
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
    for (const auto& line : braille_plot(xs, ys, o)) os << line << "\n";
}

}  // namespace

void Session::cmd_analyze(const Command& c) {
    std::ostringstream os;
    if (c.name == "analyze d2min") {
        FramePtr a, b;
        long from = 0, to = 0, count = 0;
        std::string source;
        {
            std::lock_guard lock(state_mutex_);
            if (!frames_ || frames_->count() == 0)
                throw InputError(
                    "analyze d2min: no frames to compare (load a run file, or run shear first; "
                    "from= and to= are frame numbers as in `frame N`)");
            count = frames_->count();
            source = frames_->describe();
            to = c.given("to") ? static_cast<long>(c.integer("to"))
                               : (frame_pos_ >= 0 ? frame_pos_ : count - 1);
            from = c.given("from") ? static_cast<long>(c.integer("from")) : to - 1;
            for (const auto& [key, v] : {std::pair<const char*, long>{"to", to}, {"from", from}})
                if (v < 0 || v >= count)
                    throw InputError(
                        "analyze d2min: " + std::string(key) + "=" + std::to_string(v) +
                        " is outside the frames 0.." + std::to_string(count - 1) + " (" + source +
                        ")" +
                        (std::string(key) == "from" && !c.given("from")
                             ? "; frame " + std::to_string(to) + " has none before it: give from="
                             : ""));
            a = frames_->get(from);
            b = frames_->get(to);
        }
        D2minParams p;
        p.radius = c.number("radius");
        const D2minResult r = d2min(*a, *b, p);
        const int n = static_cast<int>(r.d2min.size());
        std::vector<int> order(n);
        std::iota(order.begin(), order.end(), 0);
        const int top = std::min<int>(n, static_cast<int>(c.integer("top")));
        std::partial_sort(order.begin(), order.begin() + top, order.end(),
                          [&](int x, int y) { return r.d2min[x] > r.d2min[y]; });
        double umean = 0, umax = 0;
        for (int i = 0; i < n; ++i) {
            const double u = r.nonaffine.col(i).norm();
            umean += u / std::max(1, n);
            umax = std::max(umax, u);
        }
        if (c.flag("json")) {
            JsonWriter w(os);
            w.begin_object().field("from", from).field("to", to);
            w.field("gamma_from", a->obs.gamma).field("gamma_to", b->obs.gamma);
            w.field("radius", p.radius).field("n", n).field("d2min_mean", r.mean);
            w.field("d2min_max", r.max).field("d2min_argmax", r.argmax);
            w.field("nonaffine_mean", umean).field("nonaffine_max", umax);
            w.field("contacts_made", static_cast<int>(r.made.size()));
            w.field("contacts_broken", static_cast<int>(r.broken.size()));
            w.key("top").begin_array();
            for (int k = 0; k < top; ++k)
                w.begin_object()
                    .field("index", order[k])
                    .field("d2min", r.d2min[order[k]])
                    .end_object();
            w.end_array();
            for (const auto& [name, list] :
                 {std::pair<const char*, const std::vector<std::pair<int, int>>*>{"made", &r.made},
                  {"broken", &r.broken}}) {
                w.key(name).begin_array();
                for (const auto& [i, j] : *list) w.begin_array().value(i).value(j).end_array();
                w.end_array();
            }
            w.end_object();
        } else {
            os << "d2min: frames " << from << " -> " << to << " (gamma " << num(a->obs.gamma)
               << " -> " << num(b->obs.gamma) << "), radius " << num(p.radius) << " sigma_S, " << n
               << " disks\n";
            os << "  D2_min       mean " << num(r.mean) << ", max " << num(r.max) << " (disk "
               << r.argmax << ")  sigma_S^2\n";
            os << "  non-affine   |u| mean " << num(umean) << ", max " << num(umax)
               << "  sigma_S\n";
            os << "  contacts     made " << r.made.size() << ", broken " << r.broken.size() << "\n";
            if (top > 0) {
                os << "  largest     ";
                for (int k = 0; k < top; ++k)
                    os << " " << order[k] << " (" << num(r.d2min[order[k]]) << ")";
                os << "\n";
            }
        }
        print(os.str());
        return;
    }
    const FramePtr f = current_frame();
    if (!f) require_config(c.name);
    if (c.name == "analyze rigidity") {
        rigidity_report(c, *f, os);
    } else {
        const bool png = c.given("plot");
        if (png) check_writable(c.str("plot"), c.flag("force"), c.name);
        forces_report(c, *f, os);
        if (png) {
            ForceStatsParams p;
            p.bins = static_cast<int>(c.integer("bins"));
            p.max_ratio = c.number("max_ratio");
            const ForceStats s = force_stats(*f, p);
            if (s.n_contacts == 0) throw InputError(c.name + ": no contacts to plot");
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
            if (!renderer_) renderer_ = make_renderer();
            plot_xy_png(*renderer_,
                        "contact forces, frame index " + std::to_string(f->index) + " (" +
                            std::to_string(s.n_contacts) + " contacts)",
                        "f/<f>", "P(f/<f>)", c.str("log") == "y", series, c.str("plot"));
            os << "analyze forces: wrote " << c.str("plot") << "\n";
        }
    }
    print(os.str());
}

}  // namespace jam::tui
