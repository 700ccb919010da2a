#include "engine/fire.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"

namespace jam {

const char* to_string(StopReason r) {
    switch (r) {
        case StopReason::Converged:
            return "converged";
        case StopReason::MaxIterations:
            return "max_iterations";
        case StopReason::Stalled:
            return "stalled";
        case StopReason::NonFinite:
            return "non_finite";
        case StopReason::Stopped:
            return "stopped";
    }
    return "unknown";
}

std::vector<std::string> FireParams::problems() const {
    std::vector<std::string> out;
    if (!(ftol > 0)) out.push_back("ftol must be positive");
    if (!(box_tol > 0)) out.push_back("box_tol must be positive");
    if (!(dt > 0)) out.push_back("dt must be positive");
    if (!(dt_max_factor >= 1)) out.push_back("dt_max_factor must be >= 1");
    if (!(dt_min_factor > 0 && dt_min_factor <= 1))
        out.push_back("dt_min_factor must be in (0, 1]");
    if (!(f_inc >= 1)) out.push_back("f_inc must be >= 1");
    if (!(f_dec > 0 && f_dec < 1)) out.push_back("f_dec must be in (0, 1)");
    if (!(alpha0 > 0 && alpha0 < 1)) out.push_back("alpha0 must be in (0, 1)");
    if (!(f_alpha > 0 && f_alpha <= 1)) out.push_back("f_alpha must be in (0, 1]");
    if (n_delay < 0) out.push_back("n_delay must be >= 0");
    if (n_neg_max < 1) out.push_back("n_neg_max must be >= 1");
    if (!(max_step > 0)) out.push_back("max_step must be positive");
    if (max_iterations < 0) out.push_back("max_iterations must be >= 0");
    if (step == FireStep::Lammps && variant != FireVariant::Fire2)
        out.push_back("the LAMMPS step is FIRE 2.0's: variant must be Fire2");
    return out;
}

namespace {

constexpr int kLanes = 4;

// Sum of the partial sums in a fixed order.
double lane_sum(const double (&s)[kLanes]) { return (s[0] + s[1]) + (s[2] + s[3]); }

// The minimised system: particle coordinates plus optional box coordinates, as one flat vector
// of 2N + k degrees of freedom.
class System {
  public:
    System(Configuration& c, EnergyModel& model, const BoxDofs& box)
        : c_(c),
          model_(model),
          box_(box),
          n2_(2 * c.size()),
          pool_(model.threaded(c.size()) ? &model.pool() : nullptr) {
        k_ = (box.shear ? 1 : 0) + (box.pressure ? 1 : 0);
    }
    // Threads for the per-dof loops (null: one): elementwise, so any split gives the same bits.
    ThreadPool* pool() const { return pool_; }
    // fn(j0, j1, part) on the particle dofs [j0, j1) of part k of pool()->threads() (even
    // bounds: whole particles), on the pool's threads.
    template <class Fn>
    void split(Fn&& fn) const {
        const int parts = pool_->threads();
        const Eigen::Index np = n2_ / 2;
        pool_->run(parts, [&](int k) { fn(2 * (np * k / parts), 2 * (np * (k + 1) / parts), k); });
    }
    Eigen::Index dof() const { return n2_ + k_; }
    Eigen::Index particle_dof() const { return n2_; }

    // Forces into F; returns U_tot (or the enthalpy's U part) and fills stress.
    double forces(VecX& f) {
        Eigen::Map<Positions> fp(f.data(), 2, c_.size());
        const ForceResult r = model_.compute(c_, fp);
        n_contacts_ = r.n_contacts;
        stress_ = stress_from_virial(r.virial, c_.box.area());
        Eigen::Index k = n2_;
        if (box_.shear) f[k++] = -c_.box.lx() * stress_(0, 1);
        if (box_.pressure) {
            const double p = pressure_from_stress(stress_);
            f[k++] = 2.0 * c_.box.area() / c_.box.lx() * (p - *box_.pressure);
        }
        return r.energy;
    }

