#include "engine/newton.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>

#include "engine/errors.hpp"
#include "engine/hessian.hpp"

namespace jam {

std::vector<std::string> NewtonParams::problems() const {
    std::vector<std::string> out;
    if (!(switch_tol > 0 && switch_tol < 1)) out.push_back("switch_tol must be in (0, 1)");
    if (max_solves < 1) out.push_back("max_solves must be >= 1");
    if (!(max_step > 0)) out.push_back("max_step must be positive");
    if (!(max_box_step > 0)) out.push_back("max_box_step must be positive");
    if (line_search < 1) out.push_back("line_search must be >= 1");
    if (!(chord_rate > 0 && chord_rate < 1)) out.push_back("chord_rate must be in (0, 1)");
    if (max_fallbacks < 0) out.push_back("max_fallbacks must be >= 0");
    return out;
}

std::string minimizer_name(const NewtonParams& p) { return p.enabled ? "fire+newton" : "fire"; }

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

using SpMat = Eigen::SparseMatrix<double>;

// The minimised function at the current state.
struct Eval {
    Positions f;           // particle forces, 2 x N
    double energy = 0;     // U_tot
    double objective = 0;  // U_tot, plus P0 A at constant pressure
    Mat2 stress = Mat2::Zero();
    double grad_g = 0;  // dU/dg (box strain), = A sigma_xy
    double grad_s = 0;  // dH/ds (box scale), = tr(virial) + 2 P0 A
    double merit = 0;   // |F|^2 with FIRE's box forces (-L_x sigma_xy, (2A/L_x)(P - P0))
    double mean = 0;    // mean |f_j|
    int n_contacts = 0;
    bool finite = true;
};

enum class Outcome { Converged, Fallback, Saddle, Stopped, NonFinite };

using Ldlt = Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>>;

// A factorisation that keeps its symbolic analysis while the matrix pattern is unchanged.
struct Factor {
    Ldlt ldlt;
    bool analysed = false;
    Eigen::Index rows = -1;
    std::vector<int> outer, inner;

    // Factorises a (lower triangle); true when it is positive definite (D > 0).
    bool factorize(const SpMat& a, NewtonStats& st) {
        const auto nnz = static_cast<size_t>(a.nonZeros());
        const bool same =
            analysed && a.rows() == rows && outer.size() == static_cast<size_t>(a.cols() + 1) &&
            inner.size() == nnz && std::equal(outer.begin(), outer.end(), a.outerIndexPtr()) &&
            std::equal(inner.begin(), inner.end(), a.innerIndexPtr());
        if (!same) {
            ldlt.analyzePattern(a);
            rows = a.rows();
            outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1);
            inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + nnz);
            analysed = true;
            ++st.analyses;
        }
        const auto t1 = Clock::now();
        ldlt.factorize(a);
        st.factor_seconds += since(t1);
        ++st.factorizations;
        if (ldlt.info() != Eigen::Success) return false;
        return (ldlt.vectorD().array() > 0).all();
    }
};

}  // namespace

struct NewtonCache::Impl {
    // The contact graph (pairs in the contact list's order) the order `rank` was computed on.
    int n = -1;
    std::vector<std::pair<int, int>> graph;
    std::vector<int> rank;
    Factor model;  // the Newton model (rattlers in contact with Gauss-Newton blocks)
    Factor exact;  // the exact Hessian of the backbone (the final check)

    const std::vector<int>& order(int n_particles, const ContactList& contacts) {
        bool same = n == n_particles && graph.size() == contacts.size();
        for (size_t k = 0; same && k < contacts.size(); ++k)
            same = graph[k].first == contacts[k].i && graph[k].second == contacts[k].j;
        if (!same) {
            rank = contact_graph_order(n_particles, contacts);
            n = n_particles;
            graph.resize(contacts.size());
            for (size_t k = 0; k < contacts.size(); ++k) graph[k] = {contacts[k].i, contacts[k].j};
        }
        return rank;
    }
};

