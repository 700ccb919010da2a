// The simulation cell: a periodic L_x x L_y box with Lees-Edwards shear.
//
// THE coordinate convention of jamscope, and the only place that implements it:
// - particle coordinates live in the lab frame; a wrapped position has 0 <= y < L_y and
//   0 <= x < L_x;
// - the periodic image of a point r displaced by n_y cells in y and n_x cells in x is
//       r + (n_x L_x + n_y * shift(), n_y L_y),   shift() = gamma L_y reduced modulo L_x,
//   i.e. the image one cell up is moved right by gamma L_y (Lees-Edwards; Allen & Tildesley).
//   Because of x-periodicity only the shift modulo L_x matters for geometry; the accumulated
//   strain() is kept exactly for the physics (gamma = 5 and 1e-9 are both exact);
// - the affine shear step is x += dgamma * y for every particle, with the box strain advanced by
//   the same dgamma (paper, Eq. 2). Nothing else in the code writes x += dgamma*y.
// - the affine area change scales every coordinate and both edges by the same factor.
#pragma once

#include "engine/math.hpp"

namespace jam {

class Box {
  public:
    Box() = default;
    Box(double lx, double ly, double strain = 0.0);
    static Box square(double l, double strain = 0.0) { return Box(l, l, strain); }

    double lx() const { return lx_; }
    double ly() const { return ly_; }
    double area() const { return lx_ * ly_; }
    double strain() const { return strain_; }
    // Which multiple of L_x was taken off gamma L_y to get shift(). Neighbour lists built with
    // per-pair image offsets stay valid only while this is unchanged.
    long strain_branch() const { return std::lround(strain_ * ly_ / lx_); }
    // x offset of the image one cell up (+L_y), in [-L_x/2, L_x/2].
    double shift() const { return strain_ * ly_ - lx_ * static_cast<double>(strain_branch()); }

    void set_strain(double gamma) { strain_ = gamma; }

    // Displacement vector of image cell (nx, ny).
    Vec2 image_offset(int nx, int ny) const { return {nx * lx_ + ny * shift(), ny * ly_}; }

    // Minimum-image separation of d = r_j - r_i. Valid for any |d| (not only |d| < L).
    Vec2 minimum_image(Vec2 d) const {
        const double ny = std::round(d.y() / ly_);
        d.y() -= ny * ly_;
        d.x() -= ny * shift();
        d.x() -= lx_ * std::round(d.x() / lx_);
        return d;
    }

    // Maps r into the primary cell; adds the number of cells crossed to *image (may be null).
    void wrap(Vec2& r, Eigen::Vector2i* image = nullptr) const;
    // Wraps every column.
    void wrap_all(Positions& r, Images* images = nullptr) const;

    // Affine shear x += dgamma*y for every particle, then strain += dgamma.
    void shear_affine(Positions& r, double dgamma);
    // Affine rescale of both edges and every coordinate by `factor` (> 0).
    void scale_affine(Positions& r, double factor);

    bool operator==(const Box&) const = default;

  private:
    double lx_ = 1.0, ly_ = 1.0, strain_ = 0.0;
};

}  // namespace jam