    void displace(const VecX& dx) {
        if (pool_) {
            double* const x = c_.positions.data();
            const double* const d = dx.data();
            split([&](Eigen::Index j0, Eigen::Index j1, int) {
                for (Eigen::Index j = j0; j < j1; ++j) x[j] += d[j];
            });
        } else {
            c_.positions += Eigen::Map<const Positions>(dx.data(), 2, c_.size());
        }
        Eigen::Index k = n2_;
        if (box_.shear) c_.box.shear_affine(c_.positions, dx[k++] / c_.box.ly());
        if (box_.pressure) {
            const double lx = c_.box.lx();
            const double factor = std::max(0.5, (lx + dx[k++]) / lx);
            c_.box.scale_affine(c_.positions, factor);
        }
    }

    // Box-dof residuals satisfied?
    bool box_converged(double tol) const {
        if (box_.shear && !(std::abs(stress_(0, 1)) < tol)) return false;
        if (box_.pressure && !(std::abs(pressure_from_stress(stress_) - *box_.pressure) < tol))
            return false;
        return true;
    }
    const Mat2& stress() const { return stress_; }
    int n_contacts() const { return n_contacts_; }
    const Configuration& config() const { return c_; }

  private:
    Configuration& c_;
    EnergyModel& model_;
    BoxDofs box_;
    Eigen::Index n2_, k_ = 0;
    ThreadPool* pool_ = nullptr;
    Mat2 stress_ = Mat2::Zero();
    int n_contacts_ = 0;
};

}  // namespace

std::string FireParams::algorithm() const {
    if (variant == FireVariant::Bitzek) return "bitzek";
    return step == FireStep::Lammps ? "lammps" : "fire2";
}

bool FireParams::set_algorithm(const std::string& name) {
    if (name == "fire2" || name == "lammps") {
        variant = FireVariant::Fire2;
        step = name == "lammps" ? FireStep::Lammps : FireStep::Jamscope;
    } else if (name == "bitzek") {
        variant = FireVariant::Bitzek;
        step = FireStep::Jamscope;
    } else {
        return false;
    }
    return true;
}

const std::vector<std::string>& FireParams::algorithms() {
    static const std::vector<std::string> names = {"fire2", "lammps", "bitzek"};
    return names;
}

MinimizeResult minimize_fire(Configuration& c, EnergyModel& model,
                             const MinimizeSettings& settings) {
    return minimize_fire_handover(c, model, settings, 0.0, nullptr);
}

namespace {

// Inlined into every target clone of fire_loop, so the per-dof loops below are compiled for it.
#define JAM_FIRE_INLINE [[gnu::always_inline]] inline

// One iteration's reductions: |F|^2 of the particle dofs (fp2) and of every dof (f2), the power
// P = F.v and |v|^2. The particle sums run in kLanes interleaved partial sums added in a fixed
// order: the same bits on every run, and no single chain of dependent additions (which made
// these sums cost as much as a third of the force evaluation).
struct Reductions {
    double fp2 = 0, f2 = 0, power = 0, v2 = 0;
};

JAM_FIRE_INLINE Reductions reduce(const VecX& f, const VecX& v, Eigen::Index n2) {
    const double* const fp = f.data();
    const double* const vp = v.data();
    double sf[kLanes] = {}, sp[kLanes] = {}, sv[kLanes] = {};
    Eigen::Index j = 0;
    for (; j + kLanes <= n2; j += kLanes)
        for (int l = 0; l < kLanes; ++l) {
            sf[l] += fp[j + l] * fp[j + l];
            sp[l] += fp[j + l] * vp[j + l];
            sv[l] += vp[j + l] * vp[j + l];
        }
    for (; j < n2; ++j) {
        sf[0] += fp[j] * fp[j];
        sp[0] += fp[j] * vp[j];
        sv[0] += vp[j] * vp[j];
    }
    Reductions r;
    r.fp2 = lane_sum(sf), r.power = lane_sum(sp), r.v2 = lane_sum(sv);
    double fb2 = 0;
    for (j = n2; j < f.size(); ++j) {
        fb2 += fp[j] * fp[j];
        r.power += fp[j] * vp[j];
        r.v2 += vp[j] * vp[j];
    }
    r.f2 = r.fp2 + fb2;
    return r;
}

// FIRE's dynamics on the state it was given (FireState: velocities, dt, alpha, counters),
// changed in place: the three step rules (fire.hpp, FireStep and FireVariant) and what they
// share, the dt/alpha update and the capped displacement. A step leaves the positions
// displaced; the caller evaluates the forces there.
class FireDynamics {
  public:
    FireDynamics(System& sys, NeighborList& list, const FireParams& prm, FireState& s, VecX& f,
                 double& energy)
        : sys_(sys),
          list_(list),
          prm_(prm),
          s_(s),
          f_(f),
          energy_(energy),
          dx_(sys.dof()),
          n2_(sys.particle_dof()),
          dt_max_(prm.dt * prm.dt_max_factor),
          dt_min_(prm.variant == FireVariant::Fire2 ? prm.dt * prm.dt_min_factor : 0.0) {}

