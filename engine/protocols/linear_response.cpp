#include "engine/protocols/linear_response.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include "engine/observables.hpp"

namespace jam {

namespace {

// d2U/dr2 and U'(r) for the model's potential.
struct Curvature {
    double k, t;  // k = U''(r), t = U'(r)/r
};

Curvature curvature(const Potential& pot, double r, double s) {
    return std::visit(
        [&](const auto& q) {
            const PairTerm pt = q.evaluate(r, s);
            return Curvature{q.stiffness(r, s), pt.dudr / r};
        },
        pot);
}

}  // namespace

LinearResponse linear_response(Configuration& c, EnergyModel& model) {
    LinearResponse out;
    const ContactList contacts = model.contacts(c);
    const int n = c.size();
    const std::vector<bool> rattler = find_rattlers(n, contacts);
    std::vector<int> index(n, -1);
    int m = 0;
    for (int j = 0; j < n; ++j)
        if (!rattler[j]) index[j] = m++;
    out.n_rattlers = n - m;
    if (m < 2) return out;

    std::vector<Eigen::Triplet<double>> trip;
    VecX xi_shear = VecX::Zero(2 * m), xi_bulk = VecX::Zero(2 * m);
    double born_shear = 0, born_bulk = 0;
    for (const Contact& ct : contacts) {
        const int a = index[ct.i], b = index[ct.j];
        if (a < 0 || b < 0) continue;
        const double r = ct.rij.norm();
        const double s = 0.5 * (c.diameters[ct.i] + c.diameters[ct.j]);
        const Curvature cv = curvature(model.potential(), r, s);
        const Vec2 nhat = ct.rij / r;
        // Pair Hessian block K = k n n^T + t (1 - n n^T).
        const Mat2 K =
            cv.k * nhat * nhat.transpose() + cv.t * (Mat2::Identity() - nhat * nhat.transpose());
        for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q) {
                trip.emplace_back(2 * a + p, 2 * a + q, K(p, q));
                trip.emplace_back(2 * b + p, 2 * b + q, K(p, q));
                trip.emplace_back(2 * a + p, 2 * b + q, -K(p, q));
                trip.emplace_back(2 * b + p, 2 * a + q, -K(p, q));
            }
        // Affine derivatives of r_ij: shear d r/d gamma = (y, 0); dilation (per unit ln L) = r.
        const Vec2 es(ct.rij.y(), 0.0);
        const Vec2 eb = ct.rij;
        born_shear += es.dot(K * es);
        born_bulk += eb.dot(K * eb);
        const Vec2 ks = K * es, kb = K * eb;
        xi_shear.segment<2>(2 * b) += ks;
        xi_shear.segment<2>(2 * a) -= ks;
        xi_bulk.segment<2>(2 * b) += kb;
        xi_bulk.segment<2>(2 * a) -= kb;
    }
    Eigen::SparseMatrix<double> h(2 * m, 2 * m);
    h.setFromTriplets(trip.begin(), trip.end());
    // Project out global translations (Xi is orthogonal to them already up to rounding).
    auto project = [&](VecX& v) {
        for (int d = 0; d < 2; ++d) {
            double mean = 0;
            for (int j = 0; j < m; ++j) mean += v[2 * j + d];
            mean /= m;
            for (int j = 0; j < m; ++j) v[2 * j + d] -= mean;
        }
    };
    project(xi_shear);
    project(xi_bulk);
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-12);
    cg.setMaxIterations(20 * 2 * m);
    cg.compute(h);
    const VecX us = cg.solve(xi_shear);
    out.cg_iterations = static_cast<int>(cg.iterations());
    out.cg_error = cg.error();
    const VecX ub = cg.solve(xi_bulk);
    const double area = c.box.area();
    out.g_affine = born_shear / area;
    out.g = (born_shear - xi_shear.dot(us)) / area;
    // Bulk: d2U/d(ln L)^2 = born_bulk - Xi.H+.Xi (+ first-order term from the virial),
    // K = (1/(4A)) d2U/d(lnL)^2 - ... for 2D isotropic dilation A = L^2: d/dA = 1/(2A) d/dlnL.
    // Here we report K = A d2U/dA2 = (1/(4A)) [d2U/dlnL^2 - dU/dlnL].
    double du_dlnl = 0;
    for (const Contact& ct : contacts) {
        const int a = index[ct.i], b = index[ct.j];
        if (a < 0 || b < 0) continue;
        du_dlnl += -ct.force * ct.rij.norm();
    }
    out.bulk = ((born_bulk - xi_bulk.dot(ub)) - du_dlnl) / (4.0 * area);
    return out;
}

}  // namespace jam
