#include "engine/energy_model.hpp"

#include <algorithm>
#include <type_traits>

#include "engine/errors.hpp"

namespace jam {

namespace {

// The harmonic contact (potentials.hpp) over arrays, compiled for AVX-512, AVX2 and baseline
// x86-64 and picked at load time. No FMA contraction (-ffp-contract=off) and IEEE sqrt and
// division make every variant give identical bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(JAM_NO_CLONES)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void evaluate_harmonic(const double* __restrict r2, const double* __restrict inv_s, double eps,
                       double* __restrict en, double* __restrict fr, int m) {
    for (int q = 0; q < m; ++q) {
        const double r = std::sqrt(r2[q]);
        const double d = 1.0 - r * inv_s[q];
        en[q] = 0.5 * eps * d * d;
        fr[q] = -eps * d * inv_s[q] / r;  // U'(r)/r
    }
}

// Energy and U'(r)/r of m contacts from their r^2 and 1/s (the vectorised harmonic kernel, or
// the potential's own evaluation).
template <class Pot>
inline void evaluate_block(const Pot& pot, const double* __restrict r2,
                           const double* __restrict inv_s, double* __restrict en,
                           double* __restrict fr, int m) {
    if constexpr (std::is_same_v<Pot, Harmonic>) {
        evaluate_harmonic(r2, inv_s, pot.eps, en, fr, m);
    } else {
        const Pot local_pot = pot;  // a local copy: the stores below cannot alias its fields
        for (int q = 0; q < m; ++q) {
            const double r = std::sqrt(r2[q]);
            const PairTerm t = local_pot.evaluate_inv(r, inv_s[q]);
            en[q] = t.energy;
            fr[q] = t.dudr / r;  // U'(r)/r
        }
    }
}

}  // namespace