    // The step rule of prm (FireStep::Lammps, FIRE 2.0 or Bitzek) after the reductions r of
    // iteration `it`; false: more than n_neg_max steps with P <= 0 in a row (Stalled).
    JAM_FIRE_INLINE bool step(const Reductions& r, long it) {
        if (prm_.step == FireStep::Lammps) return lammps_step(r, it);
        if (prm_.variant == FireVariant::Fire2) return fire2_step(r, it);
        return bitzek_step(r);
    }

  private:
    // The dt/alpha update every rule shares (Bitzek et al. 2006). A step with P > 0: after more
    // than n_delay of them in a row, dt grows by f_inc up to dt_max and alpha shrinks by
    // f_alpha. A step with P <= 0 ends the run (false) after n_neg_max of them in a row;
    // otherwise, unless `hold` (FIRE 2.0's initial delay), alpha returns to alpha0 and dt
    // shrinks by f_dec to no less than dt_min (`clamp`: dt = max(dt f_dec, dt_min); LAMMPS
    // instead skips a shrink that would go below dt_min).
    JAM_FIRE_INLINE bool update_dt_alpha(bool downhill, bool hold, bool clamp) {
        if (downhill) {
            ++s_.n_pos;
            s_.n_neg = 0;
            if (s_.n_pos > prm_.n_delay) {
                s_.dt = std::min(s_.dt * prm_.f_inc, dt_max_);
                s_.alpha *= prm_.f_alpha;
            }
            return true;
        }
        s_.n_pos = 0;
        if (++s_.n_neg > prm_.n_neg_max) return false;
        if (!hold) {
            const double shrunk = s_.dt * prm_.f_dec;
            if (clamp)
                s_.dt = std::max(shrunk, dt_min_);
            else if (shrunk >= dt_min_)
                s_.dt = shrunk;
            s_.alpha = prm_.alpha0;
        }
        return true;
    }

    // FIRE 2.0's half step back x -= dt/2 v, with the dt after the update.
    JAM_FIRE_INLINE void half_step_back() {
        dx_ = -0.5 * s_.dt * s_.v;
        sys_.displace(dx_);
        list_.moved(-1);
    }

