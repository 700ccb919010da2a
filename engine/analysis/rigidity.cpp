#include "engine/analysis/rigidity.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"
#include "engine/observables.hpp"

namespace jam {

std::vector<std::string> RigidityParams::problems() const {
    std::vector<std::string> out;
    if (!(min_force >= 0))
        out.push_back("min_force must be >= 0 (got " + std::to_string(min_force) + ")");
    if (min_contacts < 0) out.push_back("min_contacts must be >= 0");
    return out;
}

namespace {

// Image cell of a contact: r_ij = r_j - r_i + box.image_offset(g.x, g.y). The difference
// between r_ij and r_j - r_i is a lattice vector whatever the positions' wrapping; decoded with
// the Box's own offsets (y first: the Lees-Edwards shift depends on n_y).
Eigen::Vector2i contact_gain(const Box& box, const Vec2& ri, const Vec2& rj, const Vec2& rij) {
    const Vec2 d = rij - (rj - ri);
    const int ny = static_cast<int>(std::lround(d.y() / box.ly()));
    const int nx = static_cast<int>(std::lround((d.x() - box.image_offset(0, ny).x()) / box.lx()));
    return {nx, ny};
}

// The pebble game of Jacobs & Hendrickson (1997) with every vertex holding k = 2 pebbles, an
// edge accepted when l + 1 = 3 pebbles can be gathered on its ends ((2,2) game) and, when a
// fourth cannot, only if the failed search's reach set with the edge wraps the box (Ross
// matroid; see rigidity.hpp). Accepted edges are oriented away from the vertex whose pebble
// covers them; a search for a free pebble follows that orientation and reverses the path.
class PebbleGame {
  public:
    struct Edge {
        int a, b;              // endpoints
        Eigen::Vector2i gain;  // image cell of b seen from a
        int tail;              // the vertex whose pebble covers the edge
    };

    explicit PebbleGame(int n)
        : pebbles_(n, 2),
          out_(n),
          adj_(n),
          seen_(n, 0),
          parent_(n, -1),
          potential_(n),
          block_(n, -1),
          block_pot_(n),
          tight_(n, -1) {}

    // Plays one bond; true if it is independent (accepted).
    bool add(int a, int b, const Eigen::Vector2i& gain) {
        // Both ends in a set already found tight: (2,2)-tight (|E| = 2|V| - 2), or balanced
        // and (2,3)-tight (|E| = 2|V| - 3, image cells known). Edges are only ever added, so
        // such a set stays tight; any bond inside a (2,2)-tight set, and any bond that keeps a
        // balanced tight set balanced, is redundant. Two (2,2)-tight sets that share a vertex
        // make a (2,2)-tight union (|E(A u B)| >= |E(A)| + |E(B)| - |E(A n B)| and sparsity),
        // so they are kept merged (union-find). This saves the O(N) failed searches that would
        // find the set again, for most redundant bonds of a rigid packing.
        if (tight_[a] >= 0 && tight_[b] >= 0 && root(a) == root(b)) return false;
        if (block_[a] >= 0 && block_[a] == block_[b] && block_pot_[b] - block_pot_[a] == gain)
            return false;
        if (!gather(a, b, 3)) {  // (2,2)-dependent: redundant
            reach(a, b);         // the tight set that refused the third pebble
            merge_tight(visited_);
            return false;
        }
        bool tightens = false;
        if (!gather(a, b, 4)) {
            reach(a, b);
            const std::vector<int> set = visited_;
            const Edge e{a, b, gain, -1};
            if (balanced(set, &e, nullptr)) {  // (2,3)-dependent
                new_block(set);                // balanced() left the image cells in potential_
                return false;
            }
            tightens = true;  // the reach set, (2,3)-tight, with this bond is (2,2)-tight
            scratch_ = set;
        }
        const int tail = pebbles_[a] > 0 ? a : b;
        --pebbles_[tail];
        const int id = static_cast<int>(edges_.size());
        edges_.push_back({a, b, gain, tail});
        out_[tail].push(id);
        adj_[a].push_back(id);
        if (b != a) adj_[b].push_back(id);
        if (tightens) merge_tight(scratch_);
        return true;
    }

