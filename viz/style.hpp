// RenderStyle: every option of a rendered frame, with defaults. A plain value: copy it, change a
// field, render again (re-rendering a stored frame with other settings is just that).
// Lengths are in world units (sigma_S, the small diameter) unless they say pixels.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/errors.hpp"

#include "viz/colormap.hpp"
#include "viz/image.hpp"

namespace jam::viz {

enum class ColorBy {
    Species,       // species_colors[species]
    Pressure,      // per-particle pressure p_i (engine/observables.hpp), colour_map over range
    Coordination,  // contact number z_i, colour_map over [0, 8] unless range is set
    NonAffine,     // |non-affine displacement| since the reference frame (needs one)
    Fixed,         // fixed_color
    Rigid,         // rigid cluster (pebble game, engine/analysis/rigidity.hpp): the six largest
                   // clusters of >= 3 disks their categorical colours, largest first, the rest
                   // one shared colour (the key says which); floppy disks floppy_color
    D2min          // D2_min since the reference frame (Falk & Langer; needs one), colour_map
};

// The disk colourings of render and record (`color=`), one entry each: the word, the renderer's
// value (how a disk gets its colour is in scene.cpp), and whether it compares with the previous
// frame of the run. The `color` key's choices are these words, in this order.
struct Coloring {
    const char* name;
    ColorBy by;
    bool against_previous = false;  // d2min, nonaffine: needs the frame before as reference
};
inline const std::vector<Coloring>& coloring_table() {
    static const std::vector<Coloring> table = {
        {"species", ColorBy::Species},
        {"pressure", ColorBy::Pressure},
        {"z", ColorBy::Coordination},
        {"nonaffine", ColorBy::NonAffine, true},
        {"fixed", ColorBy::Fixed},
        {"rigid", ColorBy::Rigid},
        {"d2min", ColorBy::D2min, true},
    };
    return table;
}
// The entry of a word the `color` key accepted.
inline const Coloring& coloring(const std::string& name) {
    for (const Coloring& c : coloring_table())
        if (name == c.name) return c;
    JAM_ASSERT(false, "coloring: the `color` key's choices come from coloring_table()");
    return coloring_table().front();
}
enum class RattlerStyle { AsOthers, Grey, Hollow, Hide };
enum class BoxFrame {
    Sheared,  // the cell drawn as the Lees-Edwards parallelogram (lattice vectors (L_x, 0) and
              // (shift, L_y)); the default view frames it
    Lab       // the lab-frame rectangle [0, L_x) x [0, L_y) the positions are wrapped into
};
enum class ContactMode { None, Network, ForceChains };
enum class WeakForces { Show, Dim, Hide };  // force chains with f <= weak_threshold * <f>

struct OverlayStyle {
    bool enabled = true;     // master switch for everything below
    bool side_panel = true;  // wide images: scene in a left square, panel on the right
    bool hud = true;         // step, gamma, phi, P, sigma_xy, U, Z, rattlers
    bool color_bar = true;   // when the disks or bonds are colour-mapped
    bool scale_bar = true;
    bool stress_strain = true;  // needs a history from the caller
    bool log_gamma = false;     // stress-strain panel axes
    bool log_sigma = false;     // log |sigma_xy|
    float font_px = 0;          // 0: height / 45, at least 13 px
    std::string title;          // optional line above the HUD
};

struct RenderStyle {
    int width = 1920, height = 1080;  // pixels, up to kMaxImageSide each
    Rgba background{255, 255, 255, 255};

    // Disks.
    ColorBy color_by = ColorBy::Species;
    ColorMap color_map = ColorMap::Viridis;
    ColorRange color_range{0, 0};  // hi <= lo: automatic from the frame (fix it for movies)
    std::array<Rgba, 2> species_colors{Rgba{86, 180, 233, 255}, Rgba{0, 114, 178, 255}};
    Rgba fixed_color{120, 160, 210, 255};
    Rgba floppy_color{150, 150, 150, 255};  // ColorBy::Rigid: disks in no rigid cluster
    double d2min_radius = 2.5;              // ColorBy::D2min neighbourhood (sigma_S)
    double disk_alpha = 1.0;
    double outline_width = 0.04;  // 0: no outline
    Rgba outline_color{25, 25, 25, 255};
    RattlerStyle rattlers = RattlerStyle::Grey;
    Rgba rattler_color{200, 200, 200, 255};

    // Periodicity and the cell.
    bool periodic_images = true;  // draw images near the edges so the picture is seamless
    double outside_alpha = 0.55;  // opacity factor of images whose centre is outside the cell
    BoxFrame box_frame = BoxFrame::Sheared;
    bool draw_box = true;
    Rgba box_color{200, 30, 30, 255};
    double box_line_width = 0.12;
    double margin = 0.04;  // around the default view, as a fraction of max(L_x, L_y)

    // Contacts. Network: a thin bond per contact. ForceChains: width and colour by force.
    ContactMode contacts = ContactMode::None;
    double network_width = 0.08;
    Rgba network_color{30, 30, 30, 255};
    double chain_width = 0.22;         // bond width at f = <f>; width = chain_width * f / <f>
    double chain_max_width = 0.9;      // cap, so one huge force does not cover its neighbours
    double chain_reference_force = 0;  // <f> used for widths; 0: this frame's mean contact force
    ColorMap force_map = ColorMap::Inferno;
    ColorRange force_range{0, 0};  // absolute force; hi <= lo: [0, 3 <f>] of this frame.
                                   // Fix it across a movie so colours are comparable.
    WeakForces weak = WeakForces::Show;
    double weak_threshold = 1.0;  // in units of <f>
    double weak_alpha = 0.25;     // opacity of dimmed weak bonds
    // Contacts carrying less force than this are not drawn: in an unjammed (fluid) state the
    // minimiser leaves overlaps of ~1e-13, which a per-frame colour range would show as chains.
    double min_contact_force = 1e-10;

    // Non-affine displacement arrows (drawn when a reference frame is given).
    bool arrows = true;
    double arrow_scale = 0;  // arrow length / displacement; 0: longest arrow = 2 sigma_S
    double arrow_width = 0.07;
    Rgba arrow_color{10, 10, 10, 230};

    // View. Empty region (x1 <= x0) and no particle: the whole cell plus margin.
    std::array<double, 4> zoom_region{0, 0, 0, 0};  // x0, y0, x1, y1 in world units
    int zoom_particle = -1;                         // >= 0: centre the view on this particle ...
    double zoom_half_width = 6.0;                   // ... showing this half-width around it

    OverlayStyle overlay;
};

}  // namespace jam::viz
