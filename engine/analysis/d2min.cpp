#include "engine/analysis/d2min.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/errors.hpp"
#include "engine/neighbor_list.hpp"

namespace jam {

std::vector<std::string> D2minParams::problems() const {
    std::vector<std::string> out;
    if (!(radius > 0) || !std::isfinite(radius))
        out.push_back("radius must be > 0 (got " + std::to_string(radius) + ")");
    return out;
}

Mat2 affine_map(const Box& a, const Box& b) {
    // F (L_x, 0) = (L_x', 0) and F (gamma L_y, L_y) = (gamma' L_y', L_y'), with the exact
    // accumulated strains (not the shifts reduced modulo L_x: F must carry x += dgamma y).
    Mat2 f;
    const double sx = b.lx() / a.lx(), sy = b.ly() / a.ly();
    f(0, 0) = sx;
    f(1, 0) = 0;
    f(1, 1) = sy;
    f(0, 1) = (b.strain() * b.ly() - sx * a.strain() * a.ly()) / a.ly();
    return f;
}

D2minResult d2min(const Frame& from, const Frame& to, const D2minParams& p) {
    throw_if_problems(p.problems(), "d2min");
    const Configuration& c0 = from.config;
    const Configuration& c1 = to.config;
    const int n = c0.size();
    if (c1.size() != n)
        throw InputError("d2min: the frames hold " + std::to_string(n) + " and " +
                         std::to_string(c1.size()) + " particles");
    const double half = 0.5 * std::min({c0.box.lx(), c0.box.ly(), c1.box.lx(), c1.box.ly()});
    if (n > 0 && p.radius >= half)
        throw InputError("d2min: radius " + std::to_string(p.radius) +
                         " must be below half the box (" + std::to_string(half) + " sigma_S)");
    D2minResult r;
    r.affine = affine_map(c0.box, c1.box);
    r.d2min.assign(n, 0.0);
    r.neighbours.assign(n, 0);
    r.defined.assign(n, false);
    r.nonaffine.resize(2, n);
    for (int i = 0; i < n; ++i)
        r.nonaffine.col(i) =
            c1.box.minimum_image(Vec2(c1.positions.col(i)) - r.affine * c0.positions.col(i));

    // Neighbours within the radius in `from`: a Verlet list whose skin reaches the radius for
    // the smallest pair distance s_ij (pairs are kept while |r| < s_ij + skin).
    std::vector<Mat2> xs(n, Mat2::Zero()), ys(n, Mat2::Zero());
    std::vector<std::vector<std::pair<int, Vec2>>> nb(n);
    if (n > 1) {
        Configuration ref = c0;
        const double smin = ref.diameters.minCoeff();
        NeighborList list(std::max(p.radius - smin, 1e-9));
        list.build(ref);
        const double r2max = p.radius * p.radius;
        for (const NeighborPair& q : list.pairs()) {
            const Vec2 d0 = Vec2(ref.positions.col(q.j) - ref.positions.col(q.i)) +
                            ref.box.image_offset(q.nx, q.ny);
            if (d0.squaredNorm() >= r2max) continue;
            const Vec2 d =
                c1.box.minimum_image(Vec2(c1.positions.col(q.j) - c1.positions.col(q.i)));
            nb[q.i].push_back({q.j, d0});
            nb[q.j].push_back({q.i, -d0});
            xs[q.i] += d * d0.transpose();
            xs[q.j] += d * d0.transpose();  // (-d)(-d0)^T
            ys[q.i] += d0 * d0.transpose();
            ys[q.j] += d0 * d0.transpose();
        }
    }
    double sum = 0;
    int defined = 0;
    for (int i = 0; i < n; ++i) {
        r.neighbours[i] = static_cast<int>(nb[i].size());
        const Mat2& y = ys[i];
        const double det = y.determinant(), tr = y.trace();
        if (nb[i].size() < 2 || !(det > 1e-12 * tr * tr)) continue;  // collinear or alone
        const Mat2 j = xs[i] * y.inverse();
        const Vec2 ri = c1.positions.col(i);
        double s = 0;
        for (const auto& [k, d0] : nb[i]) {
            const Vec2 d = c1.box.minimum_image(Vec2(c1.positions.col(k)) - ri);
            s += (d - j * d0).squaredNorm();
        }
        r.d2min[i] = s;
        r.defined[i] = true;
        sum += s;
        ++defined;
        if (r.argmax < 0 || s > r.max) {
            r.max = s;
            r.argmax = i;
        }
    }
    r.mean = defined > 0 ? sum / defined : 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = r.nonaffine.col(i).norm();
        r.nonaffine_mean += u / std::max(1, n);
        r.nonaffine_max = std::max(r.nonaffine_max, u);
    }

    // Contacts made and broken, as (i, j) pairs with i < j.
    auto pairs = [](const ContactList& cl) {
        std::vector<std::pair<int, int>> v;
        v.reserve(cl.size());
        for (const Contact& c : cl) v.emplace_back(std::min(c.i, c.j), std::max(c.i, c.j));
        std::sort(v.begin(), v.end());
        return v;
    };
    const auto a = pairs(from.contacts), b = pairs(to.contacts);
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(r.made));
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r.broken));
    return r;
}

std::vector<int> largest_d2min(const D2minResult& r, int k) {
    const int n = static_cast<int>(r.d2min.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const int top = std::clamp(k, 0, n);
    std::partial_sort(order.begin(), order.begin() + top, order.end(),
                      [&](int x, int y) { return r.d2min[x] > r.d2min[y]; });
    order.resize(top);
    return order;
}

}  // namespace jam
