// The Hessian (engine/hessian.hpp) against central differences of the generalised forces,
// box rows and columns included, on sheared (Lees-Edwards) boxes; translations are its zero
// modes; linear_response still agrees with the strain slope (test_protocols).
#include <gtest/gtest.h>

#include "engine/energy_model.hpp"
#include "engine/hessian.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

// Gradient of the minimised function in the Hessian's coordinates (dr, g, s) at the
// displacement (particle dof q by x, or the box coordinates g, s):  r <- s S(g) (r + dr).
struct Gradient {
    Configuration base;
    Potential pot;
    double p0;
    bool shear, dilation;

    VecX operator()(int particle_dof, double x, double g, double s) const {
        Configuration c = base;
        if (particle_dof >= 0) c.positions(particle_dof % 2, particle_dof / 2) += x;
        c.box.shear_affine(c.positions, g);
        c.box.scale_affine(c.positions, s);
        EnergyModel m(pot);
        Positions f(2, c.size());
        const ForceResult r = m.compute(c, f);
        // Chain rule through r = s S(g) (r0 + dr): dE/ddr = s S^T grad U, dE/dg = the virial's
        // xy entry, dE/ds = (tr(virial) + 2 P0 A) / s.
        Mat2 st;
        st << 1, 0, g, 1;
        VecX out(2 * c.size() + 2);
        for (int j = 0; j < c.size(); ++j) out.segment<2>(2 * j) = -s * (st * f.col(j));
        out[2 * c.size()] = r.virial(0, 1);
        out[2 * c.size() + 1] = (r.virial.trace() + 2 * p0 * c.box.area()) / s;
        return out;
    }
};

void check_against_differences(const Configuration& c, const Potential& pot, double p0) {
    HessianOptions opt;
    opt.shear = true;
    opt.dilation = true;
    opt.pressure = p0;
    Configuration cc = c;
    EnergyModel m(pot);
    const ContactList contacts = m.contacts(cc);
    const Hessian h = assemble_hessian(cc, contacts, pot, opt);
    ASSERT_EQ(h.n_rattlers, 0) << "the fixture should have no rattlers";
    ASSERT_GE(h.pinned, 0);
    const int n = c.size();
    const Gradient grad{cc, pot, p0, true, true};
    const Eigen::MatrixXd hp(h.particles);
    const double hstep = 1e-6;
    // Row index of a full-gradient entry in the Hessian's dofs (-1: pinned).
    auto hrow = [&](int full) -> int {
        if (full >= 2 * n) return -1;
        const int d = h.dof[full / 2];
        return d < 0 ? -1 : d + full % 2;
    };
    double scale = hp.cwiseAbs().maxCoeff();
    int checked = 0;
    // Particle columns.
    for (int j = 0; j < n; ++j) {
        if (h.dof[j] < 0) continue;
        for (int a = 0; a < 2; ++a) {
            const int q = 2 * j + a;
            const VecX col = (grad(q, hstep, 0, 1) - grad(q, -hstep, 0, 1)) / (2 * hstep);
            for (int full = 0; full < 2 * n; ++full) {
                const int r = hrow(full);
                if (r < 0) continue;
                ASSERT_NEAR(hp(r, h.dof[j] + a), col[full], 1e-6 * scale)
                    << "d2U/dr_" << full << " dr_" << q;
            }
            // Box rows: d2U/dg dr_q, d2H/ds dr_q, by differences of the box gradient.
            EXPECT_NEAR(h.mixed(h.dof[j] + a, h.shear_col), col[2 * n],
                        1e-6 * std::max(1.0, std::abs(col[2 * n])))
                << "d2U/dg dr_" << q;
            EXPECT_NEAR(h.mixed(h.dof[j] + a, h.dilation_col), col[2 * n + 1],
                        1e-6 * std::max(1.0, std::abs(col[2 * n + 1])))
                << "d2H/ds dr_" << q;
            ++checked;
        }
    }
    EXPECT_GT(checked, n);
    // Box columns.
    const VecX cg = (grad(-1, 0, hstep, 1) - grad(-1, 0, -hstep, 1)) / (2 * hstep);
    const VecX cs = (grad(-1, 0, 0, 1 + hstep) - grad(-1, 0, 0, 1 - hstep)) / (2 * hstep);
    for (int full = 0; full < 2 * n; ++full) {
        const int r = hrow(full);
        if (r < 0) continue;
        EXPECT_NEAR(h.mixed(r, h.shear_col), cg[full], 1e-6 * scale) << "d2U/dr dg, " << full;
        EXPECT_NEAR(h.mixed(r, h.dilation_col), cs[full], 1e-6 * scale) << "d2H/dr ds, " << full;
    }
    const double bscale = h.box.cwiseAbs().maxCoeff();
    EXPECT_NEAR(h.box(h.shear_col, h.shear_col), cg[2 * n], 1e-7 * bscale);
    EXPECT_NEAR(h.box(h.dilation_col, h.dilation_col), cs[2 * n + 1], 1e-7 * bscale);
    EXPECT_NEAR(h.box(h.shear_col, h.dilation_col), cg[2 * n + 1], 1e-7 * bscale);
    EXPECT_NEAR(h.box(h.dilation_col, h.shear_col), cs[2 * n], 1e-7 * bscale);
}