template <class Pot, bool kForces>
ForceResult EnergyModel::pair_loop(const Pot& pot, const Configuration& c, double* f,
                                   ContactList* out) {
    // Three passes, so that the expensive part vectorises: (1) gather the pairs in contact and
    // their separations, (2) evaluate the potential on those arrays (sqrt and division, SIMD),
    // (3) reduce energy and virial and scatter forces in pair order (deterministic sums).
    // The list is sorted by i, so pass (1) leaves each particle's contacts in one segment and
    // pass (3) keeps the force on i in registers over it. The passes run over blocks of whole
    // segments (about kBlock contacts), so the work arrays stay in cache at any N; every sum
    // still runs in pair order, so the bits do not depend on the block size. Raw restrict
    // pointers keep the compiler from reloading the scratch arrays' addresses after every store.
    constexpr int kBlock = 1024;
    const double* __restrict x = c.positions.data();
    double ox[NeighborList::kImages], oy[NeighborList::kImages];
    NeighborList::image_offsets(c.box, ox, oy);
    const std::span<const NeighborPair> pairs = list_.pairs();
    const NeighborPair* __restrict pp = pairs.data();
    const int* __restrict starts = list_.starts().data();
    const int* __restrict order = list_.order().data();  // particle at visiting position t
    const int n = c.size();
    // A block ends after the particle whose pairs take it to kBlock contacts or more: at most
    // kBlock - 1 + (the most pairs of one particle) entries.
    const int most = list_.most_pairs();
    Scratch& b = scratch_;
    b.resize(static_cast<size_t>(std::min<long>(static_cast<long>(pairs.size()), kBlock + most)),
             static_cast<size_t>(n));
    double* __restrict bdx = b.dx.data();
    double* __restrict bdy = b.dy.data();
    double* __restrict br2 = b.r2.data();
    double* __restrict binv = b.inv_s.data();
    double* __restrict en = b.energy.data();
    double* __restrict fr = b.fr.data();
    int* __restrict bj = b.j.data();
    int* __restrict seg = b.seg.data();  // seg[t - t0]: first contact of order[t] in the block
    double e = 0, vxx = 0, vxy = 0, vyy = 0;
    double* __restrict fo = f;
    int total = 0;
    if (out) out->reserve(out->size() + pairs.size());
    for (int t0 = 0; t0 < n;) {
        // (1) Gather whole segments until the block is full. Which pairs touch is a pattern
        // the branch predictor learns in a small system (the same few thousand outcomes every
        // iteration) but not in a large one, where the branch mispredicted on a third of the
        // pairs: large (spatially ordered) systems gather branch-free, small ones branch (there
        // the branch-free gather is the slower; JAM_BENCH_FORCES=1 bench/bench_fire prints the
        // kernel's time per call). The same contacts either way.
        int m = 0, t1 = t0;
        seg[0] = 0;
        auto gather = [&](auto branch_free) {
            for (; t1 < n && m < kBlock; ++t1) {
                const int i = order[t1];
                const double xi = x[2 * i], yi = x[2 * i + 1];
                const int k1 = starts[t1 + 1];
                for (int k = starts[t1]; k < k1; ++k) {
                    const NeighborPair& p = pp[k];
                    const double dx = x[2 * p.j] - xi + ox[p.image];
                    const double dy = x[2 * p.j + 1] - yi + oy[p.image];
                    const double r2 = dx * dx + dy * dy;
                    if constexpr (decltype(branch_free)::value) {
                        bdx[m] = dx;
                        bdy[m] = dy;
                        br2[m] = r2;
                        binv[m] = p.inv_s;
                        bj[m] = p.j;
                        m += r2 < p.s * p.s;
                    } else if (r2 < p.s * p.s) {
                        bdx[m] = dx;
                        bdy[m] = dy;
                        br2[m] = r2;
                        binv[m] = p.inv_s;
                        bj[m] = p.j;
                        ++m;
                    }
                }
                seg[t1 - t0 + 1] = m;
            }
        };
        if (list_.spatially_ordered())
            gather(std::true_type{});
        else
            gather(std::false_type{});
        // (2) The potential on the block's contacts.
        evaluate_block(pot, br2, binv, en, fr, m);
        // (3) Sums and forces in pair order.
        for (int t = t0; t < t1; ++t) {
            const int i = order[t];
            double fxi = 0, fyi = 0;
            const int q1 = seg[t - t0 + 1];
            for (int q = seg[t - t0]; q < q1; ++q) {
                const double dx = bdx[q], dy = bdy[q], g = fr[q];
                e += en[q];
                vxx += dx * dx * g;
                vxy += dx * dy * g;
                vyy += dy * dy * g;
                if constexpr (kForces) {
                    // Force on j is -U'(r) r_ij/r, on i the opposite.
                    const double gx = g * dx, gy = g * dy;
                    fo[2 * bj[q]] -= gx;
                    fo[2 * bj[q] + 1] -= gy;
                    fxi += gx;
                    fyi += gy;
                }
            }
            if constexpr (kForces) {
                fo[2 * i] += fxi;
                fo[2 * i + 1] += fyi;
            }
        }
        if (out)
            for (int t = t0; t < t1; ++t)
                for (int q = seg[t - t0], i = order[t]; q < seg[t - t0 + 1]; ++q) {
                    const double r = std::sqrt(br2[q]);
                    out->push_back({i, bj[q], Vec2(bdx[q], bdy[q]), 1.0 - r * binv[q], -fr[q] * r});
                }
        total += m;
        t0 = t1;
    }
    ForceResult res;
    res.energy = e;
    res.virial << vxx, vxy, vxy, vyy;
    res.n_contacts = total;
    return res;
}