    // Both in one (2,2)-tight set found by the game: |E| = 2|V| - 2 independent bonds, so
    // mutually rigid on the torus (only the translations are left).
    bool same_tight(int x, int y) { return tight_[x] >= 0 && tight_[y] >= 0 && root(x) == root(y); }

    int free_pebbles() const {
        int s = 0;
        for (int p : pebbles_) s += p;
        return s;
    }
    const std::vector<Edge>& edges() const { return edges_; }
    const std::vector<int>& incident(int v) const { return adj_[v]; }
    int pebbles(int v) const { return pebbles_[v]; }

    // Gathers pebbles on {a, b} until they hold `target` (at most 4) or no more can come.
    bool gather(int a, int b, int target) {
        while (pebbles_[a] + pebbles_[b] < target) {
            bool got = pebbles_[a] < 2 && find_pebble(a, a, b);
            if (!got) got = pebbles_[b] < 2 && find_pebble(b, a, b);
            if (!got) return false;
        }
        return true;
    }

    // Brings one free pebble to `start` from a vertex other than the pinned ones (start is one
    // of them or has none to give), along out-edges, reversing the path. On failure the
    // vertices searched are in visited() and carry the current stamp.
    bool find_pebble(int start, int pin1, int pin2) {
        new_stamp();
        visited_.clear();
        stack_.clear();
        seen_[start] = stamp_;
        parent_[start] = -1;
        stack_.push_back(start);
        visited_.push_back(start);
        while (!stack_.empty()) {
            const int v = stack_.back();
            stack_.pop_back();
            for (int e : out_[v]) {
                const int x = edges_[e].a == v ? edges_[e].b : edges_[e].a;
                if (seen_[x] == stamp_) continue;
                seen_[x] = stamp_;
                parent_[x] = e;
                visited_.push_back(x);
                if (x != pin1 && x != pin2 && x != start && pebbles_[x] > 0) {
                    move_pebble(start, x);
                    return true;
                }
                stack_.push_back(x);
            }
        }
        return false;
    }
    const std::vector<int>& visited() const { return visited_; }
    unsigned stamp() const { return stamp_; }
    bool seen(int v) const { return seen_[v] == stamp_; }

    // Marks (current stamp) and lists every vertex reachable from a or b along out-edges.
    void reach(int a, int b) {
        new_stamp();
        visited_.clear();
        stack_.clear();
        for (int s : {a, b}) {
            if (seen_[s] == stamp_) continue;
            seen_[s] = stamp_;
            visited_.push_back(s);
            stack_.push_back(s);
        }
        while (!stack_.empty()) {
            const int v = stack_.back();
            stack_.pop_back();
            for (int e : out_[v]) {
                const int x = edges_[e].a == v ? edges_[e].b : edges_[e].a;
                if (seen_[x] == stamp_) continue;
                seen_[x] = stamp_;
                visited_.push_back(x);
                stack_.push_back(x);
            }
        }
    }

