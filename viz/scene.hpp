// SceneRenderer: a Frame -> disk, bond and arrow instances -> the Painter. Periodic images use
// the engine's Box (image_offset, minimum_image); nothing here re-implements Lees-Edwards.
#pragma once

#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "viz/painter.hpp"
#include "viz/style.hpp"

namespace jam::viz {

// What the overlay needs to explain the picture.
// One line of a picture's key: a swatch (filled disk, or a ring when hollow) and its text.
struct KeyEntry {
    Rgba color;
    std::string text;
    bool hollow = false;
};

struct SceneLegend {
    View view;  // world rectangle and where it went on the image
    bool has_color_bar = false;
    ColorMap map = ColorMap::Viridis;
    ColorRange range;
    std::string label;           // e.g. "particle pressure p_i"
    double value_max = 0;        // the largest value: above range.hi the colours are clipped
    bool has_force_bar = false;  // force chains colour-mapped
    ColorMap force_map = ColorMap::Inferno;
    ColorRange force_range;
    // Said in words instead of a colour bar whose every value is zero (an unjammed state:
    // "p_i = 0: no contact carries force"), and for force chains with no force to draw.
    std::string color_note, force_note;
    // A categorical colouring's key (species, rigid clusters, fixed; rattlers, the zoomed
    // particle), with its title.
    std::string key_title;
    std::vector<KeyEntry> key;
    bool key_minor = false;  // only species, one colour or rattlers: left out of small pictures
    std::string arrow_note;  // the arrows' scale: "arrows: non-affine u x 204 (longest 0.0098)"
};

// The x offset of the drawn cell's top edge (BoxFrame::Sheared; 0 for Lab): the box strain times
// L_y on the Lees-Edwards branch of the frame's run origin, so it grows continuously through a
// run (never the wrap of Box::shift() at box strain 0.5).
double drawn_shift(const Frame& frame, BoxFrame box_frame);

// The world rectangle framed by `style` for `frame` inside a pw x ph pixel area (aspect kept):
// by default the lab rectangle of the cell and a margin, the same for every frame of a run.
View scene_view(const Frame& frame, const RenderStyle& style, int px, int py, int pw, int ph);

// Per-particle non-affine displacement since `reference`: the minimum image of
// r - (r_ref + (gamma - gamma_ref) y_ref e_x), in world units. Same particle count required.
Positions non_affine_displacement(const Frame& frame, const Frame& reference);

class SceneRenderer {
  public:
    explicit SceneRenderer(Painter& painter) : painter_(painter) {}
    // Draws into the painter's current picture, inside the pixel rectangle (px, py, pw, ph).
    SceneLegend draw(const Frame& frame, const Frame* reference, const RenderStyle& style, int px,
                     int py, int pw, int ph);

  private:
    Painter& painter_;
    // Scratch buffers reused across frames (no allocation per frame once warmed up).
    std::vector<DiskInstance> disks_;
    std::vector<SegmentInstance> segs_;
};

}  // namespace jam::viz
