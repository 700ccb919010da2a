// Pictures and movies through jam_viz.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/errors.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/outputs/braille_plot.hpp"
#include "tui/outputs/slot.hpp"

#if JAM_TUI_HAVE_VIZ
#include "viz/movie.hpp"
#include "viz/plot.hpp"
#include "viz/renderer.hpp"
#include "viz/sinks.hpp"
#endif

namespace jam::tui {

bool have_renderer() { return JAM_TUI_HAVE_VIZ; }

const std::vector<std::string>& preview_colorings() {
    static const std::vector<std::string> modes = [] {
        std::vector<std::string> m;
        for (const Coloring& c : coloring_table())
            if (!c.against_previous) m.emplace_back(c.name);
        m.emplace_back("forces");
        return m;
    }();
    return modes;
}

PictureOptions picture_options(const Command& c) {
    PictureOptions o;
    o.width = static_cast<int>(c.integer("width"));
    o.height = static_cast<int>(c.integer("height"));
    o.color = coloring(c.str("color"));
    o.contacts = c.boolean("contacts");
    // Force chains would cover the colourings that are the point of the picture.
    const bool hides = o.color.by == viz::ColorBy::Rigid || o.color.by == viz::ColorBy::D2min ||
                       o.color.by == viz::ColorBy::NonAffine;
    o.forces = c.given("forces") ? c.boolean("forces") : !hides;
    o.rattlers = c.boolean("rattlers");
    o.overlay = c.boolean("overlay");
    o.images = c.boolean("images");
    o.zoom = static_cast<int>(c.integer("zoom"));
    o.zoom_width = c.number("zoom_width");
    return o;
}

#if !JAM_TUI_HAVE_VIZ

class Renderer {};

namespace {
[[noreturn]] void no_viz(const std::string& what) {
    throw InputError(what + ": this jamscope was built without the renderer (jam_viz)");
}
}  // namespace

std::shared_ptr<Renderer> make_renderer() { return std::make_shared<Renderer>(); }
void render_png(Renderer&, const Frame&, const std::vector<HistoryPoint>&, const PictureOptions&,
                const std::string&, const Frame*) {
    no_viz("render");
}
void plot_xy_png(Renderer&, const std::string&, const std::string&, const std::string&, bool,
                 const std::vector<XYSeries>&, const std::string&) {
    no_viz("plot");
}
void plot_png(Renderer&, const std::vector<HistoryPoint>&, const std::string&, const std::string&,
              const std::string&) {
    no_viz("plot");
}
RgbImage render_preview(Renderer&, const Frame& frame, const PreviewView&, int width, int height) {
    return rasterize_preview(frame, width, height);
}
void Outputs::open_movie(const std::string&, const PictureOptions&, int, long, long, bool) {
    no_viz("record");
}
void Outputs::plan_run(const std::string&, const std::vector<double>&, double) {}

#else

// The GL context is made on first use, on the thread that renders (the console's).
class Renderer {
  public:
    // The context is made current on every use: the dashboard's preview and the session's
    // `render` each own one on the same thread.
    viz::Renderer& get() {
        if (!r_) r_ = std::make_unique<viz::Renderer>();
        else r_->context().make_current();
        return *r_;
    }

