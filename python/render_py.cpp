// render: a configuration as an RGB numpy array (H x W x 3, uint8), through the offscreen
// renderer (jam_viz), optionally written to a PNG or JPEG. Keys, defaults and ranges are the
// console's `render` (the picture keys, viz/style_keys.hpp); how they become a RenderStyle is
// the console's picture_options (tui/outputs/media.cpp). The stress-strain panel draws a
// history (a shear() result); the colourings that compare two states (d2min, nonaffine) take
// the earlier one as reference=.
#include <optional>

#include <pybind11/stl.h>

#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "python/bindings.hpp"
#include "python/keys.hpp"
#include "viz/overlay.hpp"
#include "viz/renderer.hpp"

namespace jam::python {

namespace {

// One renderer per thread that renders (its GL context is current there), made on first use and
// kept for the process: shaders, buffers and the font atlas are reused across calls.
viz::Renderer& thread_renderer() {
    thread_local viz::Renderer* renderer = nullptr;
    if (!renderer) renderer = new viz::Renderer();  // never freed: GL teardown at exit is unsafe
    return *renderer;
}

using Column = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A 1-d float64 (or bool) array of `name` from records, `n` entries (n < 0: any).
Column history_column(const py::object& records, const char* name, long n) {
    if (!py::hasattr(records, "__getitem__") || !py::hasattr(records, "__contains__") ||
        !records.attr("__contains__")(name).cast<bool>())
        throw py::value_error(
            std::string("render: history has no '") + name +
            "' (give a shear() result or a dict with strain and sigma_xy arrays)");
    const py::array a = py::array::ensure(records[py::str(name)]);
    if (!a || a.ndim() != 1)
        throw py::value_error(std::string("render: history['") + name + "'] is not a 1-d array");
    if (n >= 0 && a.shape(0) != n)
        throw py::value_error(std::string("render: history['") + name + "'] has " +
                              std::to_string(a.shape(0)) + " entries, strain has " +
                              std::to_string(n));
    return Column::ensure(a);
}

// The stress-strain panel's points from a ShearResult (its records) or a mapping of arrays
// strain, sigma_xy and optionally plastic.
viz::StressStrainHistory history_from(const py::object& h) {
    const py::object records = py::hasattr(h, "records") ? h.attr("records") : h;
    const auto strain = history_column(records, "strain", -1);
    const long n = static_cast<long>(strain.shape(0));
    const auto sigma = history_column(records, "sigma_xy", n);
    std::optional<Column> plastic;
    if (records.attr("__contains__")("plastic").cast<bool>())
        plastic = history_column(records, "plastic", n);
    viz::StressStrainHistory out;
    const auto s = strain.unchecked<1>(), y = sigma.unchecked<1>();
    for (long k = 0; k < n; ++k) {
        if (!std::isfinite(s(k)) || !std::isfinite(y(k)))
            throw py::value_error("render: history entry " + std::to_string(k) +
                                  " is not finite (strain " + bound_text(s(k)) + ", sigma_xy " +
                                  bound_text(y(k)) + ")");
        out.push_back({s(k), y(k), plastic ? plastic->unchecked<1>()(k) != 0 : false});
    }
    return out;
}

py::array_t<std::uint8_t> render(py::object conf, long long width, long long height,
                                 const std::string& color, bool contacts,
                                 std::optional<bool> forces, bool rattlers, bool overlay,
                                 bool images, long long zoom, double zoom_width,
                                 std::optional<std::string> path, py::object reference,
                                 py::object history) {
    const Configuration c = configuration_of(conf);
    const KeyTable& t = render_table();
    t.check("width", static_cast<double>(width));
    t.check("height", static_cast<double>(height));
    t.check_choice("color", color);
    t.check("zoom", static_cast<double>(zoom));
    t.check("zoom_width", zoom_width);
    const viz::Coloring& k = viz::coloring(color);
    std::optional<Configuration> ref;
    if (!reference.is_none()) ref = configuration_of(reference);
    if (k.against_previous && !ref)
        throw py::value_error("render: color='" + color +
                              "' compares with an earlier state: give reference=Configuration");
    if (ref && ref->size() != c.size())
        throw py::value_error("render: reference has " + std::to_string(ref->size()) +
                              " particles, c has " + std::to_string(c.size()));
    if (zoom >= c.size())
        throw py::value_error("render: zoom=" + std::to_string(zoom) + " is not a particle (0.." +
                              std::to_string(c.size() - 1) + ")");
    c.validate();
    if (ref) ref->validate();
    // The HUD's step, protocol and applied strain are those of the last run on c, as `show`
    // reports them.
    const StateInfo info = state_info(conf);
    std::optional<viz::StressStrainHistory> hist;
    if (!history.is_none()) hist = history_from(history);
    viz::RenderStyle s;
    s.width = static_cast<int>(width);
    s.height = static_cast<int>(height);
    s.color_by = k.by;
    // Force chains would cover the colourings that are the point of the picture (as in the
    // console's picture_options).
    const bool hides = k.by == viz::ColorBy::Rigid || k.by == viz::ColorBy::D2min ||
                       k.by == viz::ColorBy::NonAffine;
    const bool chains = forces.value_or(!hides);
    s.contacts = chains     ? viz::ContactMode::ForceChains
                 : contacts ? viz::ContactMode::Network
                            : viz::ContactMode::None;
    s.rattlers = rattlers ? viz::RattlerStyle::Grey : viz::RattlerStyle::Hide;
    s.overlay.enabled = overlay;
    s.periodic_images = images;
    s.zoom_particle = static_cast<int>(zoom);
    s.zoom_half_width = zoom_width;
    viz::Image img;
    {
        py::gil_scoped_release release;
        EnergyModel model = make_energy_model(ModelParams{});
        const std::shared_ptr<Frame> frame = build_frame(c, model, info.protocol, 0, info.step);
        frame->strain_origin = info.strain_origin;
        FramePtr before;
        if (ref) before = make_frame(*ref, model, "state", 0, 0);
        img = thread_renderer().render(*frame, s, hist && !hist->empty() ? &*hist : nullptr,
                                       before.get());
        if (path) viz::write_image(img, *path);
    }
    py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(img.height),
                                   static_cast<py::ssize_t>(img.width), py::ssize_t{3}});
    auto w = out.mutable_unchecked<3>();
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = &img.rgba[4 * (static_cast<std::size_t>(y) * img.width + x)];
            w(y, x, 0) = p[0], w(y, x, 1) = p[1], w(y, x, 2) = p[2];
        }
    return out;
}

}  // namespace

void bind_render(py::module_& m) {
    const KeyTable& t = render_table();
    m.def("render", &render, py::arg("c"), py::kw_only(), t.arg("width"), t.arg("height"),
          t.arg("color"), t.arg("contacts"), py::arg("forces") = py::none(), t.arg("rattlers"),
          t.arg("overlay"), t.arg("images"), t.arg("zoom"), t.arg("zoom_width"),
          py::arg("path") = py::none(), py::arg("reference") = py::none(),
          py::arg("history") = py::none(),
          ("Renders c as an RGB array (height x width x 3, uint8, row 0 at the top), as the "
           "console's `render`; path= also writes it as a PNG or JPEG. history= (a shear() "
           "result, or a dict with strain and sigma_xy arrays) feeds the stress-strain panel "
           "of the overlay; reference= (the earlier Configuration) is what color='d2min' and "
           "'nonaffine' compare with. forces (chains, width ~ f/<f>) defaults to on except "
           "over the rigid, d2min and nonaffine colourings.\n\n" +
           t.doc({"width", "height", "color", "contacts", "forces", "rattlers", "overlay", "images",
                  "zoom", "zoom_width"}))
              .c_str());
}

}  // namespace jam::python