    // Is the edge set induced on `verts` (plus `extra`, if given, between two of them)
    // balanced: does every cycle have zero net winding? Image cells ("potentials") are spread
    // over each connected part; an edge that disagrees closes a cycle with winding
    // *winding != 0 (then false).
    bool balanced(const std::vector<int>& verts, const Edge* extra, Eigen::Vector2i* winding) {
        const unsigned mark = ++stamp_;
        for (int v : verts) seen_[v] = mark;
        const unsigned done = ++stamp_;  // second stamp: potential assigned
        std::vector<int>& queue = stack_;
        auto relax = [&](int v, int x, const Eigen::Vector2i& g) {  // g: cell of x seen from v
            const Eigen::Vector2i want = potential_[v] + g;
            if (seen_[x] == done) {
                if (want == potential_[x]) return true;
                if (winding) *winding = want - potential_[x];
                return false;
            }
            if (seen_[x] != mark) return true;  // outside the set
            potential_[x] = want;
            seen_[x] = done;
            queue.push_back(x);
            return true;
        };
        for (int root : verts) {
            if (seen_[root] == done) continue;
            queue.clear();
            potential_[root] = Eigen::Vector2i::Zero();
            seen_[root] = done;
            queue.push_back(root);
            for (size_t q = 0; q < queue.size(); ++q) {
                const int v = queue[q];
                for (int e : adj_[v]) {
                    const Edge& ed = edges_[e];
                    if (ed.a == ed.b) {  // a bond to its own image: a cycle by itself
                        if (ed.gain != Eigen::Vector2i::Zero()) {
                            if (winding) *winding = ed.gain;
                            return false;
                        }
                        continue;
                    }
                    const bool forward = ed.a == v;
                    if (!relax(v, forward ? ed.b : ed.a,
                               forward ? ed.gain : Eigen::Vector2i(-ed.gain)))
                        return false;
                }
                if (extra && (extra->a == v || extra->b == v)) {
                    if (extra->a == extra->b) {
                        if (extra->gain != Eigen::Vector2i::Zero()) {
                            if (winding) *winding = extra->gain;
                            return false;
                        }
                        continue;
                    }
                    const bool forward = extra->a == v;
                    if (!relax(v, forward ? extra->b : extra->a,
                               forward ? extra->gain : Eigen::Vector2i(-extra->gain)))
                        return false;
                }
            }
        }
        return true;
    }

  private:
    void new_stamp() { ++stamp_; }
    void new_block(const std::vector<int>& set) {
        ++blocks_;
        for (int v : set) {
            block_[v] = blocks_;
            block_pot_[v] = potential_[v];
        }
    }
    int root(int v) {
        while (tight_[v] != v) v = tight_[v] = tight_[tight_[v]];  // path halving
        return v;
    }
    void merge_tight(const std::vector<int>& set) {
        if (set.empty()) return;
        const int r0 = tight_[set[0]] >= 0 ? root(set[0]) : (tight_[set[0]] = set[0]);
        for (int v : set) {
            const int rv = tight_[v] >= 0 ? root(v) : (tight_[v] = v);
            if (rv != r0) tight_[rv] = r0;
        }
    }
    // Path start <- ... <- x by parent edges: x gives its pebble, every edge on the path turns.
    void move_pebble(int start, int x) {
        --pebbles_[x];
        while (x != start) {
            const int e = parent_[x];
            Edge& ed = edges_[e];
            const int from = ed.tail;  // == the vertex before x on the path
            out_[from].erase(e);
            ed.tail = x;
            out_[x].push(e);
            x = from;
        }
        ++pebbles_[start];
    }

