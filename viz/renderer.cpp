#include "viz/renderer.hpp"

namespace jam::viz {

Renderer::Renderer(GlBackend backend)
    : ctx_(create_gl_context(backend)),
      painter_(std::make_unique<Painter>(*ctx_)),
      scene_(std::make_unique<SceneRenderer>(*painter_)) {}

Renderer::~Renderer() {
    // GL objects must go while the context is current.
    ctx_->make_current();
    overlay_.reset();
    scene_.reset();
    painter_.reset();
}

Overlay& Renderer::overlay() {
    if (!overlay_) overlay_ = std::make_unique<Overlay>(*painter_);
    return *overlay_;
}

Image Renderer::render(const Frame& frame, const RenderStyle& style,
                       const StressStrainHistory* history, const Frame* reference) {
    Image img;
    render_into(img, frame, style, history, reference);
    return img;
}

void Renderer::render_into(Image& out, const Frame& frame, const RenderStyle& style,
                           const StressStrainHistory* history, const Frame* reference) {
    painter_->begin(style.width, style.height, style.background);
    const int w = style.width, h = style.height;
    const OverlayStyle& o = style.overlay;
    // Wide pictures with an overlay: the scene in a left square, the panel beside it.
    const bool side = o.enabled && o.side_panel && w >= h * 5 / 4;
    const int sw = side ? h : w;
    const SceneLegend legend = scene_->draw(frame, reference, style, 0, 0, sw, h);
    if (o.enabled) {
        const PixelRect scene{0, 0, float(sw), float(h)};
        const PixelRect panel = side ? PixelRect{float(sw), 0, float(w), float(h)} : PixelRect{};
        overlay().draw(frame, legend, style, history, scene, panel);
    }
    painter_->read(out);
}

}  // namespace jam::viz