  private:
    std::unique_ptr<viz::Renderer> r_;
};

namespace {

viz::RenderStyle to_style(const PictureOptions& o) {
    viz::RenderStyle s;
    s.width = o.width;
    s.height = o.height;
    s.color_by = o.color.by;
    s.contacts = o.forces     ? viz::ContactMode::ForceChains
                 : o.contacts ? viz::ContactMode::Network
                              : viz::ContactMode::None;
    s.rattlers = o.rattlers ? viz::RattlerStyle::Grey : viz::RattlerStyle::Hide;
    s.overlay.enabled = o.overlay;
    s.periodic_images = o.images;
    s.overlay.log_gamma = o.log_axes;
    s.zoom_particle = o.zoom;
    s.zoom_half_width = o.zoom_width;
    return s;
}

viz::StressStrainHistory to_history(const std::vector<HistoryPoint>& h) {
    viz::StressStrainHistory out;
    out.reserve(h.size());
    for (const auto& p : h) out.push_back({p.strain, p.sigma_xy, p.plastic});
    return out;
}

}  // namespace

std::shared_ptr<Renderer> make_renderer() { return std::make_shared<Renderer>(); }

RgbImage render_preview(Renderer& r, const Frame& frame, const PreviewView& view, int width,
                        int height) {
    // 3x3 supersampling: a disk of 1.4 sigma_S covers a few terminal pixels at n ~ 1000, and the
    // box filter keeps its outline and the thin chains visible as shades rather than aliasing.
    constexpr int kSuper = 3;
    RgbImage out;
    out.width = std::max(1, width);
    out.height = std::max(1, height);
    out.rgb.assign(3 * static_cast<size_t>(out.width) * out.height, 255);
    if (frame.config.size() == 0) return out;
    viz::RenderStyle s;
    s.width = std::min(viz::kMaxImageSide, kSuper * out.width);
    s.height = std::min(viz::kMaxImageSide, kSuper * out.height);
    s.overlay.enabled = false;
    s.margin = 0.01;
    s.outline_width = 0.06;
    s.rattlers = viz::RattlerStyle::Grey;
    if (view.color == "forces") {
        s.color_by = viz::ColorBy::Fixed;
        s.fixed_color = {225, 230, 238, 255};
        s.rattler_color = {240, 240, 240, 255};
        s.contacts = viz::ContactMode::ForceChains;
        s.chain_width = 0.3;
    } else {
        s.color_by = coloring(view.color).by;
    }
    if (view.zoom > 1) {
        const Box& b = frame.config.box;
        const double h = 0.5 * std::max(b.lx(), b.ly()) / view.zoom;
        s.zoom_region = {view.cx - h, view.cy - h, view.cx + h, view.cy + h};
    }
    const viz::Image img = r.get().render(frame, s);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            int sum[3] = {0, 0, 0}, count = 0;
            for (int dy = 0; dy < kSuper; ++dy)
                for (int dx = 0; dx < kSuper; ++dx) {
                    const int sx = x * kSuper + dx, sy = y * kSuper + dy;
                    if (sx >= img.width || sy >= img.height) continue;
                    const viz::Rgba c = img.at(sx, sy);
                    sum[0] += c.r, sum[1] += c.g, sum[2] += c.b, ++count;
                }
            if (count)
                out.set(x, y, static_cast<std::uint8_t>(sum[0] / count),
                        static_cast<std::uint8_t>(sum[1] / count),
                        static_cast<std::uint8_t>(sum[2] / count));
        }
    return out;
}

void render_png(Renderer& r, const Frame& frame, const std::vector<HistoryPoint>& history,
                const PictureOptions& o, const std::string& path, const Frame* reference) {
    const auto h = to_history(history);
    const viz::Image img = r.get().render(frame, to_style(o), h.empty() ? nullptr : &h, reference);
    viz::write_image(img, path);
}

void plot_xy_png(Renderer& r, const std::string& title, const std::string& xlabel,
                 const std::string& ylabel, bool log_y, const std::vector<XYSeries>& series,
                 const std::string& path) {
    viz::Plot p;
    p.title = title;
    p.x = {xlabel, false};
    p.y = {ylabel, log_y};
    for (const XYSeries& in : series) {
        viz::Series s;
        s.name = in.name;
        s.x = in.x;
        s.y = in.y;
        s.style = in.markers ? viz::SeriesStyle::LineAndMarkers : viz::SeriesStyle::Line;
        s.dashed = !in.markers;
        p.series.push_back(std::move(s));
    }
    viz::write_image(viz::render_plot(p, r.get()), path);
}