NewtonCache::NewtonCache() : impl_(std::make_unique<Impl>()) {}
NewtonCache::~NewtonCache() = default;
NewtonCache::NewtonCache(const NewtonCache&) : impl_(std::make_unique<Impl>()) {}
NewtonCache& NewtonCache::operator=(const NewtonCache& o) {
    if (this != &o) impl_ = std::make_unique<Impl>();
    return *this;
}
NewtonCache::NewtonCache(NewtonCache&&) noexcept = default;
NewtonCache& NewtonCache::operator=(NewtonCache&&) noexcept = default;

namespace {

class Finisher {
  public:
    Finisher(Configuration& c, EnergyModel& model, const FireParams& fp, const NewtonParams& np,
             const BoxDofs& box, NewtonStats& st, NewtonCache::Impl& cache)
        : c_(c), model_(model), fp_(fp), np_(np), box_(box), st_(st), cache_(cache) {
        opt_.shear = box.shear;
        opt_.dilation = box.pressure.has_value();
        opt_.pressure = box.pressure.value_or(0.0);
        opt_.pin = true;
        opt_.stress_terms = true;
        opt_.lower_only = true;
    }

    Eval eval() {
        Eval e;
        e.f.resize(2, c_.size());
        const ForceResult r = model_.compute(c_, e.f);
        const double area = c_.box.area();
        e.energy = r.energy;
        e.n_contacts = r.n_contacts;
        e.stress = stress_from_virial(r.virial, area);
        e.grad_g = r.virial(0, 1);
        const double p0 = box_.pressure.value_or(0.0);
        e.grad_s = r.virial.trace() + 2.0 * p0 * area;
        e.objective = r.energy + (box_.pressure ? p0 * area : 0.0);
        e.merit = e.f.squaredNorm();
        if (box_.shear) e.merit += std::pow(c_.box.lx() * e.stress(0, 1), 2);
        if (box_.pressure)
            e.merit +=
                std::pow(2.0 * area / c_.box.lx() * (pressure_from_stress(e.stress) - p0), 2);
        e.mean = mean_force(e.f);
        e.finite = std::isfinite(e.merit) && std::isfinite(e.objective);
        return e;
    }

    bool converged(const Eval& e) const {
        if (!(e.mean < fp_.ftol)) return false;
        if (box_.shear && !(std::abs(e.stress(0, 1)) < fp_.box_tol)) return false;
        if (box_.pressure &&
            !(std::abs(pressure_from_stress(e.stress) - *box_.pressure) < fp_.box_tol))
            return false;
        return true;
    }

    // Newton iterations from the current state; `cur` is its evaluation and is kept current.
    // The first iteration factorises the Newton model at the hand-over state; later ones are
    // chord steps on that factorisation while each cuts |F| by chord_rate or more, and
    // refactorise at the current state otherwise (NewtonParams::chord_rate).
    Outcome run(const RunControl* control, Eval& cur) {
        bool factored = false;  // a factorisation of this finish to step with
        int chord = 0;          // steps since it was made
        for (int it = 0;; ++it) {
            if (!cur.finite) return Outcome::NonFinite;
            if (converged(cur)) return positive_definite() ? Outcome::Converged : Outcome::Saddle;
            if (it >= np_.max_solves) return Outcome::Fallback;
            if (control && control->checkpoint()) return Outcome::Stopped;
            if (!factored) {
                if (!factor_model()) return Outcome::Fallback;
                factored = true;
                chord = 0;
            }
            VecX dr;
            double dg = 0, ds = 0;
            const double merit0 = cur.merit;
            const int contacts0 = cur.n_contacts;
            const bool ok = solve_step(cur, dr, dg, ds) && line_search(cur, dr, dg, ds);
            if (!ok) {
                if (chord == 0) return Outcome::Fallback;  // a fresh factorisation failed
                factored = false;                          // a stale one: refactorise here
                continue;
            }
            ++chord;
            if (!(cur.merit <= np_.chord_rate * np_.chord_rate * merit0) ||
                cur.n_contacts != contacts0)
                factored = false;
        }
    }

    // The Hessian at the current state, factorised: positive definite (particle block and the
    // Schur complement of the box block)?
    bool positive_definite() {
        const ContactList contacts = model_.contacts(c_);
        ensure_order(contacts);
        HessianOptions exact = opt_;
        exact.rattler_model = false;
        const Hessian h = assemble_hessian(c_, contacts, model_.potential(), exact);
        if (h.particle_dofs() == 0) return false;
        if (!cache_.exact.factorize(h.particles, st_)) return false;
        if (h.box_dofs() == 0) return true;
        Eigen::MatrixXd schur;
        return schur_positive(cache_.exact.ldlt, h, nullptr, schur);
    }

