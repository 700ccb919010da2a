// Painter: the GPU side of every picture jamscope draws. Three pipelines on one GL context:
// antialiased disks, antialiased capsules (segments) -- both as instanced quads with signed-
// distance coverage -- and textured vertex-coloured triangles (ImGui draw data, image quads).
// It renders into its own framebuffer object and reads it back as an Image.
//
// Coordinates: world pipelines map a world rectangle onto a pixel viewport of the target
// (View). The triangle pipeline works in target pixels with the origin at the top-left, as
// ImGui does. Rows of the returned Image run top to bottom.
#pragma once

#include <cstdint>
#include <vector>

#include "viz/gl_context.hpp"
#include "viz/image.hpp"

struct ImDrawData;

namespace jam::viz {

struct DiskInstance {
    float x = 0, y = 0;    // centre, world units
    float radius = 0;      // world units
    float line_width = 0;  // outline width inside the rim, world units (0: none)
    Rgba fill, line;       // fill.a = 0 draws the disk hollow
};

struct SegmentInstance {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // world units
    float half_width = 0;                  // world units
    Rgba color;
};

struct TexVertex {  // same layout as ImDrawVert (pos, uv, col)
    float x, y, u, v;
    std::uint32_t color;  // packed RGBA, R in the low byte
};

// The world rectangle [x0, x1] x [y0, y1] (y up) drawn into the target pixel rectangle whose
// top-left corner is (px, py) with size pw x ph. Keep the aspect ratios equal for round disks.
struct View {
    double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    int px = 0, py = 0, pw = 1, ph = 1;
    double pixel_size() const { return (x1 - x0) / pw; }  // world length of one pixel
    // World point -> target pixel (top-left origin).
    double to_px_x(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
    double to_px_y(double y) const { return py + (y1 - y) / (y1 - y0) * ph; }
};

class Texture {
  public:
    Texture() = default;
    Texture(const GlApi* gl, const Image& img, bool linear);
    ~Texture();
    Texture(Texture&& o) noexcept { *this = std::move(o); }
    Texture& operator=(Texture&& o) noexcept;
    unsigned id() const { return id_; }

  private:
    const GlApi* gl_ = nullptr;
    unsigned id_ = 0;
};

class Painter {
  public:
    // The context must be current on the calling thread for the Painter's whole life.
    explicit Painter(GlContext& ctx);
    ~Painter();
    Painter(const Painter&) = delete;
    Painter& operator=(const Painter&) = delete;

    GlContext& context() { return ctx_; }
    const GlApi& gl() const { return ctx_.gl(); }

    // Starts a picture of width x height pixels (1..kMaxImageSide), cleared to `background`.
    void begin(int width, int height, Rgba background);
    int width() const { return width_; }
    int height() const { return height_; }

    void draw_disks(const std::vector<DiskInstance>& disks, const View& view);
    void draw_segments(const std::vector<SegmentInstance>& segments, const View& view);
    // Triangles in target pixels; `clip` = {x0, y0, x1, y1} pixels (top-left origin).
    void draw_triangles(const TexVertex* vtx, int n_vtx, const std::uint16_t* idx, int n_idx,
                        unsigned texture, const float clip[4]);
    // An image stretched over the pixel rectangle (x0, y0)-(x1, y1), top-left origin.
    void draw_texture(unsigned texture, float x0, float y0, float x1, float y1);
    // ImGui draw data (16-bit indices, per-command clip rectangles), font atlas texture bound by
    // the commands' TextureId.
    void draw_imgui(const ImDrawData& data);
    // Fills the pixel rectangle (top-left origin) with an opaque colour via a scissored clear,
    // which llvmpipe does far faster than blending a quad.
    void fill_rect(int x0, int y0, int x1, int y1, Rgba color);
    // A 1x1 white texture, for untextured triangles.
    unsigned white_texture() const { return white_.id(); }

    // Reads the picture back (flipping GL's bottom-up rows).
    Image read();
    // The same into `out`, reusing its buffer when the size matches (no per-frame allocation).
    void read(Image& out);

  private:
    struct Pipeline {
        unsigned program = 0, vao = 0, vbo = 0, ebo = 0;
        int u_view = -1, u_px = -1, u_tex = -1;
    };
    void build_pipelines();
    void resize_target(int width, int height);
    void set_world_view(const Pipeline& p, const View& view);

    GlContext& ctx_;
    Pipeline disk_, segment_, textured_;
    unsigned fbo_ = 0, color_rb_ = 0;
    int width_ = 0, height_ = 0, target_w_ = 0, target_h_ = 0;
    Texture white_;
    std::vector<std::uint8_t> raw_;  // read-back scratch
};

}  // namespace jam::viz
