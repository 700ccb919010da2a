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
        : c_(c), model_(model), box_(box), n2_(2 * c.size()) {
        k_ = (box.shear ? 1 : 0) + (box.pressure ? 1 : 0);
    }
    Eigen::Index dof() const { return n2_ + k_; }
    Eigen::Index particle_dof() const { return n2_; }

    // Forces into F; returns U_tot (or the enthalpy's U part) and fills stress.
    double forces(VecX& f) {
        Eigen::Map<Positions> fp(f.data(), 2, c_.size());
        const ForceResult r = model_.compute(c_, fp);
        n_contacts_ = r.n_contacts;
        stress_ = r.virial / c_.box.area();
        Eigen::Index k = n2_;
        if (box_.shear) f[k++] = -c_.box.lx() * stress_(0, 1);
        if (box_.pressure) {
            const double p = pressure_from_stress(stress_);
            f[k++] = 2.0 * c_.box.area() / c_.box.lx() * (p - *box_.pressure);
        }
        return r.energy;
    }

    void displace(const VecX& dx) {
        c_.positions += Eigen::Map<const Positions>(dx.data(), 2, c_.size());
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

FireResult minimize_fire(Configuration& c, EnergyModel& model, const FireParams& prm,
                         const BoxDofs& box, const RunControl* control,
                         const FireObserver& observer, long observe_every) {
    return minimize_fire_handover(c, model, prm, box, control, observer, observe_every, 0.0,
                                  nullptr);
}

namespace {

// FIRE itself on a valid configuration, in its storage order.
FireResult fire_loop(Configuration& c, EnergyModel& model, const FireParams& prm,
                     const BoxDofs& box, const RunControl* control, const FireObserver& observer,
                     long observe_every, double handover, FireState* state);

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

}  // namespace

FireResult minimize_fire_handover(Configuration& c, EnergyModel& model, const FireParams& prm,
                                  const BoxDofs& box, const RunControl* control,
                                  const FireObserver& observer, long observe_every, double handover,
                                  FireState* state) {
    throw_if_problems(prm.problems(), "minimize");
    if (box.pressure && !(*box.pressure > 0))
        throw InputError("minimize: target pressure must be positive");
    c.validate();
    // A large system is minimised with its particles stored in the neighbour list's cell
    // order, so that a particle's neighbours, and its entries in the FIRE vectors, are near it
    // in memory (the list's spatial order only visits the particles so; their positions and
    // forces stay scattered). Outside, the particles keep their order: c, the state's
    // velocities and the result are in it. The list, built on the reordered copy, is kept in
    // the state for a resumed run and invalidated in the model on the way out.
    if (c.size() < NeighborList::kSpatialOrderMin)
        return fire_loop(c, model, prm, box, control, observer, observe_every, handover, state);
    NeighborList& list = model.neighbor_list();
    const long b0 = list.builds();
    const bool resume = state && state->started && state->list &&
                        state->order.size() == static_cast<size_t>(c.size());
    std::vector<int> order;
    if (resume) {
        order = state->order;
    } else {
        if (list.needs_rebuild(c)) list.build(c);  // wraps c, as the first evaluation would
        if (!list.spatially_ordered())
            return fire_loop(c, model, prm, box, control, observer, observe_every, handover, state);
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
    FireResult r =
        fire_loop(work, model, prm, box, control, observer, observe_every, handover, state);
    if (state) {
        reorder_dofs(state->v, order, true);
        state->order = order;
        state->list = list;
    }
    c.box = work.box;
    for (size_t t = 0; t < order.size(); ++t) {
        const auto k = static_cast<Eigen::Index>(t);
        c.positions.col(order[t]) = work.positions.col(k);
        c.images.col(order[t]) = work.images.col(k);
    }
    r.list_builds += own;
    return r;
}

namespace {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(JAM_NO_CLONES)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
FireResult fire_loop(Configuration& c, EnergyModel& model, const FireParams& prm,
                     const BoxDofs& box, const RunControl* control, const FireObserver& observer,
                     long observe_every, double handover, FireState* state) {
    const bool fire2 = prm.variant == FireVariant::Fire2;
    System sys(c, model, box);
    const Eigen::Index ndof = sys.dof(), n2 = sys.particle_dof();
    const int n = c.size();
    VecX v = VecX::Zero(ndof), f(ndof), dx(ndof);
    const double dt_max = prm.dt * prm.dt_max_factor;
    const double dt_min = fire2 ? prm.dt * prm.dt_min_factor : 0.0;
    double dt = prm.dt, alpha = prm.alpha0;
    long n_pos = 0, n_neg = 0;
    const long builds0 = model.neighbor_list().builds();
    // Every displacement below is reported to the list (an unknown one as -1), so that its
    // rebuild test can skip the scan while the particles cannot have used up the skin.
    NeighborList& list = model.neighbor_list();
    const NeighborList::MoveTracking tracking(list);

    FireResult res;
    double energy = sys.forces(f);
    double best_f2 = INFINITY;
    long best_at = 0;
    const double ftol2n = prm.ftol * prm.ftol * n;  // rms-based bounds, see below
    long it = 0;
    if (state && state->started) {  // resume exactly where a previous call stopped
        JAM_ASSERT(state->v.size() == ndof, "FireState from a run with other dofs");
        v = state->v;
        dt = state->dt;
        alpha = state->alpha;
        n_pos = state->n_pos;
        n_neg = state->n_neg;
        best_f2 = state->best_f2;
        best_at = state->best_at;
        it = state->it;
    }
    const long it0 = it;
    auto exact_mean = [&] { return mean_force(Eigen::Map<const Positions>(f.data(), 2, n)); };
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

    double* const vp = v.data();
    double* const fpp = f.data();
    // FireStep::Lammps (fire.hpp): the step of LAMMPS' MinFire::iterate, integrator
    // eulerimplicit, from the reductions P = F.v, |F|^2, |v|^2 of this iteration. Leaves the
    // positions displaced (the caller evaluates the forces); false: too many P <= 0 in a row.
    const bool lammps = prm.step == FireStep::Lammps;
    auto lammps_step = [&](double power, double f2, double v2, long iter) {
        bool mix = false;
        double scale1 = 1, scale2 = 0;
        const bool reset = !(power > 0);
        if (!reset) {
            ++n_pos;
            n_neg = 0;
            mix = true;  // the mixing factors use alpha and |v| from before this step
            scale1 = 1.0 - alpha;
            scale2 = f2 <= 1e-20 ? 0.0 : alpha * std::sqrt(v2 / f2);
            if (n_pos > prm.n_delay) {  // LAMMPS: ntimestep - last_negative > delaystep
                dt = std::min(dt * prm.f_inc, dt_max);
                alpha *= prm.f_alpha;
            }
        } else {
            n_pos = 0;
            // LAMMPS counts steps from 1: no shrink while ntimestep - start < delaystep.
            if (!(prm.initial_delay && iter + 1 < prm.n_delay)) {
                alpha = prm.alpha0;
                if (dt * prm.f_dec >= dt_min) dt *= prm.f_dec;
            }
            if (++n_neg > prm.n_neg_max) return false;
            if (v2 > 0) {  // half step back with the new dt; v = 0 would not move anything
                dx = -0.5 * dt * v;
                sys.displace(dx);
                list.moved(-1);
                energy = sys.forces(f);  // LAMMPS evaluates afresh after every reset (flagv0)
            }
            v.setZero();
        }
        // dmax: the largest |component| of the velocity before the update (after a reset, of
        // the first velocity dt F) limits this step's time step dtv; dt itself is kept.
        double vmax = 0;
        if (reset)
            for (Eigen::Index j = 0; j < ndof; ++j) vmax = std::max(vmax, std::abs(dt * fpp[j]));
        else
            for (Eigen::Index j = 0; j < ndof; ++j) vmax = std::max(vmax, std::abs(vp[j]));
        double dtv = dt;
        if (dtv * vmax > prm.max_step) dtv = prm.max_step / vmax;
        double* const dxp = dx.data();
        for (Eigen::Index j = 0; j < ndof; ++j) {
            vp[j] += dtv * fpp[j];
            if (mix) vp[j] = scale1 * vp[j] + scale2 * fpp[j];
            dxp[j] = dtv * vp[j];
        }
        sys.displace(dx);
        list.moved(-1);
        return true;
    };
    for (;; ++it) {
        // One pass for every reduction this iteration needs, in kLanes interleaved partial sums
        // added in a fixed order: the same bits on every run, and no single chain of dependent
        // additions (which made these sums cost as much as a third of the force evaluation).
        double fp2 = 0, power = 0, v2 = 0;
        {
            double sf[kLanes] = {}, sp[kLanes] = {}, sv[kLanes] = {};
            Eigen::Index j = 0;
            for (; j + kLanes <= n2; j += kLanes)
                for (int l = 0; l < kLanes; ++l) {
                    sf[l] += fpp[j + l] * fpp[j + l];
                    sp[l] += fpp[j + l] * vp[j + l];
                    sv[l] += vp[j + l] * vp[j + l];
                }
            for (; j < n2; ++j) {
                sf[0] += fpp[j] * fpp[j];
                sp[0] += fpp[j] * vp[j];
                sv[0] += vp[j] * vp[j];
            }
            fp2 = lane_sum(sf), power = lane_sum(sp), v2 = lane_sum(sv);
        }
        double fb2 = 0;
        for (Eigen::Index j = n2; j < ndof; ++j) {
            fb2 += fpp[j] * fpp[j];
            power += fpp[j] * vp[j];
            v2 += vp[j] * vp[j];
        }
        const double f2 = fp2 + fb2;
        // Convergence. Cauchy-Schwarz: mean|f_j| <= rms|f_j| and mean >= rms/sqrt(N), so the
        // exact mean is only needed when the rms lies within that window.
        if (!std::isfinite(f2) || !std::isfinite(energy)) {
            res.reason = StopReason::NonFinite;
            break;
        }
        if (prm.ftol_norm == ForceNorm::Mean) {
            if (fp2 < ftol2n * n && sys.box_converged(prm.box_tol)) {
                if (fp2 <= ftol2n || exact_mean() < prm.ftol) {
                    res.reason = StopReason::Converged;
                    break;
                }
            }
        } else if (f2 < prm.ftol * prm.ftol && sys.box_converged(prm.box_tol)) {
            res.reason = StopReason::Converged;
            break;
        }
        if (handover > 0 && handover_reached(fp2)) {
            res.handed_over = true;
            res.reason = StopReason::Converged;
            break;
        }
        if (it >= prm.max_iterations) {
            res.reason = StopReason::MaxIterations;
            break;
        }
        if (f2 < 0.99 * best_f2) {
            best_f2 = f2;
            best_at = it;
        } else if (it - best_at > prm.stall_window) {
            res.reason = StopReason::Stalled;
            break;
        }
        if ((it & 255) == 0 && control && control->checkpoint()) {
            res.reason = StopReason::Stopped;
            break;
        }
        if (observer && it % observe_every == 0 && !observer(it, std::sqrt(fp2 / n), energy)) {
            res.reason = StopReason::Stopped;
            break;
        }

        if (lammps) {
            if (!lammps_step(power, f2, v2, it)) {
                res.reason = StopReason::Stalled;
                break;
            }
            energy = sys.forces(f);
            continue;
        }
        if (power > 0) {
            ++n_pos;
            n_neg = 0;
            if (n_pos > prm.n_delay) {
                dt = std::min(dt * prm.f_inc, dt_max);
                alpha *= prm.f_alpha;
            }
        } else {
            n_pos = 0;
            if (++n_neg > prm.n_neg_max) {
                res.reason = StopReason::Stalled;
                break;
            }
            if (!(fire2 && prm.initial_delay && it < prm.n_delay)) {
                dt = std::max(dt * prm.f_dec, dt_min);
                alpha = prm.alpha0;
            }
            if (fire2) {  // half step back
                dx = -0.5 * dt * v;
                sys.displace(dx);
                list.moved(-1);
            }
            v.setZero();
            v2 = 0;
            power = 0;
        }
        // The update is v <- a v + b F with scalars a, b:
        // FIRE 2.0: v' = v + dt F, then mixing v'' = (1 - alpha) v' + alpha |v'| F/|F|, where
        //           |v'|^2 = |v|^2 + 2 dt F.v + dt^2 |F|^2 is known from the reductions;
        // Bitzek:   mixing first with |v|, then v'' = v' + dt F.
        // Mixing is guarded by |F|^2 > tiny, never by adding a constant to |F| (that stalls FIRE
        // far above 1e-14).
        double a = 1, b = dt;
        const bool can_mix = f2 > 1e-300;
        if (fire2) {
            const double vn2 = std::max(0.0, v2 + 2 * dt * power + dt * dt * f2);
            const double mixf = can_mix && vn2 > 0 ? alpha * std::sqrt(vn2 / f2) : 0.0;
            a = can_mix && vn2 > 0 ? 1.0 - alpha : 1.0;
            b = a * dt + mixf;
        } else {
            const double mixf = can_mix && v2 > 0 ? alpha * std::sqrt(v2 / f2) : 0.0;
            a = can_mix && v2 > 0 ? 1.0 - alpha : 1.0;
            b = mixf + dt;
        }
        // Fused: new velocity, its displacement dt v, and the largest particle step.
        double* const dxp = dx.data();
        for (Eigen::Index j = 0; j < ndof; ++j) {
            vp[j] = a * vp[j] + b * fpp[j];
            dxp[j] = dt * vp[j];
        }
        double max2 = 0;
        {
            double m[kLanes] = {};  // a maximum is exact in any order
            Eigen::Index j = 0;
            for (; j + 2 * kLanes <= n2; j += 2 * kLanes)
                for (int l = 0; l < kLanes; ++l) {
                    const double d2 =
                        dxp[j + 2 * l] * dxp[j + 2 * l] + dxp[j + 2 * l + 1] * dxp[j + 2 * l + 1];
                    m[l] = m[l] > d2 ? m[l] : d2;
                }
            for (; j < n2; j += 2) m[0] = std::max(m[0], dxp[j] * dxp[j] + dxp[j + 1] * dxp[j + 1]);
            for (j = n2; j < ndof; ++j) m[0] = std::max(m[0], dxp[j] * dxp[j]);
            for (int l = 0; l < kLanes; ++l) max2 = std::max(max2, m[l]);
        }
        // Displacement cap: the largest particle (or box) step is at most max_step.
        double step = std::sqrt(max2);  // the largest particle (or box) step
        if (max2 > prm.max_step * prm.max_step) {
            dx *= prm.max_step / step;
            step = prm.max_step * (1.0 + 1e-15);  // the scaled components round
        }
        sys.displace(dx);
        list.moved(step);
        energy = sys.forces(f);
    }
    if (state) {
        state->started = true;
        state->v = v;
        state->dt = dt;
        state->alpha = alpha;
        state->n_pos = n_pos;
        state->n_neg = n_neg;
        state->best_f2 = best_f2;
        state->best_at = best_at;
        state->it = it;
    }
    res.iterations = it - it0;
    res.energy = energy;
    res.mean_force = exact_mean();
    res.stress = sys.stress();
    res.list_builds = model.neighbor_list().builds() - builds0;
    // Positions are left as they are (possibly outside the primary cell): wrapping here would
    // invalidate the neighbour list for the next relaxation. Configuration::wrapped() gives a
    // wrapped copy for output.
    return res;
}

}  // namespace

}  // namespace jam