  private:
    // The dof order: computed on the contact graph at the hand-over, kept for the finish.
    void ensure_order(const ContactList& contacts) {
        if (opt_.rank.empty()) opt_.rank = cache_.order(c_.size(), contacts);
    }

    static bool schur_positive(const Ldlt& ldlt, const Hessian& h, Eigen::MatrixXd* y,
                               Eigen::MatrixXd& schur) {
        const Eigen::MatrixXd yy = ldlt.solve(h.mixed);
        schur = h.box - h.mixed.transpose() * yy;
        if (y) *y = yy;
        Eigen::LLT<Eigen::MatrixXd> llt(schur);
        return llt.info() == Eigen::Success;
    }

    // Assembles and factorises the Newton model at the current state.
    bool factor_model() {
        const ContactList contacts = model_.contacts(c_);
        ensure_order(contacts);
        HessianOptions model = opt_;
        model.rattler_model = true;
        h_ = assemble_hessian(c_, contacts, model_.potential(), model);
        if (h_.particle_dofs() == 0) return false;
        if (!cache_.model.factorize(h_.particles, st_)) return false;
        if (h_.box_dofs() > 0 && !schur_positive(cache_.model.ldlt, h_, &y_, schur_)) return false;
        return true;
    }

    // The step (dr: 2N lab displacements; dg, ds: box strain and scale increments) of the last
    // factorisation for the current forces.
    bool solve_step(const Eval& cur, VecX& dr, double& dg, double& ds) {
        const Hessian& h = h_;
        const int n = c_.size();
        const int k = h.box_dofs();
        VecX grad(h.particle_dofs());
        for (int j = 0; j < n; ++j)
            if (h.dof[j] >= 0) grad.segment<2>(h.dof[j]) = -cur.f.col(j);
        const VecX z = cache_.model.ldlt.solve(grad);
        ++st_.solves;
        VecX dp = -z;
        VecX db = VecX::Zero(k);
        if (k > 0) {
            VecX gb(k);
            if (h.shear_col >= 0) gb[h.shear_col] = cur.grad_g;
            if (h.dilation_col >= 0) gb[h.dilation_col] = cur.grad_s;
            db = -schur_.llt().solve(gb - h.mixed.transpose() * z);
            dp -= y_ * db;
        }
        dr = VecX::Zero(2 * n);
        for (int j = 0; j < n; ++j)
            if (h.dof[j] >= 0) dr.segment<2>(2 * j) = dp.segment<2>(h.dof[j]);
        // No net translation (the pinned disk fixes it arbitrarily): FIRE keeps the centre of
        // mass where it is (sum F = 0), and so the two land on the same positions.
        Eigen::Map<Positions> d(dr.data(), 2, n);
        const Vec2 mean = d.rowwise().sum() / n;
        d.colwise() -= mean;
        double max2 = 0;
        for (int j = 0; j < n; ++j) max2 = std::max(max2, dr.segment<2>(2 * j).squaredNorm());
        dg = h.shear_col >= 0 ? db[h.shear_col] : 0.0;
        ds = h.dilation_col >= 0 ? db[h.dilation_col] : 0.0;
        if (!dr.allFinite() || !std::isfinite(dg) || !std::isfinite(ds)) return false;
        if (max2 > np_.max_step * np_.max_step) return false;
        if (std::abs(dg) > np_.max_box_step || std::abs(ds) > np_.max_box_step) return false;
        return true;
    }

    void apply(const VecX& dr, double dg, double ds, double a) {
        c_.positions += a * Eigen::Map<const Positions>(dr.data(), 2, c_.size());
        if (box_.shear) c_.box.shear_affine(c_.positions, a * dg);
        if (box_.pressure) c_.box.scale_affine(c_.positions, 1.0 + a * ds);
    }

