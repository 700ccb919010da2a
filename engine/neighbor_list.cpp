#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/errors.hpp"

namespace jam {

void NeighborList::image_offsets(const Box& box, double (&ox)[kImages], double (&oy)[kImages]) {
    for (int nx = -2; nx <= 2; ++nx)
        for (int ny = -1; ny <= 1; ++ny) {
            const Vec2 o = box.image_offset(nx, ny);
            ox[image_code(nx, ny)] = o.x();
            oy[image_code(nx, ny)] = o.y();
        }
}

bool NeighborList::needs_rebuild(const Configuration& c) const {
    if (!built_ || c.size() != ref_n_) return true;
    const Box& b = c.box;
    if (b.strain_branch() != ref_box_.strain_branch()) return true;
    const double s = b.lx() / ref_box_.lx();
    if (std::abs(b.ly() / ref_box_.ly() - s) > 1e-12 * s) return true;  // anisotropic: rebuild
    const double dg = b.strain() - ref_box_.strain();
    const double affine = (std::abs(s - 1.0) + std::abs(dg) * s) * (max_s_ + skin_);
    if (affine >= skin_) return true;
    const double* __restrict r = c.positions.data();
    Tracking& tr = track_;
    const bool same = tr.on && tr.scanned && tr.data == r && tr.lx == b.lx() && tr.ly == b.ly() &&
                      tr.strain == b.strain();
    if (same) {
        // A step moves a particle by its reported displacement plus the rounding of the
        // addition, at most 2^-52 |x| per coordinate, and the scan's own result carries a few
        // roundings of that size: |x| stays below 2 (lx + ly) (1 + |strain|) + 2 between builds
        // (wrapped at a build, then moved by less than the skin).
        const double x = 2.0 * (b.lx() + b.ly()) * (1.0 + std::abs(b.strain())) + 2.0;
        const double slack = static_cast<double>(tr.steps + 8) * 4e-16 * x;
        if (2.0 * (tr.scanned_max + tr.moved + slack) + affine < skin_ * (1.0 - 1e-12))
            return false;
    }
    // Largest squared non-affine displacement, in four independent maxima (exact in any order)
    // so no chain of dependent comparisons runs through all particles.
    constexpr int kLanes = 4;
    double m[kLanes] = {};
    const auto n = c.positions.cols();
    const double* __restrict r0 = ref_positions_.data();
    const double sdg = dg * s;
    ++scans_;
    if (threaded(static_cast<int>(n))) {
        // Chunks per thread (a maximum is exact in any split).
        ThreadPool& pool = pool_.get(threads_);
        const int chunks = threads_;
        std::vector<double> part(static_cast<size_t>(chunks));
        pool.run(chunks, [&](int k) {
            const Eigen::Index q0 = n * k / chunks, q1 = n * (k + 1) / chunks;
            double mk = 0;
            for (Eigen::Index q = q0; q < q1; ++q) {
                const double dx = r[2 * q] - (s * r0[2 * q] + sdg * r0[2 * q + 1]);
                const double dy = r[2 * q + 1] - s * r0[2 * q + 1];
                const double d2 = dx * dx + dy * dy;
                mk = mk > d2 ? mk : d2;
            }
            part[k] = mk;
        });
        double mx = 0;
        for (int k = 0; k < chunks; ++k) mx = std::max(mx, part[k]);
        const double d = std::sqrt(mx);
        if (tr.on) tr.scanned_at(c, d);
        return 2.0 * d + affine >= skin_;
    }
    Eigen::Index j = 0;
    for (; j + kLanes <= n; j += kLanes)
        for (int l = 0; l < kLanes; ++l) {
            const Eigen::Index q = 2 * (j + l);
            const double dx = r[q] - (s * r0[q] + sdg * r0[q + 1]);
            const double dy = r[q + 1] - s * r0[q + 1];
            const double d2 = dx * dx + dy * dy;
            m[l] = m[l] > d2 ? m[l] : d2;
        }
    for (; j < n; ++j) {
        const double dx = r[2 * j] - (s * r0[2 * j] + sdg * r0[2 * j + 1]);
        const double dy = r[2 * j + 1] - s * r0[2 * j + 1];
        m[0] = std::max(m[0], dx * dx + dy * dy);
    }
    const double max_d2 = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
    const double d = std::sqrt(max_d2);
    if (tr.on) tr.scanned_at(c, d);
    return 2.0 * d + affine >= skin_;
}

const NeighborList::Transpose& NeighborList::transpose() const {
    if (transposed_) return transpose_;
    const int n = ref_n_;
    Transpose& tr = transpose_;
    tr.start.assign(static_cast<size_t>(n) + 1, 0);
    tr.before.assign(static_cast<size_t>(n), 0);
    tr.pair.resize(pairs_.size());
    for (const NeighborPair& p : pairs_) ++tr.start[p.j + 1];
    for (int k = 0; k < n; ++k) tr.start[k + 1] += tr.start[k];
    std::vector<int> own(static_cast<size_t>(n));  // first pair of particle k's own segment
    for (int t = 0; t < n; ++t) own[order_[t]] = starts_[t];
    std::vector<int> fill(tr.start.begin(), tr.start.end() - 1);
    const int np = static_cast<int>(pairs_.size());
    for (int p = 0; p < np; ++p) {
        const int k = pairs_[p].j;
        tr.pair[fill[k]++] = p;
        tr.before[k] += p < own[k];
    }
    transposed_ = true;
    return tr;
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
    JAM_ASSERT(std::abs(nx) <= 2 && std::abs(ny) <= 1, "pair image outside the 15-cell table");
    pairs_.push_back({i, j, static_cast<std::int16_t>(nx), static_cast<std::int16_t>(ny),
                      image_code(static_cast<int>(nx), static_cast<int>(ny)), s, 1.0 / s});
}

std::vector<std::pair<int, int>> coincident_pairs(const Configuration& c, double rel_tol,
                                                  size_t limit) {
    std::vector<std::pair<int, int>> out;
    if (c.size() < 2 || !c.problems().empty()) return out;
    Configuration w = c;
    NeighborList list(0.01);
    list.build(w);
    for (const NeighborPair& p : list.pairs()) {
        const Vec2 d = w.box.minimum_image(Vec2(w.positions.col(p.j) - w.positions.col(p.i)));
        if (d.norm() < rel_tol * p.s) {
            out.emplace_back(p.i, p.j);
            if (out.size() >= limit) break;
        }
    }
    return out;
}

std::vector<NeighborPair> NeighborList::brute_force(const Configuration& c, double skin) {
    NeighborList tmp(skin);
    const int n = c.size();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) tmp.add_if_close(c, i, j, skin);
    return {tmp.pairs_.begin(), tmp.pairs_.end()};
}

