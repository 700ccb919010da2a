// Identities of the pair loop: forces are minus the gradient of the energy, they sum to zero,
// the virial stress is the strain derivative of the energy, and the thermodynamic pressure
// identity holds; on random overlapping packings at zero and at large strains.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy_model.hpp"
#include "support/fixtures.hpp"

using namespace jam;
using jam::test::central_diff;
using jam::test::random_config;
using jam::test::total_energy;

namespace {

class ForceIdentities : public ::testing::TestWithParam<double> {};

TEST_P(ForceIdentities, ForceIsMinusGradient) {
    for (const Potential& pot : {Potential(Harmonic{}), Potential(PowerLaw{1.0, 2.5})}) {
        Configuration c = random_config(64, 0.9, 3, GetParam());
        EnergyModel m(pot);
        Positions f(2, c.size());
        m.compute(c, f);
        const double h = 1e-6;
        for (int j = 0; j < c.size(); j += 7)
            for (int d = 0; d < 2; ++d) {
                auto e = [&](double x) {
                    Configuration cc = c;
                    cc.positions(d, j) = x;
                    return total_energy(cc, pot);
                };
                const double fd = -central_diff(e, c.positions(d, j), h);
                EXPECT_NEAR(f(d, j), fd, 1e-7 * std::max(1.0, std::abs(fd))) << "particle " << j;
            }
    }
}

TEST_P(ForceIdentities, ForcesSumToZero) {
    Configuration c = random_config(200, 0.95, 5, GetParam());
    EnergyModel m;
    Positions f(2, c.size());
    m.compute(c, f);
    EXPECT_LT(f.rowwise().sum().norm(), 1e-12 * f.cwiseAbs().sum());
    EXPECT_GT(f.cwiseAbs().sum(), 1.0);  // the packing really overlaps
}

TEST_P(ForceIdentities, ShearStressIsStrainDerivative) {
    // sigma_xy = (1/A) dU/dgamma under the affine strain x += dgamma y (Box::shear_affine).
    Configuration c = random_config(100, 0.9, 7, GetParam());
    EnergyModel m;
    const ForceResult r = m.energy(c);
    const double sxy = r.virial(0, 1) / c.box.area();
    auto e = [&](double g) {
        Configuration cc = c;
        cc.box.shear_affine(cc.positions, g - c.box.strain());
        return total_energy(cc);
    };
    const double fd = central_diff(e, c.box.strain(), 1e-6) / c.box.area();
    EXPECT_NEAR(sxy, fd, 1e-7 * std::abs(fd) + 1e-12);
}

TEST_P(ForceIdentities, PressureIsMinusAreaDerivative) {
    Configuration c = random_config(100, 0.9, 11, GetParam());
    EnergyModel m;
    const ForceResult r = m.energy(c);
    const double p = pressure_from_stress(r.virial / c.box.area());
    const double a0 = c.box.area();
    auto e = [&](double a) {
        Configuration cc = c;
        cc.box.scale_affine(cc.positions, std::sqrt(a / a0));
        return total_energy(cc);
    };
    const double fd = -central_diff(e, a0, 1e-6 * a0);
    EXPECT_NEAR(p, fd, 1e-6 * std::abs(fd));
    // Thermodynamic identity P = (phi^2 / a_bar) dU/dphi, U per particle, a_bar = mean disk area.
    const double phi0 = c.packing_fraction();
    const double abar = c.disk_area() / c.size();
    auto u = [&](double phi) {
        Configuration cc = c;
        cc.set_packing_fraction(phi);
        return total_energy(cc) / cc.size();
    };
    EXPECT_NEAR(p, phi0 * phi0 / abar * central_diff(u, phi0, 1e-7), 1e-6 * p);
}

INSTANTIATE_TEST_SUITE_P(Strains, ForceIdentities, ::testing::Values(0.0, 0.3, 1.7, -2.2, 5.0));

TEST(TwoDisks, EnergyForceStressByHand) {
    // Disks of diameter 1 and 1.4 at distance 1.1: s = 1.2, overlap d = 1 - 1.1/1.2.
    Configuration c;
    c.box = Box::square(10.0);
    c.positions.resize(2, 2);
    c.positions << 2.0, 2.0 + 1.1 * 0.6, 3.0, 3.0 + 1.1 * 0.8;
    c.diameters.resize(2);
    c.diameters << 1.0, 1.4;
    c.species = Eigen::Vector2i(0, 1);
    c.images = Images::Zero(2, 2);
    EnergyModel m;
    Positions f(2, 2);
    const ForceResult r = m.compute(c, f);
    const double d = 1.0 - 1.1 / 1.2;
    EXPECT_NEAR(r.energy, 0.5 * d * d, 1e-15);
    const double fmag = d / 1.2;  // -dU/dr
    EXPECT_NEAR(f(0, 1), fmag * 0.6, 1e-14);
    EXPECT_NEAR(f(1, 1), fmag * 0.8, 1e-14);
    EXPECT_NEAR(f(0, 0), -fmag * 0.6, 1e-14);
    // sigma_xy = (1/A) x y U'(r)/r = -(1/A) (0.66)(0.88) fmag / 1.1
    EXPECT_NEAR(r.virial(0, 1) / c.box.area(), -0.66 * 0.88 * fmag / 1.1 / 100.0, 1e-15);
    EXPECT_EQ(r.n_contacts, 1);
    // Across the Lees-Edwards boundary: the same pair split by the top edge of a sheared box.
    Configuration s = c;
    s.box = Box::square(10.0, 0.37);
    s.positions << 5.0, 5.0 + 0.66 - 0.37 * 10.0, 9.8, 9.8 + 0.88 - 10.0;  // image one cell up
    s.wrap();
    EnergyModel m2;
    EXPECT_NEAR(m2.energy(s).energy, 0.5 * d * d, 1e-14);
}

TEST(TriangularLattice, PressureByHand) {
    // Equal unit disks on a triangular lattice of spacing a < 1: 6 contacts each,
    // U/N = 3 (1-a)^2 / 2 and P = sqrt(3) (1 - a) / a.
    const double a = 0.95;
    const int nx = 6, ny = 6, n = nx * ny;
    Configuration c = test::triangular_lattice(nx, ny, a);
    EnergyModel m;
    Positions f(2, n);
    const ForceResult res = m.compute(c, f);
    EXPECT_EQ(res.n_contacts, 3 * n);
    EXPECT_NEAR(res.energy / n, 1.5 * (1 - a) * (1 - a), 1e-14);
    EXPECT_NEAR(pressure_from_stress(res.virial / c.box.area()), std::sqrt(3.0) * (1 - a) / a,
                1e-12);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-13);
}

