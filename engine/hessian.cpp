#include "engine/hessian.hpp"

#include <Eigen/OrderingMethods>
#include <numeric>

#include "engine/errors.hpp"
#include "engine/observables.hpp"

namespace jam {

PairCurvature pair_curvature(const Potential& pot, double r, double s) {
    return std::visit(
        [&](const auto& q) {
            const PairTerm pt = q.evaluate(r, s);
            return PairCurvature{q.stiffness(r, s), pt.dudr / r, pt.dudr};
        },
        pot);
}

std::vector<int> contact_graph_order(int n, const ContactList& contacts) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(2 * contacts.size() + n);
    for (int j = 0; j < n; ++j) t.emplace_back(j, j, 1.0);
    for (const Contact& ct : contacts) {
        t.emplace_back(ct.i, ct.j, 1.0);
        t.emplace_back(ct.j, ct.i, 1.0);
    }
    Eigen::SparseMatrix<double> g(n, n);
    g.setFromTriplets(t.begin(), t.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
    Eigen::AMDOrdering<int> amd;
    amd(g, perm);
    // Eigen's orderings return the inverse permutation (perm[new] = old; SimplicialCholesky
    // permutes by its inverse).
    std::vector<int> rank(n);
    for (int q = 0; q < n; ++q) rank[perm.indices()[q]] = q;
    return rank;
}

Hessian assemble_hessian(const Configuration& c, const ContactList& contacts, const Potential& pot,
                         const HessianOptions& opt) {
    Hessian h;
    const int n = c.size();
    h.rattler = find_rattlers(n, contacts);
    h.dof.assign(n, -1);
    std::vector<char> touching(n, 0);
    if (opt.rattler_model)
        for (const Contact& ct : contacts) touching[ct.i] = touching[ct.j] = 1;
    int m = 0;
    std::vector<int> by_rank(n);
    std::iota(by_rank.begin(), by_rank.end(), 0);
    if (!opt.rank.empty()) {
        JAM_ASSERT(static_cast<int>(opt.rank.size()) == n,
                   "HessianOptions::rank: one per particle");
        for (int j = 0; j < n; ++j) by_rank[opt.rank[j]] = j;
    }
    for (int j = 0; j < n; ++j)
        if (!h.rattler[j] && opt.pin) {
            h.pinned = j;
            break;
        }
    for (int q = 0; q < n; ++q) {
        const int j = by_rank[q];
        if (j == h.pinned) continue;
        if (h.rattler[j]) {
            if (touching[j]) h.dof[j] = 2 * m++;
            continue;
        }
        h.dof[j] = 2 * m++;
    }
    h.n_rattlers = 0;
    for (int j = 0; j < n; ++j) h.n_rattlers += h.rattler[j];
    const int k = (opt.shear ? 1 : 0) + (opt.dilation ? 1 : 0);
    if (opt.shear) h.shear_col = 0;
    if (opt.dilation) h.dilation_col = opt.shear ? 1 : 0;
    const int gc = h.shear_col, sc = h.dilation_col;
    h.mixed = Eigen::MatrixXd::Zero(2 * m, k);
    h.box = Eigen::MatrixXd::Zero(k, k);

    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(16 * contacts.size());
    const bool lower = opt.lower_only;
    auto put = [&](int r, int col, double v) {
        if (!lower || r >= col) trip.emplace_back(r, col, v);
    };
    // Row p of a pair block K between dofs a and b (-1: pinned): +K on the diagonal blocks,
    // -K off them.
    auto put_pair_row = [&](int a, int b, const Mat2& K, int p) {
        for (int q = 0; q < 2; ++q) {
            if (a >= 0) put(a + p, a + q, K(p, q));
            if (b >= 0) put(b + p, b + q, K(p, q));
            if (a >= 0 && b >= 0) {
                put(a + p, b + q, -K(p, q));
                put(b + p, a + q, -K(p, q));
            }
        }
    };
    // Gauss-Newton block of a contact with a rattler (see HessianOptions::rattler_model).
    auto rattler_block = [&](const Contact& ct) {
        const int a = h.dof[ct.i], b = h.dof[ct.j];
        const double r = ct.rij.norm();
        const double s = 0.5 * (c.diameters[ct.i] + c.diameters[ct.j]);
        const PairCurvature cv = pair_curvature(pot, r, s);
        const Vec2 nhat = ct.rij / r;
        const Mat2 K = cv.k * nhat * nhat.transpose();
        for (int p = 0; p < 2; ++p) {
            put_pair_row(a, b, K, p);
            if (a >= 0 && h.rattler[ct.i])
                trip.emplace_back(a + p, a + p, opt.rattler_shift * cv.k);
            if (b >= 0 && h.rattler[ct.j])
                trip.emplace_back(b + p, b + p, opt.rattler_shift * cv.k);
        }
    };
    for (const Contact& ct : contacts) {
        if (h.rattler[ct.i] || h.rattler[ct.j]) {
            if (opt.rattler_model) rattler_block(ct);
            continue;
        }
        ++h.n_contacts;
        const int a = h.dof[ct.i], b = h.dof[ct.j];  // -1: pinned
        const double r = ct.rij.norm();
        const double s = 0.5 * (c.diameters[ct.i] + c.diameters[ct.j]);
        const PairCurvature cv = pair_curvature(pot, r, s);
        const Vec2 nhat = ct.rij / r;
        // Pair block K = U'' n n^T + (U'/r) (1 - n n^T).
        const Mat2 K =
            cv.k * nhat * nhat.transpose() + cv.t * (Mat2::Identity() - nhat * nhat.transpose());
        for (int p = 0; p < 2; ++p) put_pair_row(a, b, K, p);
        if (k == 0) continue;
        const Vec2 es(ct.rij.y(), 0.0);  // d r / d g
        const Vec2& ed = ct.rij;         // d r / d s
        auto column = [&](int col, Vec2 v) {
            if (b >= 0) h.mixed.block<2, 1>(b, col) += v;
            if (a >= 0) h.mixed.block<2, 1>(a, col) -= v;
        };
        if (opt.shear) {
            h.box(gc, gc) += es.dot(K * es);
            Vec2 v = K * es;
            if (opt.stress_terms) v.y() += cv.dudr * nhat.x();
            column(gc, v);
        }
        if (opt.dilation) {
            h.box(sc, sc) += ed.dot(K * ed);
            Vec2 v = K * ed;
            if (opt.stress_terms) v += cv.dudr * nhat;
            column(sc, v);
        }
        if (opt.shear && opt.dilation) {
            double x = es.dot(K * ed);
            if (opt.stress_terms) x += cv.dudr * nhat.dot(es);
            h.box(gc, sc) += x;
        }
    }
    if (opt.shear && opt.dilation) h.box(sc, gc) = h.box(gc, sc);
    if (opt.dilation) h.box(sc, sc) += 2.0 * opt.pressure * c.box.area();
    h.particles.resize(2 * m, 2 * m);
    h.particles.setFromTriplets(trip.begin(), trip.end());
    return h;
}

}  // namespace jam