void NeighborList::build(Configuration& c) {
    JAM_ASSERT(skin_ > 0, "neighbour-list skin must be positive");
    c.wrap();
    pairs_.clear();
    const int n = c.size();
    max_s_ = c.diameters.size() ? c.diameters.maxCoeff() : 0.0;
    const double rc = max_s_ + skin_;
    const int ncx = static_cast<int>(std::floor(c.box.lx() / rc));
    const int ncy = static_cast<int>(std::floor(c.box.ly() / rc));
    order_.resize(n);
    starts_.assign(n + 1, 0);
    spatial_ = false;
    if (ncx < 3 || ncy < 3) {
        for (int i = 0; i < n; ++i) {
            order_[i] = i;
            for (int j = i + 1; j < n; ++j) add_if_close(c, i, j, skin_);
            starts_[i + 1] = static_cast<int>(pairs_.size());
        }
    } else {
        build_cells(c);
    }
    most_pairs_ = 0;
    for (int t = 0; t < n; ++t) most_pairs_ = std::max(most_pairs_, starts_[t + 1] - starts_[t]);
    ref_positions_ = c.positions;
    ref_box_ = c.box;
    ref_n_ = c.size();
    if (track_.on) track_.scanned_at(c, 0.0);  // the positions are the reference: none moved
    transposed_ = false;
    built_ = true;
    ++builds_;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(JAM_NO_CLONES)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void NeighborList::build_cells(const Configuration& c) {
    const double rc = max_s_ + skin_;
    const double lx = c.box.lx(), ly = c.box.ly();
    const int ncx = static_cast<int>(std::floor(lx / rc));
    const int ncy = static_cast<int>(std::floor(ly / rc));
    const double csx = lx / ncx, csy = ly / ncy;
    const int n = c.size();
    const int ncell = ncx * ncy;
    auto cell_x = [&](double x) {
        return std::clamp(static_cast<int>(std::floor(x / csx)), 0, ncx - 1);
    };
    auto cell_y = [&](double y) {
        return std::clamp(static_cast<int>(std::floor(y / csy)), 0, ncy - 1);
    };
    // Particles binned by cell (a counting sort, stable: increasing index within a cell), their
    // coordinates and diameters copied alongside, so the search reads contiguous memory.
    cell_of_.resize(n);
    cell_start_.assign(static_cast<size_t>(ncell) + 1, 0);
    for (int j = 0; j < n; ++j) {
        cell_of_[j] = cell_y(c.positions(1, j)) * ncx + cell_x(c.positions(0, j));
        ++cell_start_[cell_of_[j] + 1];
    }
    for (int q = 0; q < ncell; ++q) cell_start_[q + 1] += cell_start_[q];
    bin_.resize(n);
    {
        std::vector<int>& fill = cell_fill_;
        fill.assign(cell_start_.begin(), cell_start_.end() - 1);
        for (int j = 0; j < n; ++j) {
            const int q = fill[cell_of_[j]]++;
            bin_[q] = {c.positions(0, j), c.positions(1, j), c.diameters[j], j};
        }
    }
    // The visiting order: by index, or (large systems) cell by cell, row by row.
    spatial_ = n >= kSpatialOrderMin;
    for (int t = 0; t < n; ++t) order_[t] = spatial_ ? bin_[t].index : t;
    // For each particle, the 3 rows of cells around it; a row across the top or bottom edge is
    // an image row (n_y = +-1) whose particles appear shifted by +-shift in x; each cell column
    // outside [0, ncx) is an image column (n_x). The separation is formed directly from the
    // image offsets, so no minimum-image rounding is needed (rc < L/3 makes the image unique).
    const double shift = c.box.shift();
    const Binned* __restrict bins = bin_.data();
    // Per particle: the stencil's (at most 3 x 3) cells with their image, and the candidates
    // that are kept, as bin position << 4 | stencil entry (a few per particle, so the search
    // itself stores 4 bytes per candidate, not a pair).
    struct Stencil {
        std::int16_t nx, ny;
        std::uint8_t code;
    };
    JAM_ASSERT(n < (1 << 27), "too many particles for the cell search's candidate codes");
    // The pairs of visiting positions [t0, t1), appended to `dst` from `used` on; ends[t - t0]:
    // the end of t's pairs there. cand: the kept candidates of one particle.
    auto search = [&](int t0, int t1, PairVector& dst, size_t& used, int* ends,
                      std::vector<int>& cand) {
        Stencil stencil[9];
        for (int t = t0; t < t1; ++t) {
            // i's own data: from the bins in the spatial order (contiguous there), else by index.
            const int i = order_[t];
            const double xi = spatial_ ? bins[t].x : c.positions(0, i);
            const double yi = spatial_ ? bins[t].y : c.positions(1, i);
            const double si = spatial_ ? bins[t].diameter : c.diameters[i];
            const int cy = cell_y(yi);
            int kept = 0, entry = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                int row = cy + dy, ny = 0;
                if (row >= ncy) {
                    row -= ncy;
                    ny = 1;
                }
                if (row < 0) {
                    row += ncy;
                    ny = -1;
                }
                const double xs = ny * shift;
                const int lo = static_cast<int>(std::floor((xi - xs - rc) / csx));
                const int hi = static_cast<int>(std::floor((xi - xs + rc) / csx));
                const int count = std::min(hi - lo + 1, ncx);
                // The first column's cell and image column (lo lies within two box widths).
                int col = lo, nx = 0;
                while (col < 0) col += ncx, --nx;
                while (col >= ncx) col -= ncx, ++nx;
                const int* row_start = cell_start_.data() + static_cast<size_t>(row) * ncx;
                for (int k = 0; k < count; ++k, ++col, ++entry) {
                    if (col == ncx) col = 0, ++nx;
                    JAM_ASSERT(entry < 9, "a cell stencil of more than 3 x 3 cells");
                    stencil[entry] = {static_cast<std::int16_t>(nx), static_cast<std::int16_t>(ny),
                                      image_code(nx, ny)};
                    const double ox = nx * lx + xs, oy = ny * ly;
                    const int q0 = row_start[col], q1 = row_start[col + 1];
                    if (cand.size() < static_cast<size_t>(kept + q1 - q0))
                        cand.resize(2 * static_cast<size_t>(kept + q1 - q0) + 64);
                    int* __restrict out = cand.data();
                    // Branch-free: every candidate is written, the count advances for the kept
                    // ones (which candidates are kept is unpredictable).
                    for (int q = q0; q < q1; ++q) {
                        const Binned& b = bins[q];
                        const double dxx = b.x + ox - xi;
                        const double dyy = b.y + oy - yi;
                        const double rcp = 0.5 * (si + b.diameter) + skin_;
                        out[kept] = q << 4 | entry;
                        kept += (b.index > i) & (dxx * dxx + dyy * dyy < rcp * rcp);
                    }
                }
            }
            // j increasing within the group (a few pairs: insertion sort). A pair (i, j) appears
            // once: rc < L/3 makes its image unique.
            int* __restrict cd = cand.data();
            for (int a = 1; a < kept; ++a) {
                const int v = cd[a];
                const int jv = bins[v >> 4].index;
                int b = a;
                for (; b > 0 && bins[cd[b - 1] >> 4].index > jv; --b) cd[b] = cd[b - 1];
                cd[b] = v;
            }
            if (dst.size() < used + static_cast<size_t>(kept))
                dst.resize(2 * (used + static_cast<size_t>(kept)) + 64);
            NeighborPair* __restrict pb = dst.data();
            for (int a = 0; a < kept; ++a) {
                const Binned& b = bins[cd[a] >> 4];
                const Stencil& e = stencil[cd[a] & 15];
                const double s = 0.5 * (si + b.diameter);
                pb[used++] = {i, b.index, e.nx, e.ny, e.code, s, 1.0 / s};
            }
            ends[t - t0] = static_cast<int>(used);
        }
    };
    if (!threaded(n)) {
        size_t used = 0;  // pairs written so far
        search(0, n, pairs_, used, starts_.data() + 1, cand_);
        pairs_.resize(used);
        return;
    }
    // On threads: fixed blocks of the visiting order, each into its own buffer, then joined in
    // block order, which is the serial list entry for entry.
    constexpr int kBlockParticles = 512;
    const int nb = (n + kBlockParticles - 1) / kBlockParticles;
    if (blocks_.size() < static_cast<size_t>(nb)) blocks_.resize(static_cast<size_t>(nb));
    ThreadPool& pool = pool_.get(threads_);
    pool.run(nb, [&](int b) {
        const int t0 = b * kBlockParticles, t1 = std::min(n, t0 + kBlockParticles);
        blocks_[b].used = 0;
        search(t0, t1, blocks_[b].pairs, blocks_[b].used, starts_.data() + t0 + 1, blocks_[b].cand);
    });
    size_t total = 0;
    for (int b = 0; b < nb; ++b) {
        blocks_[b].offset = total;
        total += blocks_[b].used;
    }
    pairs_.resize(total);
    pool.run(nb, [&](int b) {
        const Block& k = blocks_[b];
        std::copy(k.pairs.begin(), k.pairs.begin() + static_cast<std::ptrdiff_t>(k.used),
                  pairs_.begin() + static_cast<std::ptrdiff_t>(k.offset));
        const int t0 = b * kBlockParticles, t1 = std::min(n, t0 + kBlockParticles);
        for (int t = t0; t < t1; ++t) starts_[t + 1] += static_cast<int>(k.offset);
    });
}

}  // namespace jam