    // FIRE 2.0, jamscope's step (FireStep::Jamscope): v' = v + dt F, then the mixing
    // v'' = (1 - alpha) v' + alpha |v'| F/|F| with |v'|^2 = |v|^2 + 2 dt F.v + dt^2 |F|^2 known
    // from the reductions.
    JAM_FIRE_INLINE bool fire2_step(Reductions r, long it) {
        const bool downhill = r.power > 0;
        if (!update_dt_alpha(downhill, prm_.initial_delay && it < prm_.n_delay, true)) return false;
        if (!downhill) {
            half_step_back();
            s_.v.setZero();
            r.v2 = 0;
            r.power = 0;
        }
        const double dt = s_.dt, alpha = s_.alpha;
        const bool can_mix = r.f2 > kMixTiny;
        const double vn2 = std::max(0.0, r.v2 + 2 * dt * r.power + dt * dt * r.f2);
        const double mixf = can_mix && vn2 > 0 ? alpha * std::sqrt(vn2 / r.f2) : 0.0;
        const double a = can_mix && vn2 > 0 ? 1.0 - alpha : 1.0;
        advance(a, a * dt + mixf);
        return true;
    }

    // Bitzek FIRE: the mixing first, with |v|, then v'' = v' + dt F; no half step back.
    JAM_FIRE_INLINE bool bitzek_step(Reductions r) {
        const bool downhill = r.power > 0;
        if (!update_dt_alpha(downhill, false, true)) return false;
        if (!downhill) {
            s_.v.setZero();
            r.v2 = 0;
        }
        const double dt = s_.dt, alpha = s_.alpha;
        const bool can_mix = r.f2 > kMixTiny;
        const double mixf = can_mix && r.v2 > 0 ? alpha * std::sqrt(r.v2 / r.f2) : 0.0;
        const double a = can_mix && r.v2 > 0 ? 1.0 - alpha : 1.0;
        advance(a, mixf + dt);
        return true;
    }

    // LAMMPS' MinFire::iterate, integrator eulerimplicit (FireStep::Lammps in fire.hpp).
    JAM_FIRE_INLINE bool lammps_step(const Reductions& r, long it) {
        const bool downhill = r.power > 0;
        // The mixing factors use alpha and |v| from before this step's update.
        const double scale1 = downhill ? 1.0 - s_.alpha : 1.0;
        const double scale2 = downhill && r.f2 > 1e-20 ? s_.alpha * std::sqrt(r.v2 / r.f2) : 0.0;
        // LAMMPS counts steps from 1: no shrink while ntimestep - start < delaystep.
        if (!update_dt_alpha(downhill, prm_.initial_delay && it + 1 < prm_.n_delay, false))
            return false;
        if (!downhill) {
            if (r.v2 > 0) {  // v = 0 would not move anything
                half_step_back();
                energy_ = sys_.forces(f_);  // LAMMPS evaluates afresh after every reset (flagv0)
            }
            s_.v.setZero();
        }
        // dmax: the largest |component| of the velocity before the update (after a reset, of
        // the first velocity dt F) limits this step's time step dtv; dt itself is kept.
        const Eigen::Index ndof = s_.v.size();
        double* const vp = s_.v.data();
        const double* const fp = f_.data();
        const double dt = s_.dt;
        double vmax = 0;
        if (downhill)
            for (Eigen::Index j = 0; j < ndof; ++j) vmax = std::max(vmax, std::abs(vp[j]));
        else
            for (Eigen::Index j = 0; j < ndof; ++j) vmax = std::max(vmax, std::abs(dt * fp[j]));
        double dtv = dt;
        if (dtv * vmax > prm_.max_step) dtv = prm_.max_step / vmax;
        double* const dxp = dx_.data();
        for (Eigen::Index j = 0; j < ndof; ++j) {
            vp[j] += dtv * fp[j];
            if (downhill) vp[j] = scale1 * vp[j] + scale2 * fp[j];
            dxp[j] = dtv * vp[j];
        }
        sys_.displace(dx_);
        list_.moved(-1);
        return true;
    }

