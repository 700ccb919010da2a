// Pebble-game rigid clusters (engine/analysis/rigidity.hpp) on hand-built networks whose answer
// is known by counting, on networks that wrap the periodic (Lees-Edwards) box, and on real
// jammed packings, where the count of independent bonds is checked against the numerical rank
// of the rigidity (compatibility) matrix.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <random>

#include "engine/analysis/rigidity.hpp"
#include "engine/errors.hpp"
#include "engine/fire.hpp"
#include "engine/measure.hpp"

using namespace jam;

namespace {

// A frame with disks at `pos` in `box` and unit-force bonds between the given pairs; r_ij is
// the minimum image unless `images` gives an explicit image cell of j (nx, ny).
Frame network(const Box& box, const std::vector<Vec2>& pos,
              const std::vector<std::pair<int, int>>& bonds,
              const std::vector<Eigen::Vector2i>& images = {}) {
    Frame f;
    const int n = static_cast<int>(pos.size());
    f.config.box = box;
    f.config.positions.resize(2, n);
    for (int i = 0; i < n; ++i) f.config.positions.col(i) = pos[i];
    f.config.images = Images::Zero(2, n);
    f.config.diameters = VecX::Ones(n);
    f.config.species = Eigen::VectorXi::Zero(n);
    for (size_t k = 0; k < bonds.size(); ++k) {
        auto [i, j] = bonds[k];
        Contact c;
        c.i = std::min(i, j);
        c.j = std::max(i, j);
        const Vec2 d = f.config.positions.col(c.j) - f.config.positions.col(c.i);
        if (images.empty()) {
            c.rij = box.minimum_image(d);
        } else {
            const Eigen::Vector2i g = i < j ? images[k] : Eigen::Vector2i(-images[k]);
            c.rij = d + box.image_offset(g.x(), g.y());
        }
        c.force = 1.0;
        c.overlap = 0.01;
        f.contacts.push_back(c);
    }
    return f;
}

const RigidityParams kAll{.min_force = 0.0, .min_contacts = 0};  // no rattler removal

// A strip of 2m disks in two rows along x (triangles), in a box of width m: bonds along each
// row, and the zig-zag between rows. With `wrap`, the rows close around the box.
Frame strip(int m, bool wrap, double strain = 0.0) {
    const Box box(m, 10.0, strain);
    std::vector<Vec2> pos;
    for (int i = 0; i < m; ++i) pos.emplace_back(i + 0.25, 4.0);         // bottom: i
    for (int i = 0; i < m; ++i) pos.emplace_back(i + 0.75, 4.0 + 0.87);  // top: m + i
    std::vector<std::pair<int, int>> b;
    for (int i = 0; i < m; ++i) {
        const int nxt = (i + 1) % m;
        if (wrap || i + 1 < m) {
            b.push_back({i, nxt});
            b.push_back({m + i, m + nxt});
            b.push_back({m + i, nxt});
        }
        b.push_back({i, m + i});
    }
    return network(box, pos, b);
}

// The number of independent rows of the periodic rigidity matrix (rows: bonds, -n at i and +n
// at j; columns: 2 per non-rattler), from its singular values.
int numerical_rank(const Frame& f, const std::vector<bool>& rattler) {
    const int n = f.config.size();
    std::vector<int> col(n, -1);
    int nc = 0;
    for (int i = 0; i < n; ++i)
        if (!rattler[i]) col[i] = nc++;
    std::vector<const Contact*> rows;
    for (const Contact& c : f.contacts)
        if (!rattler[c.i] && !rattler[c.j]) rows.push_back(&c);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<int>(rows.size()), 2 * nc);
    for (size_t r = 0; r < rows.size(); ++r) {
        const Vec2 u = rows[r]->rij.normalized();
        m.block<1, 2>(int(r), 2 * col[rows[r]->i]) = -u.transpose();
        m.block<1, 2>(int(r), 2 * col[rows[r]->j]) = u.transpose();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    const auto& s = svd.singularValues();
    int rank = 0;
    for (int k = 0; k < s.size(); ++k) rank += s(k) > 1e-9 * s(0);
    return rank;
}

Frame jammed(int n, double phi, std::uint64_t seed) {
    Configuration c = random_packing({.n = n, .phi = phi, .seed = seed});
    EnergyModel model;
    FireParams fp;
    const MinimizeResult r = minimize_fire(c, model, {.fire = fp});
    EXPECT_TRUE(r.converged()) << to_string(r.reason);
    return *make_frame(c, model, "test", 0, 0);
}

}  // namespace

