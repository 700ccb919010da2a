#include "engine/protocols/linear_response.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include "engine/hessian.hpp"

namespace jam {

LinearResponse linear_response(const Configuration& c, EnergyModel& model) {
    LinearResponse out;
    const ContactList contacts = model.contacts(c);
    // Unpinned (translations are projected out below) and with the affine mixed columns
    // Xi = K e, K r: the formulas below hold at force balance, where the stress terms vanish.
    HessianOptions ho;
    ho.shear = true;
    ho.dilation = true;
    ho.pin = false;
    ho.stress_terms = false;
    const Hessian hs = assemble_hessian(c, contacts, model.potential(), ho);
    const std::vector<bool>& rattler = hs.rattler;
    const int m = hs.particle_dofs() / 2;
    out.n_rattlers = hs.n_rattlers;
    if (m < 2) return out;
    VecX xi_shear = hs.mixed.col(hs.shear_col), xi_bulk = hs.mixed.col(hs.dilation_col);
    const double born_shear = hs.box(hs.shear_col, hs.shear_col);
    const double born_bulk = hs.box(hs.dilation_col, hs.dilation_col);
    const Eigen::SparseMatrix<double>& h = hs.particles;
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
        if (rattler[ct.i] || rattler[ct.j]) continue;
        du_dlnl += -ct.force * ct.rij.norm();
    }
    out.bulk = ((born_bulk - xi_bulk.dot(ub)) - du_dlnl) / (4.0 * area);
    return out;
}

}  // namespace jam
