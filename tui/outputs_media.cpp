// Pictures and movies through jam_viz.
#include <filesystem>

#include "engine/errors.hpp"
#include "tui/outputs.hpp"
#include "tui/outputs_slot.hpp"

#if JAM_TUI_HAVE_VIZ
#include "viz/movie.hpp"
#include "viz/plot.hpp"
#include "viz/renderer.hpp"
#include "viz/sinks.hpp"
#endif

namespace jam::tui {

bool have_renderer() { return JAM_TUI_HAVE_VIZ; }

PictureOptions picture_options(const Command& c) {
    PictureOptions o;
    o.width = static_cast<int>(c.integer("width"));
    o.height = static_cast<int>(c.integer("height"));
    o.color = c.str("color");
    o.contacts = c.boolean("contacts");
    o.forces = c.boolean("forces");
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
void Outputs::open_movie(const std::string&, const PictureOptions&, int, long, bool) {
    no_viz("record");
}

#else

// The GL context is made on first use, on the thread that renders (the console's).
class Renderer {
  public:
    viz::Renderer& get() {
        if (!r_) r_ = std::make_unique<viz::Renderer>();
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
    if (o.color == "pressure")
        s.color_by = viz::ColorBy::Pressure;
    else if (o.color == "z")
        s.color_by = viz::ColorBy::Coordination;
    else if (o.color == "nonaffine")
        s.color_by = viz::ColorBy::NonAffine;
    else if (o.color == "fixed")
        s.color_by = viz::ColorBy::Fixed;
    else if (o.color == "rigid")
        s.color_by = viz::ColorBy::Rigid;
    else if (o.color == "d2min")
        s.color_by = viz::ColorBy::D2min;
    else
        s.color_by = viz::ColorBy::Species;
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
        s.y.push_back(y == "sigma_xy"   ? h.sigma_xy
                      : y == "pressure" ? h.pressure
                      : y == "energy"   ? h.energy
                      : y == "z"        ? h.z
                      : y == "phi"      ? h.phi
                                        : static_cast<double>(h.n_contacts));
    }
    p.series.push_back(std::move(s));
    p.legend = viz::LegendPos::None;
    viz::write_image(viz::render_plot(p, r.get()), path);
}

void Outputs::open_movie(const std::string& path, const PictureOptions& o, int fps, long every,
                         bool overwrite) {
    (void)overwrite;  // checked by the caller (the encoder replaces the file)
    viz::RenderSinkParams rp;
    rp.style = to_style(o);
    rp.style.force_range = {0, 0};
    // Colourings against an earlier frame follow the run frame by frame.
    if (o.color == "d2min" || o.color == "nonaffine") rp.reference = viz::ReferenceFrame::Previous;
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
    slot->sink = every > 1 ? std::make_unique<EveryKSink>(std::move(sink), every) : std::move(sink);
    close("record");
    slots_.push_back(std::move(slot));
}

#endif

}  // namespace jam::tui
