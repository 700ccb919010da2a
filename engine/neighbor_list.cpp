#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"

namespace jam {

bool NeighborList::needs_rebuild(const Configuration& c) const {
    if (!built_ || c.size() != ref_n_) return true;
    const Box& b = c.box;
    if (b.strain_branch() != ref_box_.strain_branch()) return true;
    const double s = b.lx() / ref_box_.lx();
    if (std::abs(b.ly() / ref_box_.ly() - s) > 1e-12 * s) return true;  // anisotropic: rebuild
    const double dg = b.strain() - ref_box_.strain();
    const double affine = (std::abs(s - 1.0) + std::abs(dg) * s) * (max_s_ + skin_);
    if (affine >= skin_) return true;
    double max_d2 = 0;
    const auto n = c.positions.cols();
    for (Eigen::Index j = 0; j < n; ++j) {
        const double x0 = ref_positions_(0, j), y0 = ref_positions_(1, j);
        const double dx = c.positions(0, j) - (s * x0 + dg * s * y0);
        const double dy = c.positions(1, j) - s * y0;
        max_d2 = std::max(max_d2, dx * dx + dy * dy);
    }
    return 2.0 * std::sqrt(max_d2) + affine >= skin_;
}

bool NeighborList::update(Configuration& c) {
    if (!needs_rebuild(c)) return false;
    build(c);
    return true;
}

void NeighborList::add_if_close(const Configuration& c, int i, int j, double skin) {
    const Vec2 raw = c.positions.col(j) - c.positions.col(i);
    const Vec2 d = c.box.minimum_image(raw);
    const double s = 0.5 * (c.diameters[i] + c.diameters[j]);
    const double rc = s + skin;
    if (d.squaredNorm() >= rc * rc) return;
    const Vec2 off = d - raw;
    const long ny = std::lround(off.y() / c.box.ly());
    const long nx = std::lround((off.x() - ny * c.box.shift()) / c.box.lx());
    pairs_.push_back({i, j, static_cast<std::int16_t>(nx), static_cast<std::int16_t>(ny), s});
}

std::vector<NeighborPair> NeighborList::brute_force(const Configuration& c, double skin) {
    NeighborList tmp(skin);
    const int n = c.size();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) tmp.add_if_close(c, i, j, skin);
    return tmp.pairs_;
}

void NeighborList::build(Configuration& c) {
    JAM_ASSERT(skin_ > 0, "neighbour-list skin must be positive");
    c.wrap();
    pairs_.clear();
    max_s_ = c.diameters.size() ? c.diameters.maxCoeff() : 0.0;
    const double rc = max_s_ + skin_;
    const int ncx = static_cast<int>(std::floor(c.box.lx() / rc));
    const int ncy = static_cast<int>(std::floor(c.box.ly() / rc));
    if (ncx < 3 || ncy < 3) {
        const int n = c.size();
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) add_if_close(c, i, j, skin_);
    } else {
        build_cells(c);
    }
    ref_positions_ = c.positions;
    ref_box_ = c.box;
    ref_n_ = c.size();
    built_ = true;
    ++builds_;
}

void NeighborList::build_cells(const Configuration& c) {
    const double rc = max_s_ + skin_;
    const double lx = c.box.lx(), ly = c.box.ly();
    const int ncx = static_cast<int>(std::floor(lx / rc));
    const int ncy = static_cast<int>(std::floor(ly / rc));
    const double csx = lx / ncx, csy = ly / ncy;
    const int n = c.size();
    cell_head_.assign(static_cast<size_t>(ncx) * ncy, -1);
    cell_next_.assign(n, -1);
    auto cell_x = [&](double x) { return std::clamp(static_cast<int>(std::floor(x / csx)), 0, ncx - 1); };
    auto cell_y = [&](double y) { return std::clamp(static_cast<int>(std::floor(y / csy)), 0, ncy - 1); };
    // Insert in reverse so each cell lists particles in increasing index (deterministic order).
    for (int j = n - 1; j >= 0; --j) {
        const int cell = cell_y(c.positions(1, j)) * ncx + cell_x(c.positions(0, j));
        cell_next_[j] = cell_head_[cell];
        cell_head_[cell] = j;
    }
    const double shift = c.box.shift();
    for (int i = 0; i < n; ++i) {
        const double xi = c.positions(0, i), yi = c.positions(1, i);
        const int cy = cell_y(yi);
        for (int dy = -1; dy <= 1; ++dy) {
            int row = cy + dy;
            double xs = 0;  // x offset of the image row: particles there appear at x + xs
            if (row >= ncy) { row -= ncy; xs = shift; }
            if (row < 0) { row += ncy; xs = -shift; }
            // Cells whose particles (at x + xs) can lie within rc of xi.
            const int lo = static_cast<int>(std::floor((xi - xs - rc) / csx));
            const int hi = static_cast<int>(std::floor((xi - xs + rc) / csx));
            const int count = std::min(hi - lo + 1, ncx);
            for (int k = 0; k < count; ++k) {
                const int col = ((lo + k) % ncx + ncx) % ncx;
                for (int j = cell_head_[row * ncx + col]; j >= 0; j = cell_next_[j])
                    if (j > i) add_if_close(c, i, j, skin_);
            }
        }
    }
    std::sort(pairs_.begin(), pairs_.end(), [](const NeighborPair& a, const NeighborPair& b) {
        return a.i != b.i ? a.i < b.i : a.j < b.j;
    });
}

}  // namespace jam
