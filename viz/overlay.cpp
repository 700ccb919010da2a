#include "viz/overlay.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "engine/errors.hpp"
#include "viz/axes.hpp"
#include "viz/overlay_panels.hpp"

namespace jam::viz {

namespace {
// ImGui's current-context pointer is a process global (GImGui); see the header.
std::mutex& imgui_mutex() {
    static std::mutex m;
    return m;
}
}  // namespace

std::string find_font(const std::string& file) {
    std::vector<std::string> places;
    if (const char* env = std::getenv("JAM_FONT"); env && *env) places.push_back(env);
#ifdef JAM_ASSETS_DIR
    places.push_back(std::string(JAM_ASSETS_DIR) + "/fonts/" + file);
#endif
    places.push_back("/usr/share/fonts/truetype/dejavu/" + file);
    std::string tried;
    for (const std::string& p : places) {
        if (std::filesystem::is_regular_file(p)) return p;
        tried += " " + p;
    }
    throw InputError("font " + file + " not found (tried" + tried +
                     "); install fonts-dejavu-core or set JAM_FONT");
}

Overlay::Overlay(Painter& painter, std::string font_path)
    : painter_(painter), font_path_(font_path.empty() ? find_font() : std::move(font_path)) {
    std::lock_guard<std::mutex> lock(imgui_mutex());
    ImGuiContext* prev = ImGui::GetCurrentContext();
    ctx_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.BackendRendererName = "jam_viz::Painter";
    // Painter::draw_imgui honours ImDrawCmd::VtxOffset, so lists may exceed 64k vertices.
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
    ImGui::SetCurrentContext(prev);
}

Overlay::~Overlay() {
    std::lock_guard<std::mutex> lock(imgui_mutex());
    ImGui::DestroyContext(ctx_);
}

void Overlay::ensure_font(float font_px) {
    if (font_ && font_px == font_px_) return;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    // Latin-1, Greek (gamma, phi, sigma), dashes and ellipsis, super/subscripts, and the
    // mathematical operators (minus, <=, >=, ~, infinity) that labels and legends use.
    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027,
                                      0x2070, 0x209F, 0x2200, 0x22FF, 0};
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 2;
    font_ = io.Fonts->AddFontFromFileTTF(font_path_.c_str(), font_px, &cfg, kRanges);
    if (!font_) throw InputError("cannot load font '" + font_path_ + "'");
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    Image atlas(w, h);
    std::copy_n(pixels, atlas.rgba.size(), atlas.rgba.begin());
    font_tex_ = Texture(&painter_.gl(), atlas, true);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(font_tex_.id())));
    font_px_ = font_px;
}

void Overlay::begin_frame(float font_px) {
    imgui_mutex().lock();
    try {
        ImGui::SetCurrentContext(ctx_);
        ensure_font(font_px);
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(painter_.width()), float(painter_.height()));
        io.DeltaTime = 1.0f / 30.0f;  // fixed: frames must not depend on wall time
        ImGui::NewFrame();
    } catch (...) {
        imgui_mutex().unlock();
        throw;
    }
}

void Overlay::end_frame() {
    try {
        ImGui::Render();
        painter_.draw_imgui(*ImGui::GetDrawData());
    } catch (...) {
        ImGui::SetCurrentContext(nullptr);
        imgui_mutex().unlock();
        throw;
    }
    ImGui::SetCurrentContext(nullptr);
    imgui_mutex().unlock();
}

namespace {

bool show_key(const SceneLegend& legend, bool compact) {
    return !legend.key.empty() && !(compact && legend.key_minor);
}

// The legend column's height in font sizes (HUD, bars, key, notes), for fitting the font.
float legend_units(const SceneLegend& legend, const OverlayStyle& o, int hud_rows) {
    float u = 0.8f;
    // The HUD's "plastic event" row is reserved in every frame, so a movie's font never jumps.
    if (o.hud) u += 1.3f * float(hud_rows + 1 + (o.title.empty() ? 0 : 1)) + 0.8f;
    if (o.color_bar) {
        if (legend.has_color_bar) u += 3.8f + 0.4f + (legend.value_max > legend.range.hi ? 1.1f : 0);
        if (legend.has_force_bar) u += 3.8f + 0.4f;
        u += 1.7f * float(!legend.color_note.empty() + !legend.force_note.empty() +
                          !legend.arrow_note.empty());
        if (show_key(legend, hud_rows < 9))
            u += 1.25f * float(legend.key.size() + !legend.key_title.empty()) + 0.4f;
    }
    return u;
}

}  // namespace