// The pair loop of compute() on threads_ threads, with the serial pass's bits (pair_loop with
// forces). Blocks of kBlockParticles particles of the visiting order (fixed, whatever the
// thread count) first find their contacts and evaluate the potential, storing each contact's
// separation, energy and U'(r)/r, and sum each particle's own pairs. Then, at once, one task
// adds energy and virial over the contacts in pair order (the serial pass's single chain of
// additions; it cannot be split without changing the bits), while the others add up the force
// on each particle from the stored contacts in the serial pass's order (NeighborList::Transpose):
// each particle is written by one task, and no sum depends on which thread runs it.
template <class Pot>
ForceResult EnergyModel::pair_loop_threaded(const Pot& pot, const Configuration& c, double* f) {
    constexpr int kBlockParticles = 128;
    const double* __restrict x = c.positions.data();
    double ox[NeighborList::kImages], oy[NeighborList::kImages];
    NeighborList::image_offsets(c.box, ox, oy);
    const std::span<const NeighborPair> pairs = list_.pairs();
    const NeighborPair* __restrict pp = pairs.data();
    const int* __restrict starts = list_.starts().data();
    const int* __restrict order = list_.order().data();
    const NeighborList::Transpose& tr = list_.transpose();
    const int* __restrict tstart = tr.start.data();
    const int* __restrict tpair = tr.pair.data();
    const int* __restrict tbefore = tr.before.data();
    const int n = c.size();
    const int nb = (n + kBlockParticles - 1) / kBlockParticles;
    const size_t np = pairs.size();
    Shared& sh = shared_;
    if (sh.dx.size() < np)
        for (auto* v : {&sh.dx, &sh.dy, &sh.energy, &sh.fr}) v->resize(np);
    if (sh.contact_of.size() < np) sh.contact_of.resize(np);
    if (sh.own.size() < 2 * static_cast<size_t>(n)) sh.own.resize(2 * static_cast<size_t>(n));
    if (sh.count.size() < static_cast<size_t>(nb)) sh.count.resize(static_cast<size_t>(nb));
    if (sh.r2.size() < np) sh.r2.resize(np), sh.inv_s.resize(np);
    if (sh.seg.size() < static_cast<size_t>(n + nb)) sh.seg.resize(static_cast<size_t>(n + nb));
    ThreadPool& pool = pool_.get(threads_);
    double* __restrict sdx = sh.dx.data();
    double* __restrict sdy = sh.dy.data();
    double* __restrict sen = sh.energy.data();
    double* __restrict sfr = sh.fr.data();
    double* __restrict own = sh.own.data();
    int* __restrict cof = sh.contact_of.data();
    int* __restrict count = sh.count.data();
    const bool branch_free = list_.spatially_ordered();
    double e = 0, vxx = 0, vxy = 0, vyy = 0;
    int total = 0;
    // (1)-(3) per block.
    pool.run(nb, [&](int b) {
        const int t0 = b * kBlockParticles, t1 = std::min(n, t0 + kBlockParticles);
        const int base = starts[t0];
        double* __restrict br2 = sh.r2.data() + base;
        double* __restrict binv = sh.inv_s.data() + base;
        int* __restrict seg = sh.seg.data() + t0 + b;  // t1 - t0 + 1 entries
        double* __restrict bdx = sdx + base;
        double* __restrict bdy = sdy + base;
        double* __restrict en = sen + base;
        double* __restrict fr = sfr + base;
        // (1) The block's contacts (branch-free in a large, spatially ordered system, as in
        // pair_loop).
        int m = 0;
        seg[0] = 0;
        for (int t = t0; t < t1; ++t) {
            const int i = order[t];
            const double xi = x[2 * i], yi = x[2 * i + 1];
            const int k1 = starts[t + 1];
            for (int k = starts[t]; k < k1; ++k) {
                const NeighborPair& p = pp[k];
                const double dx = x[2 * p.j] - xi + ox[p.image];
                const double dy = x[2 * p.j + 1] - yi + oy[p.image];
                const double r2 = dx * dx + dy * dy;
                const bool touch = r2 < p.s * p.s;
                if (branch_free) {
                    bdx[m] = dx;
                    bdy[m] = dy;
                    br2[m] = r2;
                    binv[m] = p.inv_s;
                    cof[k] = touch ? base + m : -1;
                    m += touch;
                } else if (touch) {
                    bdx[m] = dx;
                    bdy[m] = dy;
                    br2[m] = r2;
                    binv[m] = p.inv_s;
                    cof[k] = base + m;
                    ++m;
                } else {
                    cof[k] = -1;
                }
            }
            seg[t - t0 + 1] = m;
        }
        // (2) The potential on them.
        evaluate_block(pot, br2, binv, en, fr, m);
        // (3) Each particle's own pairs, in pair order.
        for (int t = t0; t < t1; ++t) {
            double fxi = 0, fyi = 0;
            for (int q = seg[t - t0]; q < seg[t - t0 + 1]; ++q) {
                fxi += fr[q] * bdx[q];
                fyi += fr[q] * bdy[q];
            }
            own[2 * order[t]] = fxi;
            own[2 * order[t] + 1] = fyi;
        }
        count[b] = m;
    });
    // (4) Energy and virial in pair order as one task, while the others ...
    auto chain = [&] {
        for (int b = 0; b < nb; ++b) {
            const int base = starts[b * kBlockParticles];
            for (int q = base; q < base + count[b]; ++q) {
                const double dx = sdx[q], dy = sdy[q], g = sfr[q];
                e += sen[q];
                vxx += dx * dx * g;
                vxy += dx * dy * g;
                vyy += dy * dy * g;
            }
            total += count[b];
        }
    };
    // ... add up the forces, particle by particle: the pairs in which k is j before k's own
    // pairs, its own sum, then the rest (force on j is -U'(r) r_ij/r).
    auto fold = [&](int b) {
        const int k0 = b * kBlockParticles, k1 = std::min(n, k0 + kBlockParticles);
        for (int k = k0; k < k1; ++k) {
            double fx = 0, fy = 0;
            const int r0 = tstart[k], rb = r0 + tbefore[k], r1 = tstart[k + 1];
            for (int r = r0; r < rb; ++r) {
                const int q = cof[tpair[r]];
                if (q < 0) continue;
                fx -= sfr[q] * sdx[q];
                fy -= sfr[q] * sdy[q];
            }
            fx += own[2 * k];
            fy += own[2 * k + 1];
            for (int r = rb; r < r1; ++r) {
                const int q = cof[tpair[r]];
                if (q < 0) continue;
                fx -= sfr[q] * sdx[q];
                fy -= sfr[q] * sdy[q];
            }
            f[2 * k] = fx;
            f[2 * k + 1] = fy;
        }
    };
    pool.run(nb + 1, [&](int task) {
        if (task == 0)
            chain();
        else
            fold(task - 1);
    });
    ForceResult res;
    res.energy = e;
    res.virial << vxx, vxy, vxy, vyy;
    res.n_contacts = total;
    return res;
}

