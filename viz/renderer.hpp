// Renderer: one GL context + Painter + SceneRenderer + Overlay; Frame + RenderStyle -> Image.
// Create it on the thread that renders (the GL context is current there) and keep it: shaders,
// buffers, the framebuffer and the font atlas are reused across frames.
#pragma once

#include <memory>

#include "engine/frame.hpp"
#include "viz/gl_context.hpp"
#include "viz/image.hpp"
#include "viz/overlay.hpp"
#include "viz/painter.hpp"
#include "viz/scene.hpp"
#include "viz/style.hpp"

namespace jam::viz {

class Renderer {
  public:
    explicit Renderer(GlBackend backend = GlBackend::Auto);
    ~Renderer();

    // Renders `frame`. `history` feeds the stress-strain panel (may be null); `reference` gives
    // non-affine displacements (arrows, ColorBy::NonAffine; may be null).
    Image render(const Frame& frame, const RenderStyle& style,
                 const StressStrainHistory* history = nullptr, const Frame* reference = nullptr);
    // The same into `out`, reusing its pixel buffer (use this in loops).
    void render_into(Image& out, const Frame& frame, const RenderStyle& style,
                     const StressStrainHistory* history = nullptr,
                     const Frame* reference = nullptr);

    GlContext& context() { return *ctx_; }
    Painter& painter() { return *painter_; }
    Overlay& overlay();  // created on first use (loads the font)

  private:
    std::unique_ptr<GlContext> ctx_;
    std::unique_ptr<Painter> painter_;
    std::unique_ptr<SceneRenderer> scene_;
    std::unique_ptr<Overlay> overlay_;
};

}  // namespace jam::viz