TEST(Hessian, MatchesForceDifferencesOnShearedBoxHarmonic) {
    // Dense random overlaps: no rattlers, forces far from balance (the stress terms matter).
    for (double strain : {0.3, 1.7, -2.2})
        check_against_differences(test::random_config(40, 2.2, 3, strain), Harmonic{}, 0.0);
}

TEST(Hessian, MatchesForceDifferencesHertzAndEnthalpy) {
    check_against_differences(test::random_config(40, 2.2, 35, 0.45), PowerLaw{1.0, 2.5}, 0.0);
    check_against_differences(test::random_config(40, 2.2, 35, 0.8), Harmonic{}, 0.37);
}

TEST(Hessian, TranslationsAreZeroModesAndPinningRemovesThem) {
    Configuration c = test::random_config(40, 2.2, 7, 0.2);
    EnergyModel m;
    const ContactList contacts = m.contacts(c);
    HessianOptions free;
    free.pin = false;
    const Hessian h = assemble_hessian(c, contacts, Harmonic{}, free);
    EXPECT_EQ(h.pinned, -1);
    for (int d = 0; d < 2; ++d) {
        VecX t = VecX::Zero(h.particle_dofs());
        for (int j = 0; j < h.particle_dofs() / 2; ++j) t[2 * j + d] = 1.0;
        EXPECT_LT((h.particles * t).norm(), 1e-12 * h.particles.norm());
    }
    const Hessian p = assemble_hessian(c, contacts, Harmonic{}, {});
    EXPECT_EQ(p.particle_dofs(), h.particle_dofs() - 2);
    int first = 0;
    while (p.rattler[first]) ++first;
    EXPECT_EQ(p.pinned, first);  // the lowest-index non-rattler
    EXPECT_EQ(p.dof[first], -1);
}

TEST(Hessian, RattlersAreLeftOut) {
    // A loose packing has rattlers; none of them gets a dof, and the network counts only the
    // contacts between non-rattlers.
    Configuration c = test::random_config(200, 0.6, 2);
    EnergyModel m;
    const ContactList contacts = m.contacts(c);
    const Hessian h = assemble_hessian(c, contacts, Harmonic{}, {});
    ASSERT_GT(h.n_rattlers, 0);
    int free = 0;
    for (int j = 0; j < c.size(); ++j) {
        if (h.rattler[j]) {
            EXPECT_EQ(h.dof[j], -1);
        }
        free += h.dof[j] >= 0;
    }
    EXPECT_EQ(2 * free, h.particle_dofs());
    EXPECT_EQ(free + 1 + h.n_rattlers, c.size());
    long nr = 0;
    for (const Contact& k : contacts) nr += !h.rattler[k.i] && !h.rattler[k.j];
    EXPECT_EQ(nr, h.n_contacts);
}

}  // namespace
