// render: a configuration as an RGB numpy array (H x W x 3, uint8), through the offscreen
// renderer (jam_viz), optionally written to a PNG or JPEG. Options and defaults are the
// console's `render` (tui/commands/keys.cpp, the picture keys; tui/outputs/media.cpp,
// picture_options). The colourings that compare with a previous frame (nonaffine, d2min) need a
// run's frames and are not offered here.
#include <optional>

#include <pybind11/stl.h>

#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "python/bindings.hpp"
#include "python/keys.hpp"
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

py::array_t<std::uint8_t> render(py::object conf, long long width, long long height,
                                 const std::string& color, bool contacts,
                                 std::optional<bool> forces, bool rattlers, bool overlay,
                                 bool images, long long zoom, double zoom_width,
                                 std::optional<std::string> path) {
    const Configuration c = configuration_of(conf);
    check_key("render", {"width", 16, 4096}, static_cast<double>(width));
    check_key("render", {"height", 16, 4096}, static_cast<double>(height));
    check_key("render", {"zoom", -1, 1e9}, static_cast<double>(zoom));
    check_key("render", {"zoom_width", 0, kUnbounded, true}, zoom_width);
    const viz::Coloring* k = nullptr;
    std::string words;
    for (const viz::Coloring& e : viz::coloring_table()) {
        if (e.against_previous) continue;
        words += (words.empty() ? "" : ", ") + std::string(e.name);
        if (color == e.name) k = &e;
    }
    if (!k)
        throw py::value_error("render: color must be one of " + words + ", got '" + color + "'" +
                              " (nonaffine and d2min compare two frames of a run)");
    if (zoom >= c.size())
        throw py::value_error("render: zoom=" + std::to_string(zoom) + " is not a particle (0.." +
                              std::to_string(c.size() - 1) + ")");
    c.validate();
    viz::RenderStyle s;
    s.width = static_cast<int>(width);
    s.height = static_cast<int>(height);
    s.color_by = k->by;
    // Force chains would cover the rigid-cluster colouring (as in the console).
    const bool chains = forces.value_or(k->by != viz::ColorBy::Rigid);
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
        const FramePtr frame = make_frame(c, model, "state", 0, 0);
        img = thread_renderer().render(*frame, s);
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
    using namespace pybind11::literals;
    m.def("render", &render, "c"_a, py::kw_only(), "width"_a = 800, "height"_a = 800,
          "color"_a = "species", "contacts"_a = false, "forces"_a = py::none(), "rattlers"_a = true,
          "overlay"_a = true, "images"_a = true, "zoom"_a = -1, "zoom_width"_a = 6.0,
          "path"_a = py::none(),
          "Renders c as an RGB array (height x width x 3, uint8, row 0 at the top); path= also "
          "writes it as a PNG or JPEG. forces (chains, width ~ f/<f>) defaults to on except "
          "over color='rigid'.");
}

}  // namespace jam::python
