// Overlay: HUD, colour bars, scale bar and a stress-strain panel drawn with Dear ImGui into the
// painter's current picture.
//
// ImGui offscreen: fixed DisplaySize (the image) and DeltaTime, io.IniFilename = nullptr, no
// windows (everything goes to the foreground draw list, so no layout state carries between
// frames and the same frame gives the same bytes). The draw data is rendered by Painter's own
// GL 3.3 pipeline (Painter::draw_imgui): the prebuilt ImGui OpenGL3 backend fails under OSMesa,
// see DESIGN.md. Only text and a few hundred shapes go through ImGui (16-bit indices); particles
// and bonds never do.
//
// ImGui keeps its current context in a process global, so every Overlay serialises its ImGui
// work on one process-wide mutex; renderers on different threads stay correct.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "viz/painter.hpp"
#include "viz/scene.hpp"
#include "viz/style.hpp"

struct ImGuiContext;
struct ImFont;

namespace jam::viz {

struct StressStrainPoint {
    double strain = 0;     // applied strain of the run (box strain minus the run's origin)
    double sigma_xy = 0;   // shear stress as the engine reports it
    bool plastic = false;  // a plastic event (stress drop) happened at this step
};
using StressStrainHistory = std::vector<StressStrainPoint>;

// Path of a font file: $JAM_FONT, then assets/fonts/<file>, then the Debian fonts-dejavu-core
// directory. Throws InputError naming the places searched.
std::string find_font(const std::string& file = "DejaVuSans.ttf");

// Pixel rectangle, top-left origin.
struct PixelRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float w() const { return x1 - x0; }
    float h() const { return y1 - y0; }
};

class Overlay {
  public:
    explicit Overlay(Painter& painter, std::string font_path = "");
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    // `scene` is where the scene went, `panel` the free side panel (empty: draw over the scene).
    void draw(const Frame& frame, const SceneLegend& legend, const RenderStyle& style,
              const StressStrainHistory* history, PixelRect scene, PixelRect panel);

    // Font helpers for other ImGui-drawn pictures (plots): valid inside with_frame().
    ImFont* font() const { return font_; }
    // Runs `draw_fn` inside an ImGui frame of the painter's picture size with fonts of size
    // font_px, then renders the draw data with the painter. Serialised process-wide.
    template <class F>
    void with_frame(float font_px, F&& draw_fn);

  private:
    void begin_frame(float font_px);
    void end_frame();
    void ensure_font(float font_px);

    Painter& painter_;
    std::string font_path_;
    ImGuiContext* ctx_ = nullptr;
    ImFont* font_ = nullptr;
    float font_px_ = 0;
    Texture font_tex_;
};

template <class F>
void Overlay::with_frame(float font_px, F&& draw_fn) {
    begin_frame(font_px);
    try {
        draw_fn();
    } catch (...) {
        end_frame();
        throw;
    }
    end_frame();
}

}  // namespace jam::viz