    // Backtracking from the full step; a trial is accepted when the objective does not rise
    // beyond round-off and |F| falls (or the number of contacts changed). Restores the start
    // state if none is.
    bool line_search(Eval& cur, const VecX& dr, double dg, double ds) {
        const Positions p0 = c_.positions;
        const Images i0 = c_.images;
        const Box b0 = c_.box;
        const long builds0 = model_.neighbor_list().builds();
        // Round-off of the energy sum (every term is positive) and of P0 A.
        const double tol = 1e-13 * std::abs(cur.objective);
        double a = 1.0;
        for (int t = 0; t < np_.line_search; ++t, a *= 0.5) {
            apply(dr, dg, ds, a);
            Eval trial = eval();
            // |F| may rise when the step makes or breaks a contact (the model knew only the
            // old network); the next iteration then solves on the new one.
            if (trial.finite && trial.objective <= cur.objective + tol &&
                (trial.merit < cur.merit || trial.n_contacts != cur.n_contacts)) {
                cur = std::move(trial);
                return true;
            }
            c_.positions = p0;
            c_.images = i0;
            c_.box = b0;
            // A rebuild may have wrapped the positions just restored: rebuild from them.
            if (model_.neighbor_list().builds() != builds0) model_.neighbor_list().invalidate();
        }
        cur = eval();
        return false;
    }

    Configuration& c_;
    EnergyModel& model_;
    const FireParams& fp_;
    const NewtonParams& np_;
    BoxDofs box_;
    NewtonStats& st_;
    NewtonCache::Impl& cache_;
    HessianOptions opt_;
    Hessian h_;  // the Newton model of the last factorisation
    Eigen::MatrixXd y_, schur_;
};

}  // namespace

bool hessian_positive_definite(const Configuration& c, EnergyModel& model, const BoxDofs& box) {
    NewtonStats st;
    const FireParams fp;
    const NewtonParams np;
    NewtonCache cache;
    Configuration w = c;  // the finisher's state; the check itself only reads it
    Finisher fin(w, model, fp, np, box, st, cache.impl());
    return fin.positive_definite();
}

MinimizeResult minimize(Configuration& c, EnergyModel& model, const MinimizeSettings& settings) {
    const NewtonParams& newton = settings.newton;
    if (!newton.enabled) return minimize_fire(c, model, settings);
    throw_if_problems(newton.problems(), "minimize");
    NewtonStats st;
    NewtonCache local;
    NewtonCache::Impl& kept = settings.cache ? settings.cache->impl() : local.impl();
    long iterations = 0, builds = 0;
    double handover = newton.switch_tol;
    bool fire_only = false;
    FireState fs;
    for (int attempt = 0;; ++attempt) {
        const double h = fire_only || attempt > newton.max_fallbacks ? 0.0 : handover;
        MinimizeResult fr = minimize_fire_handover(c, model, settings, h, &fs);
        iterations += fr.iterations;
        builds += fr.list_builds;
        if (!fr.handed_over) {
            fr.iterations = iterations;
            fr.list_builds = builds;
            fr.newton_stats = st;
            return fr;
        }
        // FIRE's state at the hand-over, neighbour list included: a finish that gives up
        // restores it, and FIRE goes on exactly as FIRE alone would have.
        const Configuration saved = c;
        const EnergyModel saved_model = model;
        const long b0 = model.neighbor_list().builds();
        const auto t0 = Clock::now();
        Outcome o;
        Eval e;
        {
            Finisher fin(c, model, settings.fire, newton, settings.box, st, kept);
            e = fin.eval();
            o = fin.run(settings.control, e);
        }
        st.seconds += since(t0);
        builds += model.neighbor_list().builds() - b0;
        if (o == Outcome::Converged || o == Outcome::Stopped || o == Outcome::NonFinite) {
            MinimizeResult out;
            out.reason = o == Outcome::Converged ? StopReason::Converged
                                                 : (o == Outcome::Stopped ? StopReason::Stopped
                                                                          : StopReason::NonFinite);
            out.iterations = iterations;
            out.mean_force = e.mean;
            out.energy = e.energy;
            out.stress = e.stress;
            out.list_builds = builds;
            out.newton = o == Outcome::Converged;
            out.newton_stats = st;
            return out;
        }
        ++st.fallbacks;
        c = saved;
        model = saved_model;
        if (o == Outcome::Saddle) fire_only = true;  // FIRE alone from here
        handover *= 1e-2;
    }
}

}  // namespace jam
