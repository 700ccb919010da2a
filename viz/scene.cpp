#include "viz/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "engine/analysis/d2min.hpp"
#include "engine/analysis/rigidity.hpp"
#include "engine/errors.hpp"
#include "engine/observables.hpp"

namespace jam::viz {

namespace {

struct Rect {
    double x0, y0, x1, y1;
};

// Offsets of the periodic image cells whose copy of the primary cell, grown by `reach`, meets
// `r`. Offsets come from Box::image_offset, so the Lees-Edwards shift is the engine's.
std::vector<Vec2> image_offsets(const Box& box, const Rect& r, double reach) {
    std::vector<Vec2> out;
    const double lx = box.lx(), ly = box.ly();
    const int ny0 = static_cast<int>(std::floor((r.y0 - reach) / ly)) - 1;
    const int ny1 = static_cast<int>(std::ceil((r.y1 + reach) / ly));
    for (int ny = ny0; ny <= ny1; ++ny) {
        const double s = box.image_offset(0, ny).x();
        const int nx0 = static_cast<int>(std::floor((r.x0 - reach - s) / lx)) - 1;
        const int nx1 = static_cast<int>(std::ceil((r.x1 + reach - s) / lx));
        for (int nx = nx0; nx <= nx1; ++nx) {
            const Vec2 o = box.image_offset(nx, ny);
            if (o.x() - reach <= r.x1 && o.x() + lx + reach >= r.x0 && o.y() - reach <= r.y1 &&
                o.y() + ly + reach >= r.y0)
                out.push_back(o);
        }
    }
    return out;
}

// Is p inside the drawn cell (parallelogram of top-edge shift s, or the lab rectangle, s = 0)?
// Each particle has exactly one image inside either shape.
bool inside_cell(const Box& box, double s, const Vec2& p) {
    if (p.y() < 0 || p.y() >= box.ly()) return false;
    const double x = p.x() - p.y() / box.ly() * s;
    return x >= 0 && x < box.lx();
}

bool meets(const Rect& r, double x0, double y0, double x1, double y1, double pad) {
    return std::max(x0, x1) + pad >= r.x0 && std::min(x0, x1) - pad <= r.x1 &&
           std::max(y0, y1) + pad >= r.y0 && std::min(y0, y1) - pad <= r.y1;
}

Rgba with_alpha(Rgba c, double f) {
    c.a = static_cast<std::uint8_t>(std::lround(std::clamp(c.a * f, 0.0, 255.0)));
    return c;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    const auto k = static_cast<std::size_t>(q * double(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

}  // namespace

double drawn_shift(const Frame& frame, BoxFrame box_frame) {
    if (box_frame == BoxFrame::Lab) return 0.0;
    const Box& box = frame.config.box;
    // Any shift that differs by a multiple of L_x is the same lattice; the one chosen keeps the
    // branch of the run's origin, so the cell leans on continuously through box strain 0.5
    // (Box::shift() wraps into [-L_x/2, L_x/2] there, and a drawn cell would jump).
    const long branch = std::lround(frame.strain_origin * box.ly() / box.lx());
    return box.strain() * box.ly() - box.lx() * static_cast<double>(branch);
}

View scene_view(const Frame& frame, const RenderStyle& style, int px, int py, int pw, int ph) {
    const Box& box = frame.config.box;
    Rect r;
    const auto& z = style.zoom_region;
    if (style.zoom_particle >= 0) {
        if (style.zoom_particle >= frame.config.size())
            throw InputError("zoom particle " + std::to_string(style.zoom_particle) +
                             " out of range (N = " + std::to_string(frame.config.size()) + ")");
        const Vec2 c = frame.config.positions.col(style.zoom_particle);
        const double h = style.zoom_half_width;
        r = {c.x() - h, c.y() - h, c.x() + h, c.y() + h};
    } else if (z[2] > z[0] && z[3] > z[1]) {
        r = {z[0], z[1], z[2], z[3]};
    } else {
        // The lab rectangle: the same window for every frame of a run, however far the cell
        // leans (the images fill it; the outline leaves it where it leans out).
        const double m = style.margin * std::max(box.lx(), box.ly());
        r = {-m, -m, box.lx() + m, box.ly() + m};
    }
    // Grow the short side so world and pixel aspect ratios agree (round disks).
    const double want = double(pw) / ph, have = (r.x1 - r.x0) / (r.y1 - r.y0);
    if (have < want) {
        const double grow = 0.5 * ((r.y1 - r.y0) * want - (r.x1 - r.x0));
        r.x0 -= grow;
        r.x1 += grow;
    } else {
        const double grow = 0.5 * ((r.x1 - r.x0) / want - (r.y1 - r.y0));
        r.y0 -= grow;
        r.y1 += grow;
    }
    return View{r.x0, r.y0, r.x1, r.y1, px, py, pw, ph};
}

Positions non_affine_displacement(const Frame& frame, const Frame& reference) {
    const Configuration& c = frame.config;
    const Configuration& r = reference.config;
    if (c.size() != r.size())
        throw InputError("non-affine displacement: frames have " + std::to_string(c.size()) +
                         " and " + std::to_string(r.size()) + " particles");
    const double dgamma = c.box.strain() - r.box.strain();
    Positions d(2, c.size());
    for (int i = 0; i < c.size(); ++i) {
        Vec2 affine = r.positions.col(i);
        affine.x() += dgamma * affine.y();
        d.col(i) = c.box.minimum_image(Vec2(c.positions.col(i)) - affine);
    }
    return d;
}

SceneLegend SceneRenderer::draw(const Frame& frame, const Frame* reference, const RenderStyle& st,
                                int px, int py, int pw, int ph) {
    const Configuration& cfg = frame.config;
    const Box& box = cfg.box;
    const int n = cfg.size();
    SceneLegend legend;
    legend.view = scene_view(frame, st, px, py, pw, ph);
    const View& view = legend.view;
    const Rect vr{view.x0, view.y0, view.x1, view.y1};
    const double dmax = n > 0 ? cfg.diameters.maxCoeff() : 1.0;
    const double reach = 1.5 * dmax + st.chain_max_width;
    const std::vector<Vec2> offsets = image_offsets(box, vr, reach);
    const double shift = drawn_shift(frame, st.box_frame);

    const std::vector<bool> rattler = find_rattlers(n, frame.contacts);
    Positions na;
    if (reference && (st.color_by == ColorBy::NonAffine || st.arrows))
        na = non_affine_displacement(frame, *reference);

    // Per-particle scalar for colour maps.
    std::vector<double> value;
    if (st.color_by == ColorBy::Pressure) {
        value = particle_pressure(cfg, frame.contacts);
        legend.label = "particle pressure p_i";
    } else if (st.color_by == ColorBy::Coordination) {
        const std::vector<int> z = contact_numbers(n, frame.contacts);
        value.assign(z.begin(), z.end());
        legend.label = "contact number z_i";
    } else if (st.color_by == ColorBy::NonAffine) {
        if (!reference)
            throw InputError("colour by non-affine displacement needs a reference frame");
        value.resize(n);
        for (int i = 0; i < n; ++i) value[i] = na.col(i).norm();
        legend.label = "|non-affine displacement| / σ_S";
    } else if (st.color_by == ColorBy::D2min) {
        if (!reference) throw InputError("colour by D2_min needs a reference frame");
        value = d2min(*reference, frame, {.radius = st.d2min_radius}).d2min;
        legend.label = "D²_min / σ_S²";
    }
    // ColorBy::Rigid: cluster index per disk (largest first), -1 floppy. The largest clusters
    // get a colour each; the rest share one, so no colour stands for two clusters.
    std::vector<int> cluster;
    int clusters = 0;
    constexpr int kClusterColors = 6;
    const Rgba kSmallClusters{170, 140, 100, 255};
    if (st.color_by == ColorBy::Rigid) {
        cluster = rigid_clusters(frame).cluster_of;
        std::vector<int> sizes;
        for (int c : cluster)
            if (c >= 0) {
                if (c >= int(sizes.size())) sizes.resize(c + 1, 0);
                ++sizes[c];
            }
        clusters = int(sizes.size());
        legend.key_title = clusters == 0 ? "rigid clusters: none"
                                         : "rigid clusters: " + std::to_string(clusters);
        for (int k = 0; k < std::min(clusters, kClusterColors); ++k)
            legend.key.push_back({categorical(k), "cluster " + std::to_string(k + 1) + ": " +
                                                      std::to_string(sizes[k]) + " disks"});
        if (clusters > kClusterColors) {
            int rest = 0;
            for (int k = kClusterColors; k < clusters; ++k) rest += sizes[k];
            legend.key.push_back({kSmallClusters, std::to_string(clusters - kClusterColors) +
                                                      " smaller: " + std::to_string(rest) +
                                                      " disks"});
        }
        bool floppy = false;
        for (int i = 0; i < n && !floppy; ++i) floppy = cluster[i] < 0 && !rattler[i];
        if (floppy) legend.key.push_back({st.floppy_color, "floppy (no rigid cluster)"});
    } else if (st.color_by == ColorBy::Species) {
        legend.key = {{st.species_colors[0], "small, σ = 1"}, {st.species_colors[1], "large, σ = 1.4"}};
        legend.key_minor = true;
    } else if (st.color_by == ColorBy::Fixed) {
        legend.key = {{st.fixed_color, "every disk (color=fixed)"}};
        legend.key_minor = true;
    }
    if (legend.key.empty()) legend.key_minor = true;  // a rattler entry alone, if any
    if (!value.empty()) {
        legend.has_color_bar = true;
        legend.map = st.color_map;
        legend.range = st.color_range;
        legend.value_max = *std::max_element(value.begin(), value.end());
        if (!(st.color_range.hi > st.color_range.lo)) {
            legend.range.log = false;
            if (st.color_by == ColorBy::Coordination) {
                legend.range.lo = 0;
                legend.range.hi = 8;
            } else {
                legend.range.lo = 0;
                legend.range.hi = std::max(quantile(value, 0.98), 1e-300);
            }
        }
        // Contact forces below min_contact_force are the minimiser's leftover overlaps: a
        // state whose every p_i is of that order has P = 0, and a bar over it would label noise.
        const double floor = st.color_by == ColorBy::Pressure ? st.min_contact_force : 0.0;
        if (st.color_by != ColorBy::Coordination && legend.value_max <= floor) {
            legend.has_color_bar = false;
            legend.color_note = st.color_by == ColorBy::Pressure
                                    ? "p_i = 0: no contact carries force (P = 0)"
                                    : legend.label + " = 0 everywhere";
        }
    }
    if (n > 0 && st.rattlers != RattlerStyle::AsOthers && st.rattlers != RattlerStyle::Hide &&
        std::find(rattler.begin(), rattler.end(), true) != rattler.end() &&
        (!legend.key.empty() || legend.has_color_bar || !legend.color_note.empty()))
        legend.key.push_back({st.rattler_color, "rattler (< 3 contacts)",
                              st.rattlers == RattlerStyle::Hollow});

    // Disks.
    disks_.clear();
    for (int i = 0; i < n; ++i) {
        const bool rat = rattler[i];
        if (rat && st.rattlers == RattlerStyle::Hide) continue;
        DiskInstance d;
        d.radius = float(0.5 * cfg.diameters[i]);
        d.line_width = float(st.outline_width);
        d.line = st.outline_color;
        if (!value.empty())
            d.fill = sample(legend.map, legend.range.normalize(value[i]));
        else if (st.color_by == ColorBy::Species)
            d.fill = st.species_colors[cfg.species[i] > 0 ? 1 : 0];
        else if (st.color_by == ColorBy::Rigid)
            d.fill = cluster[i] < 0                  ? st.floppy_color
                     : cluster[i] < kClusterColors ? categorical(cluster[i])
                                                   : kSmallClusters;
        else
            d.fill = st.fixed_color;
        if (rat && st.rattlers == RattlerStyle::Grey) d.fill = st.rattler_color;
        if (rat && st.rattlers == RattlerStyle::Hollow) {
            d.fill.a = 0;
            d.line_width = float(std::max(st.outline_width, 0.1));
        }
        d.fill = with_alpha(d.fill, st.disk_alpha);
        const Vec2 r = cfg.positions.col(i);
        for (const Vec2& o : offsets) {
            const Vec2 p = r + o;
            if (!meets(vr, p.x(), p.y(), p.x(), p.y(), d.radius)) continue;
            const bool in = inside_cell(box, shift, p);
            if (!st.periodic_images && !in) continue;
            DiskInstance di = d;
            di.x = float(p.x());
            di.y = float(p.y());
            if (!in) {
                di.fill = with_alpha(di.fill, st.outside_alpha);
                di.line = with_alpha(di.line, st.outside_alpha);
            }
            disks_.push_back(di);
        }
    }
    painter_.draw_disks(disks_, view);

    // Bonds, weakest first so strong chains lie on top.
    segs_.clear();
    if (st.contacts != ContactMode::None && !frame.contacts.empty()) {
        const ContactList& cl = frame.contacts;
        double fmean = 0;
        long drawn = 0;
        for (const Contact& c : cl)
            if (c.force >= st.min_contact_force) fmean += c.force, ++drawn;
        fmean /= double(std::max(1L, drawn));
        const double fref = st.chain_reference_force > 0 ? st.chain_reference_force : fmean;
        ColorRange fr = st.force_range;
        if (!(fr.hi > fr.lo)) fr = {0, 3 * fmean, false};
        std::vector<int> order(cl.size());
        std::iota(order.begin(), order.end(), 0);
        const bool chains = st.contacts == ContactMode::ForceChains;
        if (chains && drawn == 0) {
            legend.force_note = "no contact carries force (unjammed)";
        } else if (chains) {
            std::stable_sort(order.begin(), order.end(),
                             [&](int a, int b) { return cl[a].force < cl[b].force; });
            legend.has_force_bar = true;
            legend.force_map = st.force_map;
            legend.force_range = fr;
        }
        for (int k : order) {
            const Contact& c = cl[k];
            if (c.force < st.min_contact_force) continue;
            SegmentInstance s;
            if (chains) {
                const double rel = fref > 0 ? c.force / fref : 0.0;
                const bool weak = rel <= st.weak_threshold;
                if (weak && st.weak == WeakForces::Hide) continue;
                s.half_width = float(0.5 * std::min(st.chain_width * rel, st.chain_max_width));
                s.color = sample(st.force_map, fr.normalize(c.force));
                if (weak && st.weak == WeakForces::Dim)
                    s.color = with_alpha(s.color, st.weak_alpha);
            } else {
                s.half_width = float(0.5 * st.network_width);
                s.color = st.network_color;
            }
            const Vec2 ri = cfg.positions.col(c.i);
            for (const Vec2& o : offsets) {
                const Vec2 p0 = ri + o, p1 = p0 + c.rij;
                if (!meets(vr, p0.x(), p0.y(), p1.x(), p1.y(), s.half_width)) continue;
                const bool in = inside_cell(box, shift, p0);
                if (!st.periodic_images && !in) continue;
                SegmentInstance si = s;
                si.x0 = float(p0.x());
                si.y0 = float(p0.y());
                si.x1 = float(p1.x());
                si.y1 = float(p1.y());
                if (!in) si.color = with_alpha(si.color, st.outside_alpha);
                segs_.push_back(si);
            }
        }
    }

    // Non-affine displacement arrows: shaft plus two barbs, all capsules.
    if (reference && st.arrows && n > 0) {
        double dmax_na = 0;
        for (int i = 0; i < n; ++i) dmax_na = std::max(dmax_na, na.col(i).norm());
        const double scale =
            st.arrow_scale > 0 ? st.arrow_scale : (dmax_na > 0 ? 2.0 / dmax_na : 0.0);
        if (scale > 0) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "arrows: non-affine u × %.3g (max %.2g σ_S)", scale,
                          dmax_na);
            legend.arrow_note = buf;
        }
        const float hw = float(0.5 * st.arrow_width);
        for (int i = 0; i < n && scale > 0; ++i) {
            const Vec2 d = na.col(i) * scale;
            const double len = d.norm();
            if (len < 2 * st.arrow_width) continue;
            const Vec2 u = d / len, nrm(-u.y(), u.x());
            const double head = std::min(0.35 * len, 0.5);
            const Vec2 r = cfg.positions.col(i);
            for (const Vec2& o : offsets) {
                const Vec2 p0 = r + o, p1 = p0 + d;
                if (!meets(vr, p0.x(), p0.y(), p1.x(), p1.y(), head)) continue;
                if (!st.periodic_images && !inside_cell(box, shift, p0)) continue;
                const Vec2 b1 = p1 - head * (u * 0.9 + nrm * 0.5);
                const Vec2 b2 = p1 - head * (u * 0.9 - nrm * 0.5);
                for (const auto& [a, b] : {std::pair{p0, p1}, std::pair{p1, b1}, std::pair{p1, b2}})
                    segs_.push_back({float(a.x()), float(a.y()), float(b.x()), float(b.y()), hw,
                                     st.arrow_color});
            }
        }
    }

    // The particle a zoom centres on: a ring around it, keyed by its number.
    if (st.zoom_particle >= 0 && st.zoom_particle < n) {
        const Vec2 c = cfg.positions.col(st.zoom_particle);
        const double rr = 0.5 * cfg.diameters[st.zoom_particle] + 0.25;
        const Rgba ring{230, 0, 120, 255};
        const float hw = float(0.06 + 0.5 * view.pixel_size());
        constexpr int kSides = 48;
        for (int k = 0; k < kSides; ++k) {
            const double a0 = 2 * std::numbers::pi * k / kSides, a1 = 2 * std::numbers::pi * (k + 1) / kSides;
            segs_.push_back({float(c.x() + rr * std::cos(a0)), float(c.y() + rr * std::sin(a0)),
                             float(c.x() + rr * std::cos(a1)), float(c.y() + rr * std::sin(a1)),
                             hw, ring});
        }
        legend.key.push_back({ring, "particle " + std::to_string(st.zoom_particle), true});
    }

    // The cell outline.
    if (st.draw_box) {
        const Vec2 c[4] = {{0, 0}, {box.lx(), 0}, {box.lx() + shift, box.ly()}, {shift, box.ly()}};
        const float hw = float(0.5 * st.box_line_width);
        for (int k = 0; k < 4; ++k) {
            const Vec2& a = c[k];
            const Vec2& b = c[(k + 1) % 4];
            segs_.push_back(
                {float(a.x()), float(a.y()), float(b.x()), float(b.y()), hw, st.box_color});
        }
    }
    painter_.draw_segments(segs_, view);
    return legend;
}

}  // namespace jam::viz
