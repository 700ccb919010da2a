// Verlet pair list with a skin, built with a Lees-Edwards-aware cell list (brute force for boxes
// with fewer than 3 cells across). Each pair stores its periodic image offset (n_x, n_y) so the
// force loop needs no rounding: r_jk = r_k - r_j + box.image_offset(n_x, n_y). Positions are not
// re-wrapped between builds, which keeps the offsets valid while particles move continuously.
//
// Validity under affine deformation: with A the affine map from the box at build time to the box
// now (isotropic scale s, shear dgamma) and d_j = r_j - A r_j(build) the non-affine part of the
// motion, a pair's separation changed by at most 2 max|d| + ||A - 1|| r_c, so the list stays
// complete while that is below the skin. The strain branch of the box (see Box) must also be
// unchanged.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/thread_pool.hpp"

namespace jam {

struct NeighborPair {
    int i, j;
    std::int16_t nx, ny;  // image cell of j: r_ij = r_j - r_i + box.image_offset(nx, ny)
    std::uint8_t image;   // (nx + 2) * 3 + (ny + 1): index into image_offsets()
    double s;             // contact distance (s_i + s_j) / 2
    double inv_s;         // 1 / s
};

// Pairs (i < j) whose minimum-image distance is below rel_tol * s_ij: disks at (nearly) the
// same position, where the pair force has no direction (a copied line in an input file). At
// most `limit` pairs. Uses a cell list: O(N).
std::vector<std::pair<int, int>> coincident_pairs(const Configuration& c, double rel_tol = 1e-10,
                                                  size_t limit = 10);

class NeighborList {
  public:
    explicit NeighborList(double skin = 0.2) : skin_(skin) {}

    double skin() const { return skin_; }
    void set_skin(double skin) {
        skin_ = skin;
        invalidate();
    }
    void invalidate() { built_ = false; }
    // Threads for the build's pair search and the rebuild test's scan (EnergyModel::set_threads
    // sets them); the list is the same, entry for entry, on any number.
    void set_threads(int threads, int min_particles) {
        threads_ = threads;
        thread_min_ = min_particles;
    }
    bool threaded(int n) const { return threads_ > 1 && n >= thread_min_; }
    // Becomes a copy of `saved` (a list kept from earlier), its build counter going on.
    void restore(const NeighborList& saved) {
        const long b = builds_;
        const bool tracking = track_.on;
        const int threads = threads_, thread_min = thread_min_;
        *this = saved;
        builds_ = b;
        threads_ = threads;
        thread_min_ = thread_min;
        track_ = {tracking};
    }

    // Rebuilds if needed (wrapping c's positions first, which updates its images). Returns true
    // if it rebuilt.
    bool update(Configuration& c);
    bool needs_rebuild(const Configuration& c) const;

    // Move tracking, for a minimiser that moves one configuration step by step (FIRE): while it
    // is on, the caller reports after each step an upper bound on how far any particle moved
    // (moved(d); d < 0: not known), and needs_rebuild skips its O(N) scan while the sum of the
    // bounds since the last scan cannot have closed the skin (the triangle inequality, with a
    // round-off margin). The decision is then the scan's own, so nothing changes by a bit. Any
    // change of the box, of the configuration's storage or of the list forces a scan.
    class MoveTracking {
      public:
        explicit MoveTracking(NeighborList& l) : l_(l) { l_.track_ = {true}; }
        ~MoveTracking() { l_.track_ = {}; }
        MoveTracking(const MoveTracking&) = delete;
        MoveTracking& operator=(const MoveTracking&) = delete;

      private:
        NeighborList& l_;
    };
    void moved(double max_step) {
        if (max_step >= 0) {
            track_.moved += max_step;
            ++track_.steps;
        } else {
            track_.scanned = false;
        }
    }
    // Unconditional rebuild from c (c is wrapped first).
    void build(Configuration& c);

    // Pairs grouped by i in the list's visiting order, j increasing within a group: the pairs
    // of particle order()[t] are pairs()[starts()[t] .. starts()[t+1]). The visiting order is
    // by index (so pairs are ordered by (i, j)) below kSpatialOrderMin particles, and cell by
    // cell above, so that consecutive particles share neighbours in cache (the particles'
    // own order is never changed; only which bits of a large system's sums come first).
    static constexpr int kSpatialOrderMin = 8192;
    std::span<const NeighborPair> pairs() const { return pairs_; }
    const std::vector<int>& starts() const { return starts_; }
    const std::vector<int>& order() const { return order_; }
    bool spatially_ordered() const { return spatial_; }
    int most_pairs() const { return most_pairs_; }  // the most pairs of one particle