    // v <- a v + b F and the displacement dt v, its largest particle (or box) step capped at
    // max_step, in one pass.
    JAM_FIRE_INLINE void advance(double a, double b) {
        const Eigen::Index ndof = s_.v.size();
        double* const vp = s_.v.data();
        const double* const fp = f_.data();
        double* const dxp = dx_.data();
        const double dt = s_.dt;
        double max2 = 0;
        if (sys_.pool()) {
            // The same per-dof arithmetic; a maximum is exact in any order.
            part_max_.assign(static_cast<size_t>(sys_.pool()->threads()), 0.0);
            sys_.split([&](Eigen::Index j0, Eigen::Index j1, int k) {
                double mk = 0;
                for (Eigen::Index j = j0; j < j1; j += 2) {
                    vp[j] = a * vp[j] + b * fp[j];
                    dxp[j] = dt * vp[j];
                    vp[j + 1] = a * vp[j + 1] + b * fp[j + 1];
                    dxp[j + 1] = dt * vp[j + 1];
                    const double d2 = dxp[j] * dxp[j] + dxp[j + 1] * dxp[j + 1];
                    mk = mk > d2 ? mk : d2;
                }
                part_max_[static_cast<size_t>(k)] = mk;
            });
            for (const double mk : part_max_) max2 = std::max(max2, mk);
            for (Eigen::Index j = n2_; j < ndof; ++j) {
                vp[j] = a * vp[j] + b * fp[j];
                dxp[j] = dt * vp[j];
                max2 = std::max(max2, dxp[j] * dxp[j]);
            }
        } else {
            for (Eigen::Index j = 0; j < ndof; ++j) {
                vp[j] = a * vp[j] + b * fp[j];
                dxp[j] = dt * vp[j];
            }
            double m[kLanes] = {};  // a maximum is exact in any order
            Eigen::Index j = 0;
            for (; j + 2 * kLanes <= n2_; j += 2 * kLanes)
                for (int l = 0; l < kLanes; ++l) {
                    const double d2 =
                        dxp[j + 2 * l] * dxp[j + 2 * l] + dxp[j + 2 * l + 1] * dxp[j + 2 * l + 1];
                    m[l] = m[l] > d2 ? m[l] : d2;
                }
            for (; j < n2_; j += 2)
                m[0] = std::max(m[0], dxp[j] * dxp[j] + dxp[j + 1] * dxp[j + 1]);
            for (j = n2_; j < ndof; ++j) m[0] = std::max(m[0], dxp[j] * dxp[j]);
            for (int l = 0; l < kLanes; ++l) max2 = std::max(max2, m[l]);
        }
        double step = std::sqrt(max2);
        if (max2 > prm_.max_step * prm_.max_step) {
            dx_ *= prm_.max_step / step;
            step = prm_.max_step * (1.0 + 1e-15);  // the scaled components round
        }
        sys_.displace(dx_);
        list_.moved(step);
    }

    // Mixing is guarded by |F|^2 > tiny, never by adding a constant to |F| (that stalls FIRE
    // far above 1e-14).
    static constexpr double kMixTiny = 1e-300;