TEST(Rigidity, TriangleIsOneRigidClusterThatCanRotate) {
    const Frame f = network(Box(20, 20), {{5, 5}, {6, 5}, {5.5, 5.87}}, {{0, 1}, {1, 2}, {0, 2}});
    const RigidityResult r = rigid_clusters(f, kAll);
    EXPECT_EQ(r.n_network, 3);
    EXPECT_EQ(r.independent_bonds, 3);
    EXPECT_EQ(r.redundant_bonds, 0);
    EXPECT_EQ(r.n_clusters, 1);
    EXPECT_EQ(r.largest_cluster, 3);
    EXPECT_DOUBLE_EQ(r.largest_cluster_fraction, 1.0);
    EXPECT_FALSE(r.percolates);
    // 6 dof - 3 bonds - 2 translations: the rotation of the triangle in the fixed box.
    EXPECT_EQ(r.floppy_modes, 1);
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_EQ(r.clusters[0].n_bonds, 3);
    for (int c : r.bond_cluster) EXPECT_EQ(c, 0);
}

TEST(Rigidity, SquareIsFloppyUntilADiagonalBracesIt) {
    const std::vector<Vec2> sq = {{5, 5}, {6, 5}, {6, 6}, {5, 6}};
    const std::vector<std::pair<int, int>> ring = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    {
        const RigidityResult r = rigid_clusters(network(Box(20, 20), sq, ring), kAll);
        EXPECT_EQ(r.independent_bonds, 4);
        EXPECT_EQ(r.n_clusters, 0);  // four bonds, each its own trivial cluster
        EXPECT_EQ(r.clusters.size(), 4u);
        EXPECT_EQ(r.largest_cluster, 0);
        EXPECT_EQ(r.floppy_modes, 2);  // rotation and the shear of the square
        for (int c : r.cluster_of) EXPECT_EQ(c, -1);
    }
    auto braced = ring;
    braced.push_back({0, 2});
    {
        const RigidityResult r = rigid_clusters(network(Box(20, 20), sq, braced), kAll);
        EXPECT_EQ(r.independent_bonds, 5);
        EXPECT_EQ(r.redundant_bonds, 0);
        EXPECT_EQ(r.n_clusters, 1);
        EXPECT_EQ(r.largest_cluster, 4);
        EXPECT_EQ(r.floppy_modes, 1);
    }
    braced.push_back({1, 3});  // the second diagonal is redundant: one state of self-stress
    {
        const RigidityResult r = rigid_clusters(network(Box(20, 20), sq, braced), kAll);
        EXPECT_EQ(r.independent_bonds, 5);
        EXPECT_EQ(r.redundant_bonds, 1);
        EXPECT_EQ(r.n_clusters, 1);
        ASSERT_FALSE(r.clusters.empty());
        EXPECT_EQ(r.clusters[0].n_bonds, 6);
        EXPECT_EQ(r.floppy_modes, 1);
    }
}

