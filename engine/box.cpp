#include "engine/box.hpp"

#include "engine/errors.hpp"

namespace jam {

Box::Box(double lx, double ly, double strain) : lx_(lx), ly_(ly), strain_(strain) {
    if (!(lx > 0 && ly > 0 && std::isfinite(lx) && std::isfinite(ly)))
        throw InputError("box edges must be finite and positive (got " + std::to_string(lx) +
                         " x " + std::to_string(ly) + ")");
    if (!std::isfinite(strain)) throw InputError("box strain must be finite");
}

void Box::wrap(Vec2& r, Eigen::Vector2i* image) const {
    const double ny = std::floor(r.y() / ly_);
    r.y() -= ny * ly_;
    r.x() -= ny * shift();
    const double nx = std::floor(r.x() / lx_);
    r.x() -= nx * lx_;
    // Rounding can leave a coordinate exactly at the upper edge; fold it back.
    if (r.y() >= ly_) r.y() -= ly_;
    if (r.x() >= lx_) r.x() -= lx_;
    if (image) {
        (*image)(0) += static_cast<int>(nx);
        (*image)(1) += static_cast<int>(ny);
    }
}

void Box::wrap_all(Positions& r, Images* images) const {
    for (Eigen::Index j = 0; j < r.cols(); ++j) {
        Vec2 p = r.col(j);
        if (images) {
            Eigen::Vector2i im = images->col(j);
            wrap(p, &im);
            images->col(j) = im;
        } else {
            wrap(p);
        }
        r.col(j) = p;
    }
}

void Box::shear_affine(Positions& r, double dgamma) {
    r.row(0) += dgamma * r.row(1);
    strain_ += dgamma;
}

void Box::scale_affine(Positions& r, double factor) {
    JAM_ASSERT(factor > 0 && std::isfinite(factor), "scale factor must be finite and positive");
    r *= factor;
    lx_ *= factor;
    ly_ *= factor;
}

}  // namespace jam