void plot_png(Renderer& r, const std::vector<HistoryPoint>& history, const std::string& y,
              const std::string& log, const std::string& path) {
    viz::Plot p;
    p.title = y + " vs applied strain";
    p.x = {"strain (applied, since the run's start)", log == "x" || log == "xy"};
    p.y = {y, log == "y" || log == "xy"};
    viz::Series s;
    s.name = y;
    for (const auto& h : history) {
        s.x.push_back(h.strain);
        s.y.push_back(plot_value(h, y));
    }
    // Noise shown as zero: on a linear axis the y range contains 0 and spans at least the
    // quantity's floor, and a plot of noise only says so in its title.
    if (const double floor = zero_floor_for(y); floor > 0 && !p.y.log && !s.y.empty()) {
        double lo = 0, hi = 0, max_abs = 0;
        for (double v : s.y) {
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v), hi = std::max(hi, v);
            max_abs = std::max(max_abs, std::fabs(v));
        }
        if (hi - lo < floor) {
            if (hi <= 0 && lo < 0) lo = hi - floor;
            else hi = lo + floor;
        }
        const double pad = 0.05 * (hi - lo);
        p.y.min = lo < 0 ? lo - pad : 0;
        p.y.max = hi + pad;
        if (max_abs < floor) {  // noise only: drawn as the zero it is, on [0, floor]
            p.title += "  [" + zero_note(y, floor) + "]";
            for (double& v : s.y) v = 0;
            p.y.min = 0;
            p.y.max = floor;
        }
    }
    p.series.push_back(std::move(s));
    p.legend = viz::LegendPos::None;
    viz::write_image(viz::render_plot(p, r.get()), path);
}

void Outputs::open_movie(const std::string& path, const PictureOptions& o, int fps, long every,
                         long frames, bool overwrite) {
    (void)overwrite;  // checked by the caller (the encoder replaces the file)
    viz::RenderSinkParams rp;
    rp.style = to_style(o);
    rp.style.force_range = {0, 0};
    // Colourings against an earlier frame follow the run frame by frame.
    if (o.color.against_previous) rp.reference = viz::ReferenceFrame::Previous;
    std::unique_ptr<FrameSink> sink;
    std::function<std::string()> summary;
    const bool sequence =
        path.find('%') != std::string::npos || format_from_path(path, "auto", "record") == "png";
    if (sequence) {
        auto* s = new viz::PngSequenceSink(path, rp);
        sink.reset(s);
        summary = [s] { return std::to_string(s->frames_written()) + " PNG frames"; };
    } else {
        viz::MovieParams mp;
        mp.path = path;
        mp.width = o.width + (o.width % 2);  // yuv420p needs even sizes
        mp.height = o.height + (o.height % 2);
        rp.style.width = mp.width;
        rp.style.height = mp.height;
        mp.fps = fps;
        // superfast: about half the CPU of x264's veryfast per 720p frame at the same crf, for
        // files a little larger; the movie must not slow the run it records.
        mp.preset = "superfast";
        mp.codec = viz::codec_for_path(path);
        throw_if_problems(mp.problems(), "record");
        auto* s = new viz::MovieSink(mp, rp);
        sink.reset(s);
        summary = [s] { return std::to_string(s->frames_written()) + " frames"; };
    }
    auto slot = std::make_unique<Slot>();
    slot->kind = "record";
    slot->path = path;
    slot->summary = summary;
    if (every > 1) slot->sink = std::make_unique<EveryKSink>(std::move(sink), every);
    else if (frames > 0) slot->sink = std::make_unique<viz::FrameBudgetSink>(std::move(sink), frames);
    else slot->sink = std::move(sink);
    close("record");
    slots_.push_back(std::move(slot));
}

void Outputs::plan_run(const std::string& protocol, const std::vector<double>& increments,
                       double log_until) {
    for (const auto& slot : slots_)
        if (auto* b = dynamic_cast<viz::FrameBudgetSink*>(slot->sink.get()))
            b->set_plan(protocol, increments, log_until);
}

#endif

}  // namespace jam::tui