TEST(Rigidity, TwoTrianglesOnAPivotAreTwoClusters) {
    const Frame f = network(Box(20, 20), {{5, 5}, {6, 5}, {5.5, 5.87}, {7, 5}, {6.5, 5.87}},
                            {{0, 1}, {1, 2}, {0, 2}, {1, 3}, {3, 4}, {1, 4}});
    const RigidityResult r = rigid_clusters(f, kAll);
    EXPECT_EQ(r.n_clusters, 2);
    EXPECT_EQ(r.largest_cluster, 3);
    EXPECT_EQ(r.floppy_modes, 10 - 6 - 2);  // two rotations
    ASSERT_GE(r.clusters.size(), 2u);
    for (int k = 0; k < 2; ++k) {
        const auto& p = r.clusters[k].particles;
        EXPECT_TRUE(std::find(p.begin(), p.end(), 1) != p.end()) << "the pivot is in both";
    }
}

TEST(Rigidity, TriangulatedStripPercolatesAcrossThePeriodicBox) {
    for (int m : {3, 6, 11}) {
        const RigidityResult r = rigid_clusters(strip(m, true), kAll);
        EXPECT_EQ(r.n_bonds, 4 * m);
        // Fixed torus: at most 2V - 2 independent bonds for a wrapping set (Ross 2015).
        EXPECT_EQ(r.independent_bonds, 4 * m - 2) << m;
        EXPECT_EQ(r.redundant_bonds, 2) << m;
        EXPECT_EQ(r.floppy_modes, 0) << m;
        EXPECT_EQ(r.n_clusters, 1) << m;
        EXPECT_EQ(r.largest_cluster, 2 * m) << m;
        EXPECT_TRUE(r.percolates) << m;
        ASSERT_FALSE(r.clusters.empty());
        EXPECT_NE(r.clusters[0].wrap_x, 0);
        EXPECT_EQ(r.clusters[0].wrap_y, 0);
    }
}

TEST(Rigidity, OpenStripIsRigidButDoesNotPercolate) {
    const int m = 6;
    const RigidityResult r = rigid_clusters(strip(m, false), kAll);
    EXPECT_EQ(r.n_bonds, 4 * m - 3);  // 2V - 3: minimally rigid (Laman)
    EXPECT_EQ(r.independent_bonds, 4 * m - 3);
    EXPECT_EQ(r.n_clusters, 1);
    EXPECT_EQ(r.largest_cluster, 2 * m);
    EXPECT_FALSE(r.percolates);
    EXPECT_EQ(r.floppy_modes, 1);  // it can rotate in the fixed box
}

TEST(Rigidity, StripCutAcrossStopsPercolating) {
    // Removing the three bonds that cross the cell's edge leaves the open strip: no winding.
    Frame f = strip(6, true);
    ContactList kept;
    for (const Contact& c : f.contacts) {
        const Vec2 direct = f.config.positions.col(c.j) - f.config.positions.col(c.i);
        if ((c.rij - direct).norm() < 1e-9) kept.push_back(c);  // drop the 3 wrapping bonds
    }
    ASSERT_EQ(kept.size(), f.contacts.size() - 3);
    f.contacts = kept;
    const RigidityResult r = rigid_clusters(f, kAll);
    EXPECT_FALSE(r.percolates);
    EXPECT_EQ(r.largest_cluster, 12);
    EXPECT_EQ(r.floppy_modes, 1);
}

TEST(Rigidity, ThreeBondsAroundTheBoxAreNotATriangle) {
    // Three disks on a line joined around the periodic box: as an abstract graph a triangle
    // (rigid for the plain (2,3) game), on the torus a floppy ring: it can slide in y. The
    // periodic count must see it.
    const Frame f = network(Box(3, 20), {{0.5, 5}, {1.5, 5}, {2.5, 5}}, {{0, 1}, {1, 2}, {2, 0}});
    const RigidityResult r = rigid_clusters(f, kAll);
    EXPECT_EQ(r.independent_bonds, 3);
    EXPECT_EQ(r.n_clusters, 0);
    EXPECT_EQ(r.floppy_modes, 1);
    EXPECT_FALSE(r.percolates);
}