TEST(LeesEdwards, EqualsExplicitTiltedCellSum) {
    // Energy from an explicit sum over tilted-cell images r_j + n_x a1 + n_y a2 with
    // a1 = (L, 0), a2 = (gamma L, L) and the accumulated (not reduced) strain.
    for (double g : {0.0, 0.3, 1.7, -2.2}) {
        Configuration c = random_config(40, 0.9, 13, g);
        const double l = c.box.lx();
        double e = 0;
        for (int i = 0; i < c.size(); ++i)
            for (int j = i; j < c.size(); ++j)
                for (int ny = -3; ny <= 3; ++ny)
                    for (int nx = -6; nx <= 6; ++nx) {
                        if (i == j && (nx != 0 || ny != 0)) continue;  // self images: none overlap
                        if (i == j) continue;
                        const Vec2 d = c.positions.col(j) + Vec2(nx * l + ny * g * l, ny * l) -
                                       c.positions.col(i);
                        const double s = 0.5 * (c.diameters[i] + c.diameters[j]);
                        const double r = d.norm();
                        if (r < s) e += 0.5 * (1 - r / s) * (1 - r / s);
                    }
        EXPECT_NEAR(total_energy(c), e, 1e-12 * e) << "gamma " << g;
    }
}

}  // namespace