void EnergyModel::set_threads(int threads, int min_particles) {
    JAM_ASSERT(threads >= 1, "the thread count must be at least 1");
    threads_ = threads;
    thread_min_ = min_particles;
    list_.set_threads(threads, min_particles);
}

namespace {
void sort_contacts(ContactList& out) {  // the documented order, (i, j)
    std::sort(out.begin(), out.end(), [](const Contact& a, const Contact& b) {
        return a.i != b.i ? a.i < b.i : a.j < b.j;
    });
}
}  // namespace

const Configuration& EnergyModel::readable(const Configuration& c,
                                           std::optional<Configuration>& copy) {
    if (!list_.needs_rebuild(c)) return c;
    copy.emplace(c);
    list_.build(*copy);
    return *copy;
}

// The pair loop with forces on a list that is fresh for c.
ForceResult EnergyModel::force_pass(const Configuration& c, Eigen::Ref<Positions> forces,
                                    ContactList* contacts) {
    double* f = forces.data();
    if (!contacts && threaded(c.size()))
        return std::visit(
            [&](const auto& pot) {
                return pair_loop_threaded<std::decay_t<decltype(pot)>>(pot, c, f);
            },
            pot_);
    forces.setZero();
    const ForceResult r = std::visit(
        [&](const auto& pot) {
            return pair_loop<std::decay_t<decltype(pot)>, true>(pot, c, f, contacts);
        },
        pot_);
    if (contacts && list_.spatially_ordered()) sort_contacts(*contacts);
    return r;
}

ForceResult EnergyModel::compute(Configuration& c, Eigen::Ref<Positions> forces) {
    list_.update(c);
    return force_pass(c, forces, nullptr);
}

ForceResult EnergyModel::evaluate(const Configuration& c, Eigen::Ref<Positions> forces,
                                  ContactList& contacts) {
    std::optional<Configuration> copy;
    contacts.clear();
    return force_pass(readable(c, copy), forces, &contacts);
}

ForceResult EnergyModel::energy(const Configuration& c) {
    std::optional<Configuration> copy;
    const Configuration& r = readable(c, copy);
    return std::visit(
        [&](const auto& pot) {
            return pair_loop<std::decay_t<decltype(pot)>, false>(pot, r, nullptr, nullptr);
        },
        pot_);
}

ContactList EnergyModel::contacts(const Configuration& c) {
    std::optional<Configuration> copy;
    const Configuration& r = readable(c, copy);
    ContactList out;
    std::visit(
        [&](const auto& pot) {
            pair_loop<std::decay_t<decltype(pot)>, false>(pot, r, nullptr, &out);
        },
        pot_);
    if (list_.spatially_ordered()) sort_contacts(out);
    return out;
}

double mean_force(const Eigen::Ref<const Positions>& forces) {
    if (forces.cols() == 0) return 0;
    return forces.colwise().norm().sum() / static_cast<double>(forces.cols());
}

}  // namespace jam