TEST(Rigidity, LeesEdwardsStripWrappingInY) {
    // The strip turned to run along y, in a sheared cell: the image one cell up is shifted by
    // gamma L_y, which the gain decoding must undo.
    for (double g : {0.0, 0.37, -1.6, 5.0}) {
        const int m = 6;
        const Box box(10.0, m, g);
        std::vector<Vec2> pos;
        for (int i = 0; i < m; ++i) pos.emplace_back(4.0, i + 0.25);
        for (int i = 0; i < m; ++i) pos.emplace_back(4.87, i + 0.75);
        std::vector<std::pair<int, int>> b;
        std::vector<Eigen::Vector2i> img;
        for (int i = 0; i < m; ++i) {
            const int nxt = (i + 1) % m;
            const int up = i + 1 == m ? 1 : 0;  // the wrapping bonds reach the image above
            // The image above sits at +gamma L_y in x: reach it with n_x that cancels the
            // shift's whole part, so the bond stays short.
            const Vec2 shift = box.image_offset(0, up);
            const int nx = static_cast<int>(std::lround(-shift.x() / box.lx()));
            const Eigen::Vector2i gi(up ? nx : 0, up);
            b.push_back({i, nxt});
            img.push_back(gi);
            b.push_back({m + i, m + nxt});
            img.push_back(gi);
            b.push_back({m + i, nxt});
            img.push_back(gi);
            b.push_back({i, m + i});
            img.push_back({0, 0});
        }
        Frame f = network(box, pos, b, img);
        // The bonds are short whatever the strain (within the shift's fractional part).
        for (const Contact& c : f.contacts) EXPECT_LT(c.rij.norm(), 0.5 * box.lx()) << g;
        const RigidityResult r = rigid_clusters(f, kAll);
        EXPECT_TRUE(r.percolates) << g;
        EXPECT_EQ(r.floppy_modes, 0) << g;
        ASSERT_FALSE(r.clusters.empty());
        EXPECT_NE(r.clusters[0].wrap_y, 0) << g;
    }
}

TEST(Rigidity, JammedPackingIsRigidWithOnlyGlobalModes) {
    // Fixed box, well above jamming: every non-rattler in one spanning rigid cluster, the only
    // zero modes the 2 translations, and the number of independent bonds equals the rank of
    // the rigidity matrix (2 N' - 2).
    for (std::uint64_t seed : {1u, 2u}) {
        const Frame f = jammed(64, 0.87, seed);
        const RigidityResult r = rigid_clusters(f);
        ASSERT_GT(r.n_network, 40);
        EXPECT_EQ(r.n_rattlers, f.obs.n_rattlers);
        EXPECT_EQ(r.n_bonds, f.obs.n_contacts_nr);
        EXPECT_GE(r.n_bonds, 2 * r.n_network - 1);  // Goodrich, Liu & Nagel 2012
        EXPECT_EQ(r.independent_bonds, 2 * r.n_network - 2);
        EXPECT_EQ(r.independent_bonds, numerical_rank(f, r.rattler));
        EXPECT_EQ(r.floppy_modes, 0);
        EXPECT_EQ(r.redundant_bonds, r.n_bonds - (2 * r.n_network - 2));
        EXPECT_EQ(r.n_clusters, 1);
        EXPECT_EQ(r.largest_cluster, r.n_network);
        EXPECT_TRUE(r.percolates);
        for (int i = 0; i < r.n; ++i) EXPECT_EQ(r.cluster_of[i] == 0, !r.rattler[i]);
    }
}