void Overlay::draw(const Frame& frame, const SceneLegend& legend, const RenderStyle& style,
                   const StressStrainHistory* history, PixelRect scene, PixelRect panel) {
    const OverlayStyle& o = style.overlay;
    if (!o.enabled) return;
    float fpx = o.font_px > 0 ? o.font_px : std::max(13.f, painter_.height() / 45.f);
    const bool side = panel.w() > 8 * fpx;
    // A small picture (a quick look at 320 x 180) gets the short HUD and a font that fits the
    // column with room for the stress-strain panel, down to 8 px; a chosen font_px is kept.
    const bool compact = painter_.height() < 400;
    const int hud_rows = compact ? 5 : 9;
    if (o.font_px <= 0) {
        const float column = side ? panel.h() : scene.h();
        const float want = legend_units(legend, o, hud_rows) +
                           (o.stress_strain && history && side ? 7.5f : 0.f);
        fpx = std::clamp(column / want, 8.f, fpx);
    }
    if (side)
        painter_.fill_rect(int(panel.x0), int(panel.y0), int(panel.x1), int(panel.y1),
                           Rgba{248, 248, 248, 255});
    with_frame(fpx, [&] {
        ImDrawList* dl = ImGui::GetForegroundDrawList();
        PanelPainter pp{dl, font_, fpx};
        const float pad = 0.8f * fpx;
        // Column on which HUD and colour bars are stacked.
        PixelRect col =
            side ? PixelRect{panel.x0 + pad, panel.y0 + pad, panel.x1 - pad, panel.y1 - pad}
                 : PixelRect{scene.x0 + pad, scene.y0 + pad,
                             scene.x0 + std::min(22 * fpx, 0.45f * scene.w()), scene.y1 - pad};
        float y = col.y0;
        if (o.hud) y = pp.hud(frame, o.title, col, !side, compact) + pad;
        PixelRect bars = side ? PixelRect{col.x0, y, col.x1, col.y1}
                              : PixelRect{scene.x1 - pad - std::min(18 * fpx, 0.4f * scene.w()),
                                          scene.y0 + pad, scene.x1 - pad, scene.y1};
        float by = bars.y0;
        auto next = [&](float bottom) { by = bottom + 0.5f * pad; };
        if (o.color_bar) {
            if (legend.has_color_bar)
                next(pp.color_bar({bars.x0, by, bars.x1, by}, legend.map, legend.range,
                                  legend.label, !side, legend.value_max));
            if (!legend.color_note.empty())
                next(pp.note({bars.x0, by, bars.x1, by}, legend.color_note, !side));
            if (legend.has_force_bar)
                next(pp.color_bar({bars.x0, by, bars.x1, by}, legend.force_map,
                                  legend.force_range, "contact force f", !side));
            if (!legend.force_note.empty())
                next(pp.note({bars.x0, by, bars.x1, by}, legend.force_note, !side));
            if (show_key(legend, compact))
                next(pp.key({bars.x0, by, bars.x1, by}, legend.key_title, legend.key, !side));
            if (!legend.arrow_note.empty())
                next(pp.note({bars.x0, by, bars.x1, by}, legend.arrow_note, !side));
        }
        if (side) y = std::max(y, by);
        if (o.scale_bar) pp.scale_bar(legend.view, scene);
        if (o.stress_strain && history) {
            PixelRect r;
            if (side) {
                const float h = std::min(col.y1 - y, 0.85f * col.w());
                r = {col.x0, col.y1 - h, col.x1, col.y1};
            } else {
                const float w = 0.36f * scene.w(), h = 0.30f * scene.h();
                r = {scene.x1 - pad - w, scene.y1 - pad - h, scene.x1 - pad, scene.y1 - pad};
            }
            if (r.h() > 6 * fpx)
                pp.stress_strain(r, *history, frame.obs.gamma - frame.strain_origin,
                                 frame.obs.sigma_xy, o.log_gamma, o.log_sigma, !side);
        }
    });
}

}  // namespace jam::viz