    System& sys_;
    NeighborList& list_;
    const FireParams& prm_;
    FireState& s_;
    VecX& f_;
    double& energy_;
    VecX dx_;
    std::vector<double> part_max_;  // per part of System::split
    const Eigen::Index n2_;
    const double dt_max_, dt_min_;
};

// The per-particle columns of c in the order `order` (order[t]: the particle stored at t).
Configuration reordered(const Configuration& c, const std::vector<int>& order) {
    Configuration w;
    const auto n = static_cast<Eigen::Index>(order.size());
    w.box = c.box;
    w.positions.resize(2, n);
    w.images.resize(2, n);
    w.diameters.resize(n);
    w.species.resize(n);
    for (Eigen::Index t = 0; t < n; ++t) {
        const int j = order[static_cast<size_t>(t)];
        w.positions.col(t) = c.positions.col(j);
        w.images.col(t) = c.images.col(j);
        w.diameters[t] = c.diameters[j];
        w.species[t] = c.species[j];
    }
    return w;
}

// The particle dofs (the first 2N) of v from the particles' order into the stored one, or back;
// box dofs stay where they are.
void reorder_dofs(VecX& v, const std::vector<int>& order, bool back) {
    const VecX u = v;
    for (size_t t = 0; t < order.size(); ++t) {
        const auto j = static_cast<Eigen::Index>(order[t]), k = static_cast<Eigen::Index>(t);
        if (back)
            v.segment<2>(2 * j) = u.segment<2>(2 * k);
        else
            v.segment<2>(2 * k) = u.segment<2>(2 * j);
    }
}

// FIRE itself on a valid configuration, in its storage order: the iterations and their stop
// tests, on `state` (or a fresh one) in place.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(JAM_NO_CLONES)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
MinimizeResult
fire_loop(Configuration& c, EnergyModel& model, const MinimizeSettings& set, double handover,
          FireState* state) {
    const FireParams& prm = set.fire;
    const BoxDofs& box = set.box;
    System sys(c, model, box);
    const Eigen::Index ndof = sys.dof();
    const int n = c.size();
    VecX f(ndof);
    NeighborList& list = model.neighbor_list();
    const long builds0 = list.builds();
    // Every displacement is reported to the list (an unknown one as -1), so that its rebuild
    // test can skip the scan while the particles cannot have used up the skin.
    const NeighborList::MoveTracking tracking(list);

    MinimizeResult res;
    double energy = sys.forces(f);
    FireState fresh;
    FireState& s = state ? *state : fresh;
    if (s.started) {  // resume exactly where a previous call stopped
        JAM_ASSERT(s.v.size() == ndof, "FireState from a run with other dofs");
    } else {
        s.started = true;
        s.v = VecX::Zero(ndof);
        s.dt = prm.dt;
        s.alpha = prm.alpha0;
        s.n_pos = s.n_neg = 0;
        s.best_f2 = INFINITY;
        s.best_at = 0;
        s.it = 0;
    }
    const long it0 = s.it;
    FireDynamics dynamics(sys, list, prm, s, f, energy);

    auto exact_mean = [&] { return mean_force(Eigen::Map<const Positions>(f.data(), 2, n)); };
    // Convergence. Cauchy-Schwarz: mean|f_j| <= rms|f_j| and mean >= rms/sqrt(N), so the exact
    // mean is only needed when the rms lies within that window.
    const double ftol2n = prm.ftol * prm.ftol * n;
    auto converged = [&](const Reductions& r) {
        if (prm.ftol_norm == ForceNorm::Two)
            return r.f2 < prm.ftol * prm.ftol && sys.box_converged(prm.box_tol);
        return r.fp2 < ftol2n * n && sys.box_converged(prm.box_tol) &&
               (r.fp2 <= ftol2n || exact_mean() < prm.ftol);
    };
    // The hand-over test (see fire.hpp); reads only, so FIRE's path is the same with or without.
    const double mean_diameter = n > 0 ? c.diameters.mean() : 1.0;
    auto handover_reached = [&](double fp2) {
        const double p = pressure_from_stress(sys.stress());
        const int nc = sys.n_contacts();
        if (!(p > 0) || nc == 0) return false;
        const double fc = 2.0 * c.box.area() * p / (nc * mean_diameter);
        const double fs = handover * fc;
        if (!(fp2 < fs * fs * n * n)) return false;  // mean <= rms: cheap rejection
        if (box.shear && !(std::abs(sys.stress()(0, 1)) < handover * p)) return false;
        if (box.pressure && !(std::abs(p - *box.pressure) < handover * *box.pressure)) return false;
        return exact_mean() < fs;
    };
    // Why the iteration with reductions r stops, if it does.
    auto stop_test = [&](const Reductions& r) -> std::optional<StopReason> {
        if (!std::isfinite(r.f2) || !std::isfinite(energy)) return StopReason::NonFinite;
        if (converged(r)) return StopReason::Converged;
        if (handover > 0 && handover_reached(r.fp2)) {
            res.handed_over = true;
            return StopReason::Converged;
        }
        if (s.it >= prm.max_iterations) return StopReason::MaxIterations;
        if (r.f2 < 0.99 * s.best_f2) {
            s.best_f2 = r.f2;
            s.best_at = s.it;
        } else if (s.it - s.best_at > prm.stall_window) {
            return StopReason::Stalled;
        }
        if ((s.it & 255) == 0 && set.control && set.control->checkpoint())
            return StopReason::Stopped;
        if (set.observer && s.it % set.observe_every == 0 &&
            !set.observer(s.it, std::sqrt(r.fp2 / n), energy))
            return StopReason::Stopped;
        return std::nullopt;
    };

    for (;; ++s.it) {
        const Reductions r = reduce(f, s.v, sys.particle_dof());
        if (const std::optional<StopReason> stop = stop_test(r)) {
            res.reason = *stop;
            break;
        }
        if (!dynamics.step(r, s.it)) {
            res.reason = StopReason::Stalled;
            break;
        }
        energy = sys.forces(f);
    }
    res.iterations = s.it - it0;
    res.energy = energy;
    res.mean_force = exact_mean();
    res.stress = sys.stress();
    res.list_builds = list.builds() - builds0;
    // Positions are left as they are (possibly outside the primary cell): wrapping here would
    // invalidate the neighbour list for the next relaxation. Configuration::wrapped() gives a
    // wrapped copy for output.
    return res;
}

#undef JAM_FIRE_INLINE

}  // namespace

MinimizeResult minimize_fire_handover(Configuration& c, EnergyModel& model,
                                      const MinimizeSettings& settings, double handover,
                                      FireState* state) {
    throw_if_problems(settings.fire.problems(), "minimize");
    if (settings.box.pressure && !(*settings.box.pressure > 0))
        throw InputError("minimize: target pressure must be positive");
    c.validate();
    // A large system is minimised with its particles stored in the neighbour list's cell
    // order, so that a particle's neighbours, and its entries in the FIRE vectors, are near it
    // in memory (the list's spatial order only visits the particles so; their positions and
    // forces stay scattered). Outside, the particles keep their order: c, the state's
    // velocities and the result are in it. The list, built on the reordered copy, is kept in
    // the state for a resumed run and invalidated in the model on the way out.
    if (c.size() < NeighborList::kSpatialOrderMin)
        return fire_loop(c, model, settings, handover, state);
    NeighborList& list = model.neighbor_list();
    const long b0 = list.builds();
    const bool resume = state && state->started && state->list &&
                        state->order.size() == static_cast<size_t>(c.size());
    std::vector<int> order;
    if (resume) {
        order = state->order;
    } else {
        if (list.needs_rebuild(c)) list.build(c);  // wraps c, as the first evaluation would
        if (!list.spatially_ordered()) return fire_loop(c, model, settings, handover, state);
        order = list.order();
    }
    Configuration work = reordered(c, order);
    struct Invalidate {
        NeighborList& l;
        ~Invalidate() { l.invalidate(); }  // its pairs name the reordered particles
    } guard{list};
    if (resume)
        list.restore(*state->list);
    else
        list.build(work);
    const long own = list.builds() - b0;
    if (state && state->started) reorder_dofs(state->v, order, false);
    MinimizeResult r = fire_loop(work, model, settings, handover, state);
    if (state) {
        reorder_dofs(state->v, order, true);
        state->order = order;
        state->list = list;
    }
    c.box = work.box;
    for (size_t t = 0; t < order.size(); ++t) {
        const auto j = static_cast<Eigen::Index>(order[t]), k = static_cast<Eigen::Index>(t);
        c.positions.col(j) = work.positions.col(k);
        c.images.col(j) = work.images.col(k);
    }
    r.list_builds += own;
    return r;
}

}  // namespace jam