TEST(Rigidity, DilutedPackingCountMatchesRigidityMatrixRank) {
    // Removing contacts at random from a jammed packing: floppy modes appear and the rigid
    // cluster breaks up. The pebble count must equal the numerical rank at every step, and
    // every cluster must be rigid on its own (one cluster when its bonds are played alone),
    // and two clusters share at most one disk.
    const Frame full = jammed(64, 0.86, 3);
    std::mt19937 rng(5);
    Frame f = full;
    int last_floppy = -1;
    while (f.contacts.size() > 40) {
        const RigidityResult r = rigid_clusters(f, kAll);
        std::vector<bool> none(f.config.size(), false);
        // kAll keeps every disk, including those without bonds (2 free dof each).
        EXPECT_EQ(r.independent_bonds, numerical_rank(f, none)) << f.contacts.size();
        EXPECT_GE(r.floppy_modes, last_floppy);
        last_floppy = r.floppy_modes;
        for (size_t k = 0; k < r.clusters.size(); ++k) {
            const RigidCluster& c = r.clusters[k];
            if (c.particles.size() < 3) continue;
            Frame sub = f;
            sub.contacts.clear();
            for (size_t b = 0; b < f.contacts.size(); ++b)
                if (r.bond_cluster[b] == int(k)) sub.contacts.push_back(f.contacts[b]);
            const RigidityResult rs = rigid_clusters(sub, kAll);
            ASSERT_FALSE(rs.clusters.empty());
            EXPECT_EQ(rs.clusters[0].particles, c.particles) << "cluster " << k;
            EXPECT_EQ(rs.clusters[0].percolates, c.percolates);
            // Maximal: with any bonded outside disk and all bonds among them, not rigid.
            std::vector<int> outside;
            for (const Contact& b : f.contacts) {
                const bool in_i = std::binary_search(c.particles.begin(), c.particles.end(), b.i);
                const bool in_j = std::binary_search(c.particles.begin(), c.particles.end(), b.j);
                if (in_i != in_j) outside.push_back(in_i ? b.j : b.i);
            }
            std::sort(outside.begin(), outside.end());
            outside.erase(std::unique(outside.begin(), outside.end()), outside.end());
            for (int w : outside) {
                std::vector<int> grown = c.particles;
                grown.insert(std::upper_bound(grown.begin(), grown.end(), w), w);
                Frame g = f;
                g.contacts.clear();
                for (const Contact& b : f.contacts)
                    if (std::binary_search(grown.begin(), grown.end(), b.i) &&
                        std::binary_search(grown.begin(), grown.end(), b.j))
                        g.contacts.push_back(b);
                const RigidityResult rg = rigid_clusters(g, kAll);
                ASSERT_FALSE(rg.clusters.empty());
                EXPECT_NE(rg.clusters[0].particles, grown)
                    << "cluster " << k << " plus disk " << w << " is rigid: not maximal";
            }
            for (size_t l = k + 1; l < r.clusters.size(); ++l) {
                int shared = 0;
                for (int i : r.clusters[l].particles)
                    shared += std::binary_search(c.particles.begin(), c.particles.end(), i);
                EXPECT_LE(shared, 1) << k << " " << l;
            }
        }
        for (int b : r.bond_cluster) EXPECT_GE(b, 0);
        // Drop 5 random contacts.
        for (int k = 0; k < 5; ++k) {
            std::uniform_int_distribution<size_t> pick(0, f.contacts.size() - 1);
            f.contacts.erase(f.contacts.begin() + static_cast<long>(pick(rng)));
        }
    }
    EXPECT_GT(last_floppy, 10);
}

TEST(Rigidity, MinForceAndParamsProblems) {
    Frame f = network(Box(20, 20), {{5, 5}, {6, 5}, {5.5, 5.87}}, {{0, 1}, {1, 2}, {0, 2}});
    f.contacts[0].force = 1e-13;
    RigidityParams p = kAll;
    p.min_force = 1e-10;
    const RigidityResult r = rigid_clusters(f, p);
    EXPECT_EQ(r.n_bonds, 2);
    EXPECT_EQ(r.n_clusters, 0);
    EXPECT_FALSE((RigidityParams{.min_force = -1}).problems().empty());
    EXPECT_THROW(rigid_clusters(f, RigidityParams{.min_force = -1}), InputError);
}