    // The list seen from j: for particle k, pair[start[k] .. start[k + 1]) are the indices of
    // the pairs (i, k), ascending, and the first before[k] of them come before k's own pairs
    // (those of visiting position t with order()[t] = k). A sum over them in that order, with
    // k's own pairs inserted after before[k], adds up the force on k in exactly the order of
    // the serial pair loop, which scatters to j as it goes (energy_model.cpp). Built on first
    // use after a build, so a list that is never used so costs nothing.
    struct Transpose {
        std::vector<int> start, pair, before;
    };
    const Transpose& transpose() const;
    long builds() const { return builds_; }
    long scans() const { return scans_; }  // full displacement scans of needs_rebuild

    // The O(N^2) reference search for the same pairs (for tests): all pairs with minimum-image
    // distance below s + skin. Does not touch the list.
    static std::vector<NeighborPair> brute_force(const Configuration& c, double skin);

    // The 15 image offsets a pair can have (n_x in -2..2, n_y in -1..1), indexed by
    // NeighborPair::image, for the box as it is now.
    static constexpr int kImages = 15;
    static void image_offsets(const Box& box, double (&ox)[kImages], double (&oy)[kImages]);
    static std::uint8_t image_code(int nx, int ny) {
        return static_cast<std::uint8_t>((nx + 2) * 3 + (ny + 1));
    }

  private:
    void build_cells(const Configuration& c);
    void add_if_close(const Configuration& c, int i, int j, double rc_extra);

    double skin_;
    bool built_ = false;
    long builds_ = 0;
    // An allocator whose resize leaves new pairs uninitialised: the build writes the list in
    // place, candidates included, and trims it (no zeroing pass, no copy).
    template <class T>
    struct Uninitialised : std::allocator<T> {
        template <class U>
        struct rebind {
            using other = Uninitialised<U>;
        };
        Uninitialised() = default;
        template <class U>
        Uninitialised(const Uninitialised<U>&) noexcept {}
        template <class U>
        void construct(U* p) noexcept {
            ::new (static_cast<void*>(p)) U;
        }
        template <class U, class... A>
        void construct(U* p, A&&... a) {
            ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
        }
    };
    using PairVector = std::vector<NeighborPair, Uninitialised<NeighborPair>>;
    PairVector pairs_;
    std::vector<int> starts_;
    std::vector<int> order_;
    bool spatial_ = false;
    int most_pairs_ = 0;
    mutable Transpose transpose_;
    mutable bool transposed_ = false;
    // Reference state at build time.
    Positions ref_positions_;
    Box ref_box_;
    int ref_n_ = -1;
    double max_s_ = 0;
    // Move tracking (see MoveTracking): the last scan's largest non-affine displacement and the
    // box and storage it was taken for, and the displacement bounds reported since.
    struct Tracking {
        bool on = false;
        bool scanned = false;
        const double* data = nullptr;
        double lx = 0, ly = 0, strain = 0;
        double scanned_max = 0, moved = 0;
        long steps = 0;
        // After a scan (or a build) of c found `largest`: the bounds start again from it.
        void scanned_at(const Configuration& c, double largest) {
            *this = {true,       true,       c.positions.data(),
                     c.box.lx(), c.box.ly(), c.box.strain(),
                     largest,    0.0,        0};
        }
    };
    mutable Tracking track_;
    mutable long scans_ = 0;
    // Cell list scratch: particles binned by cell.
    struct Binned {
        double x, y, diameter;
        int index;
    };
    std::vector<int> cell_of_, cell_start_, cell_fill_;
    std::vector<Binned> bin_;
    std::vector<int> cand_;  // one particle's kept candidates during a build
    // A threaded build's blocks of the visiting order (their pairs, how many, where they go,
    // and the candidates of the particle being searched). Work space only: a copied list (a
    // minimiser's saved state) starts without it.
    struct Block {
        PairVector pairs;
        size_t used = 0, offset = 0;
        std::vector<int> cand;
    };
    struct Blocks : std::vector<Block> {
        Blocks() = default;
        Blocks(const Blocks&) : std::vector<Block>() {}
        Blocks& operator=(const Blocks&) { return *this; }
    };
    Blocks blocks_;
    mutable PoolSlot pool_;
    int threads_ = 1;
    int thread_min_ = 1 << 30;
};

}  // namespace jam