    // Out-edges of a vertex: each is covered by one of its 2 pebbles, so there are at most 2.
    struct Out {
        int e[2] = {-1, -1};
        int n = 0;
        const int* begin() const { return e; }
        const int* end() const { return e + n; }
        void push(int id) {
            JAM_ASSERT(n < 2, "a vertex covers at most 2 edges (pebble count broken)");
            e[n++] = id;
        }
        void erase(int id) {
            if (e[0] == id) e[0] = e[1];
            --n;
        }
    };
    std::vector<int> pebbles_;
    std::vector<Out> out_;
    std::vector<std::vector<int>> adj_;
    std::vector<Edge> edges_;
    std::vector<unsigned> seen_;
    unsigned stamp_ = 0;
    std::vector<int> parent_, visited_, stack_;
    std::vector<Eigen::Vector2i> potential_;
    // The last balanced (2,3)-tight set found to hold each vertex (-1: none) and the vertex's
    // image cell in it; the union-find forest of the (2,2)-tight sets (-1: in none).
    std::vector<int> block_;
    std::vector<Eigen::Vector2i> block_pot_;
    int blocks_ = 0;
    std::vector<int> tight_;
    std::vector<int> scratch_;
};

}  // namespace

RigidityResult rigid_clusters(const Frame& frame, const RigidityParams& p) {
    return rigid_clusters(frame.config, frame.contacts, p);
}

RigidityResult rigid_clusters(const Configuration& config, const ContactList& all_contacts,
                              const RigidityParams& p) {
    throw_if_problems(p.problems(), "rigidity");
    const int n = config.size();
    RigidityResult r;
    r.n = n;
    r.bond_cluster.assign(all_contacts.size(), -1);
    r.cluster_of.assign(n, -1);

    // The network: contacts above min_force, rattlers removed iteratively.
    ContactList kept;
    std::vector<int> kept_index;  // into all_contacts
    for (size_t k = 0; k < all_contacts.size(); ++k) {
        const Contact& c = all_contacts[k];
        JAM_ASSERT(c.i >= 0 && c.j >= 0 && c.i < n && c.j < n && c.i != c.j,
                   "contact " << k << " names particle " << c.i << "-" << c.j << " of " << n);
        if (c.force > p.min_force) {
            kept.push_back(c);
            kept_index.push_back(static_cast<int>(k));
        }
    }
    r.rattler = find_rattlers(n, kept, p.min_contacts);
    std::vector<int> vid(n, -1), particle;  // network vertex of each particle and back
    for (int i = 0; i < n; ++i)
        if (!r.rattler[i]) {
            vid[i] = static_cast<int>(particle.size());
            particle.push_back(i);
        } else {
            ++r.n_rattlers;
        }
    r.n_network = static_cast<int>(particle.size());

    PebbleGame game(r.n_network);
    std::vector<int> edge_contact;       // accepted edge -> index into all_contacts
    std::vector<int> redundant_contact;  // rejected bonds
    for (size_t k = 0; k < kept.size(); ++k) {
        const Contact& c = kept[k];
        if (r.rattler[c.i] || r.rattler[c.j]) continue;
        ++r.n_bonds;
        const Eigen::Vector2i g =
            contact_gain(config.box, config.positions.col(c.i), config.positions.col(c.j), c.rij);
        if (game.add(vid[c.i], vid[c.j], g))
            edge_contact.push_back(kept_index[k]);
        else
            redundant_contact.push_back(kept_index[k]);
    }
    r.independent_bonds = static_cast<int>(edge_contact.size());
    r.redundant_bonds = r.n_bonds - r.independent_bonds;
    r.free_dof = 2 * r.n_network - r.independent_bonds;
    JAM_ASSERT(r.free_dof == game.free_pebbles(), "pebble count out of step with accepted bonds");
    r.floppy_modes = r.n_network > 0 ? r.free_dof - 2 : 0;

    // Cluster decomposition (Jacobs & Hendrickson 1997, Sec. 4): for a bond (a, b) not yet in a
    // cluster, pin as many pebbles on a and b as can be gathered (3 for a cluster that can
    // rotate, 2 for one that wraps) and grow the cluster from its neighbours: w belongs to it
    // when no free pebble can be brought to w, and then every vertex of that failed search does
    // too. With 3 pinned pebbles the searched set must also be balanced (else it has a motion
    // left: see rigidity.hpp).
    const auto& edges = game.edges();
    const int m = static_cast<int>(edges.size());
    std::vector<int> edge_cluster(m, -1);
    std::vector<std::vector<int>> members;  // per cluster: network vertices
    std::vector<unsigned> in_cluster(r.n_network, 0), tested(r.n_network, 0);
    unsigned cstamp = 0;
    for (int e0 = 0; e0 < m; ++e0) {
        if (edge_cluster[e0] >= 0) continue;
        const int a = edges[e0].a, b = edges[e0].b;
        game.gather(a, b, 3);
        const int pinned = game.pebbles(a) + game.pebbles(b);
        ++cstamp;
        const int id = static_cast<int>(members.size());
        std::vector<int> mem = {a};
        in_cluster[a] = cstamp;
        if (b != a) {
            mem.push_back(b);
            in_cluster[b] = cstamp;
        }
        for (size_t q = 0; q < mem.size(); ++q) {
            for (int e : game.incident(mem[q])) {
                const int w = edges[e].a == mem[q] ? edges[e].b : edges[e].a;
                if (in_cluster[w] == cstamp || tested[w] == cstamp) continue;
                tested[w] = cstamp;
                if (game.same_tight(w, a) && game.same_tight(w, b)) {  // rigid, no search
                    in_cluster[w] = cstamp;
                    mem.push_back(w);
                    continue;
                }
                if (game.pebbles(w) > 0 || game.find_pebble(w, a, b)) continue;  // floppy
                std::vector<int> found = game.visited();
                if (pinned >= 3) {
                    found.push_back(a);
                    if (b != a) found.push_back(b);
                    std::sort(found.begin(), found.end());
                    found.erase(std::unique(found.begin(), found.end()), found.end());
                    if (!game.balanced(found, nullptr, nullptr)) continue;
                }
                for (int v : found)
                    if (in_cluster[v] != cstamp) {
                        in_cluster[v] = cstamp;
                        mem.push_back(v);
                    }
            }
        }
        // Bonds of the cluster: accepted edges with both ends in it.
        for (int v : mem)
            for (int e : game.incident(v)) {
                const int x = edges[e].a == v ? edges[e].b : edges[e].a;
                if (in_cluster[x] == cstamp && edge_cluster[e] < 0) edge_cluster[e] = id;
            }
        JAM_ASSERT(edge_cluster[e0] == id, "rigid cluster lost its seed bond");
        members.push_back(std::move(mem));
    }

    // Clusters in particle indices, with their winding, largest first.
    struct Built {
        RigidCluster c;
        int id;
    };
    std::vector<Built> built;
    built.reserve(members.size());
    for (size_t id = 0; id < members.size(); ++id) {
        Built b;
        b.id = static_cast<int>(id);
        Eigen::Vector2i w = Eigen::Vector2i::Zero();
        b.c.percolates = !game.balanced(members[id], nullptr, &w);
        b.c.wrap_x = w.x();
        b.c.wrap_y = w.y();
        for (int v : members[id]) b.c.particles.push_back(particle[v]);
        std::sort(b.c.particles.begin(), b.c.particles.end());
        built.push_back(std::move(b));
    }
    std::stable_sort(built.begin(), built.end(), [](const Built& x, const Built& y) {
        return x.c.particles.size() > y.c.particles.size();
    });
    std::vector<int> rank_of(built.size());
    for (size_t k = 0; k < built.size(); ++k) rank_of[built[k].id] = static_cast<int>(k);
    for (int e = 0; e < m; ++e) {
        const int c = rank_of[edge_cluster[e]];
        r.bond_cluster[edge_contact[e]] = c;
        ++built[c].c.n_bonds;
    }
    // Each particle: the largest cluster it is in (clusters come largest first).
    std::vector<std::vector<int>> clusters_of(n);
    for (size_t k = 0; k < built.size(); ++k)
        for (int i : built[k].c.particles) clusters_of[i].push_back(static_cast<int>(k));
    // A redundant bond's ends are mutually rigid: it lies in the one cluster holding both.
    for (int k : redundant_contact) {
        const Contact& c = all_contacts[k];
        const auto& ci = clusters_of[c.i];
        const auto& cj = clusters_of[c.j];
        int hit = -1;
        for (int x : ci)
            if (std::find(cj.begin(), cj.end(), x) != cj.end()) {
                hit = x;
                break;
            }
        JAM_ASSERT(hit >= 0, "redundant bond " << c.i << "-" << c.j << " outside every cluster");
        r.bond_cluster[k] = hit;
        ++built[hit].c.n_bonds;
    }
    for (size_t k = 0; k < built.size(); ++k) {
        const RigidCluster& c = built[k].c;
        if (c.particles.size() < 3) continue;
        ++r.n_clusters;
        r.percolates = r.percolates || c.percolates;
        for (int i : c.particles)
            if (r.cluster_of[i] < 0) r.cluster_of[i] = static_cast<int>(k);
    }
    if (!built.empty() && built[0].c.particles.size() >= 3)
        r.largest_cluster = static_cast<int>(built[0].c.particles.size());
    r.largest_cluster_fraction = n > 0 ? double(r.largest_cluster) / n : 0.0;
    r.clusters.reserve(built.size());
    for (Built& b : built) r.clusters.push_back(std::move(b.c));
    return r;
}

}  // namespace jam
