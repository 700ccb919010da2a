// Where an AQS run's FIRE iterations go near jamming, and what each way of saving them buys.
// One trajectory, FIRE alone's, on the paper's schedule from a trained state at
// phi_J0 + dphi; at every step, from that step's start state (the previous FIRE minimum after
// the affine strain increment):
//   - FIRE alone, with the iteration at which its rms force first falls below each decade of
//     the contact-force scale f_c = 2 A P / (N_c <sigma>) (so the share of the iterations spent
//     on the last decades, the most a finish can save);
//   - the control: FIRE alone from the same start perturbed at round-off (its neighbour list
//     built after the increment, so the forces sum in another order);
//   - FIRE then Newton (engine/newton.hpp, hand-over --switch) from the same start;
//   - FIRE from the linear-response prediction (the previous minimum moved by the non-affine
//     field H^-1 Xi dgamma of its Hessian, then the affine increment), from the same start.
// For each way: FIRE iterations, Newton solves, CPU time, and how many steps end on another
// minimum than FIRE alone's: sigma_xy more than 1e-9 apart relative to max(P, |sigma_xy|) (the
// criterion the Newton finish is held to; the scale is the plastic-event test's, as sigma_xy itself
// is ~1e-9 P at the first strain points) and more than 1e-6 apart (another minimum); and the
// largest displacement of a non-rattler beyond a common translation. (A control of FIRE alone to
// 1e-15 is left out: near jamming it stalls at round-off, about 1e6 iterations a step.)
//   bench_aqs_budget [--state CKPT] [--phimax X] [--n N] [--seed S] [--dphi D] [--steps K]
//                    [--switch X] [--max-step X]
// --state: a phi_J0 state (`repro_sweep --states`, or the console's `save` after `train`); without
// it a packing is trained to --phimax (default 1.2) first. --switch and --max-step set the Newton
// finish's hand-over tolerance and largest particle step (NewtonParams).
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_clock.hpp"
#include "engine/hessian.hpp"
#include "storage/checkpoint.hpp"
#include "engine/newton.hpp"
#include "engine/observables.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/training.hpp"

using namespace jam;

namespace {

constexpr int kDecades = 9;  // rms |f| / f_c below 1e-3 ... 1e-11

struct Way {
    const char* name;
    long iterations = 0, solves = 0, fallbacks = 0, apart_1e9 = 0, apart_1e6 = 0;
    double cpu = 0, worst_dx = 0;
};

double contact_force_scale(const Configuration& c, EnergyModel& model, double pressure) {
    const ContactList contacts = model.contacts(c);
    if (contacts.empty() || !(pressure > 0)) return 0;
    return 2.0 * c.box.area() * pressure / (contacts.size() * c.diameters.mean());
}

// Largest displacement of a non-rattler of `a` between a and b, beyond a common translation.
double backbone_distance(const Configuration& a, const Configuration& b, EnergyModel& model) {
    Positions d(2, a.size());
    for (int j = 0; j < a.size(); ++j)
        d.col(j) = a.box.minimum_image(Vec2(a.positions.col(j) - b.positions.col(j)));
    const Vec2 mean = d.rowwise().mean();
    d.colwise() -= mean;
    const std::vector<bool> rattler = find_rattlers(a.size(), model.contacts(a));
    double worst = 0;
    for (int j = 0; j < a.size(); ++j)
        if (!rattler[j]) worst = std::max(worst, d.col(j).cwiseAbs().maxCoeff());
    return worst;
}

// The previous minimum c moved by the non-affine linear response to a strain increment dg at
// fixed box strain (H dr = -Xi dg on the backbone, translations removed), before the affine
// increment is applied. False when the Hessian is not positive definite.
bool linear_response_start(Configuration& c, EnergyModel& model, double dg) {
    const ContactList contacts = model.contacts(c);
    HessianOptions o;
    o.shear = true;
    o.rank = contact_graph_order(c.size(), contacts);
    const Hessian h = assemble_hessian(c, contacts, model.potential(), o);
    if (h.particle_dofs() == 0) return false;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
        ldlt(h.particles);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return false;
    const Eigen::VectorXd u = ldlt.solve(Eigen::VectorXd(-h.mixed.col(h.shear_col) * dg));
    Positions d = Positions::Zero(2, c.size());
    for (int j = 0; j < c.size(); ++j)
        if (h.dof[j] >= 0) d.col(j) = u.segment<2>(h.dof[j]);
    const Vec2 mean = d.rowwise().mean();
    d.colwise() -= mean;
    c.positions += d;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines as they come
    std::string state;
    double phimax = 1.2, dphi = 1e-3, switch_tol = 0, max_step = 0;
    int n = 1156, steps = 150;
    std::uint64_t seed = 1;
    for (int i = 1; i < argc; ++i) {
        const bool v = i + 1 < argc;
        if (!std::strcmp(argv[i], "--state") && v)
            state = argv[++i];
        else if (!std::strcmp(argv[i], "--phimax") && v)
            phimax = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--n") && v)
            n = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && v)
            seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--dphi") && v)
            dphi = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--steps") && v)
            steps = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--switch") && v)
            switch_tol = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--max-step") && v)
            max_step = std::atof(argv[++i]);
        else {
            std::fprintf(stderr,
                         "usage: bench_aqs_budget [--state CKPT] [--phimax X] [--n N] [--seed S] "
                         "[--dphi D] [--steps K] [--switch X] [--max-step X]\n");
            return 2;
        }
    }
    if (steps < 1) {
        std::fprintf(stderr, "bench_aqs_budget: --steps must be >= 1\n");
        return 2;
    }

    Configuration c;
    double phi_j0 = 0;
    ProtocolContext ctx;
    ctx.newton = NewtonParams::off();  // FIRE alone's trajectory, from training on
    if (!state.empty()) {
        try {
            io::Checkpoint ck = io::read_checkpoint(state);
            const auto it = ck.numbers.find("phi_j0");
            if (it == ck.numbers.end()) {
                std::fprintf(stderr, "bench_aqs_budget: %s holds no phi_j0 (not a trained state)\n",
                             state.c_str());
                return 2;
            }
            c = ck.config;
            phi_j0 = it->second;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "bench_aqs_budget: %s\n", e.what());
            return 2;
        }
    } else {
        RandomPackingParams rp;
        rp.n = n;
        rp.seed = seed;
        rp.phi = 0.8395;
        c = random_packing(rp);
        TrainingParams tp;
        tp.phi_max = phimax;
        const double t0 = bench::thread_cpu_seconds();
        const TrainingResult tr = train(c, tp, ctx);
        phi_j0 = tr.phi_j0;
        std::printf("trained N = %d, seed %llu, to phi_MAX = %.4f: phi_J0 = %.7f (%.1f s CPU)\n", n,
                    static_cast<unsigned long long>(seed), phimax, phi_j0,
                    bench::thread_cpu_seconds() - t0);
    }
    const MinimizeResult r0 = prepare_at_phi(c, phi_j0 + dphi, true, ctx);
    std::printf("N = %d at phi_J0 + %.0e = %.7f (P = %.3e); %d steps of the paper's schedule\n",
                c.size(), dphi, phi_j0 + dphi, pressure_from_stress(r0.stress), steps);

    ShearSchedule schedule;
    const std::vector<double> inc = schedule.increments();
    NewtonParams newton = NewtonParams::on();
    if (switch_tol > 0) newton.switch_tol = switch_tol;
    if (max_step > 0) newton.max_step = max_step;
    NewtonCache cache;
    EnergyModel side = ctx.model;  // the control's model (its own neighbour list)

    Way fire{"FIRE alone"}, ctl{"FIRE alone, start at round-off"}, fn{"FIRE then Newton"},
        lr{"FIRE from the linear response"};
    std::vector<double> at_decade(kDecades, 0.0);
    long plastic = 0;
    double prev_sxy = 0;
    const int total = std::min<int>(steps, static_cast<int>(inc.size()));
    for (int k = 0; k < total; ++k) {
        // Every way starts as aqs_shear's step does: the list built at the previous minimum, then
        // the increment, so FIRE then Newton follows FIRE alone's path bit for bit until it
        // hands over. The control's list is built after the increment instead: the same start
        // to round-off (the pair order differs), which shows how far FIRE alone's own result
        // moves under such a perturbation.
        ctx.model.neighbor_list().build(c);
        Configuration start_lr = c;
        EnergyModel lr_model = ctx.model;
        const bool predicted = linear_response_start(start_lr, lr_model, inc[k]);
        start_lr.box.shear_affine(start_lr.positions, inc[k]);
        EnergyModel fn_model = ctx.model;
        c.box.shear_affine(c.positions, inc[k]);
        Configuration start_fn = c;
        Configuration start_ctl = c;

        // FIRE alone: the trajectory, with its force decades.
        std::vector<double> rms_seen;  // per iteration
        auto observer = [&](long, double rms, double) {
            rms_seen.push_back(rms);
            return true;
        };
        double t0 = bench::thread_cpu_seconds();
        const MinimizeResult ra = minimize_fire(
            c, ctx.model, {.fire = ctx.fire, .observer = observer, .observe_every = 1});
        fire.cpu += bench::thread_cpu_seconds() - t0;
        fire.iterations += ra.iterations;
        const double fc = contact_force_scale(c, ctx.model, pressure_from_stress(ra.stress));
        for (int d = 0; d < kDecades; ++d) {
            const double level = fc * std::pow(10.0, -3 - d);
            long at = ra.iterations;
            for (size_t it = 0; it < rms_seen.size(); ++it)
                if (rms_seen[it] < level) {
                    at = static_cast<long>(it);
                    break;
                }
            at_decade[static_cast<size_t>(d)] += static_cast<double>(at);
        }
        const double sxy = ra.stress(0, 1);
        const double scale = std::max(pressure_from_stress(ra.stress), std::abs(sxy));
        const bool is_plastic = k > 0 && sxy - prev_sxy < -1e-3 * scale;
        plastic += is_plastic;
        prev_sxy = sxy;

        auto compare = [&](Way& w, const Configuration& end, const MinimizeResult& r) {
            const double ds = std::abs(r.stress(0, 1) - sxy) / scale;
            w.apart_1e9 += ds > 1e-9;
            w.apart_1e6 += ds > 1e-6;
            w.worst_dx = std::max(w.worst_dx, backbone_distance(c, end, ctx.model));
        };
        // The control: FIRE alone from the start perturbed at round-off.
        side.neighbor_list().build(start_ctl);
        t0 = bench::thread_cpu_seconds();
        const MinimizeResult rc = minimize_fire(start_ctl, side, {.fire = ctx.fire});
        ctl.cpu += bench::thread_cpu_seconds() - t0;
        ctl.iterations += rc.iterations;
        compare(ctl, start_ctl, rc);
        // FIRE then Newton from the same start.
        t0 = bench::thread_cpu_seconds();
        const MinimizeResult rn =
            minimize(start_fn, fn_model, {.fire = ctx.fire, .newton = newton, .cache = &cache});
        fn.cpu += bench::thread_cpu_seconds() - t0;
        fn.iterations += rn.iterations;
        fn.solves += rn.newton_stats.solves;
        fn.fallbacks += rn.newton_stats.fallbacks;
        compare(fn, start_fn, rn);
        // FIRE from the linear-response start (the prediction's factorisation timed apart: it
        // would be the previous step's Newton factorisation).
        if (predicted) {
            t0 = bench::thread_cpu_seconds();
            const MinimizeResult rl = minimize_fire(start_lr, lr_model, {.fire = ctx.fire});
            lr.cpu += bench::thread_cpu_seconds() - t0;
            lr.iterations += rl.iterations;
            compare(lr, start_lr, rl);
        } else {
            ++lr.fallbacks;
        }
        if ((k + 1) % 25 == 0 || k + 1 == total)
            std::printf(
                "  step %d/%d: %ld plastic steps; FIRE iterations so far: alone %ld, "
                "control %ld, then Newton %ld, from the linear response %ld\n",
                k + 1, total, plastic, fire.iterations, ctl.iterations, fn.iterations,
                lr.iterations);
    }

    std::printf(
        "\nFIRE alone, %d steps (%ld plastic): %ld iterations, %.0f a step; share of them "
        "spent before rms |f| < x f_c:\n ",
        total, plastic, fire.iterations, double(fire.iterations) / total);
    for (int d = 0; d < kDecades; ++d)
        std::printf(" 1e-%d: %.2f", 3 + d, at_decade[static_cast<size_t>(d)] / fire.iterations);
    std::printf("\n");
    for (const Way* w : {&fire, &ctl, &fn, &lr}) {
        std::printf(
            "%-30s %9ld FIRE iterations, %5ld Newton solves, %3ld fallbacks, %7.2f s CPU "
            "(%.2fx of FIRE alone); steps whose sigma_xy is more than 1e-9 / 1e-6 apart: "
            "%ld / %ld of %d (largest backbone displacement %.1e)\n",
            w->name, w->iterations, w->solves, w->fallbacks, w->cpu, w->cpu / fire.cpu,
            w->apart_1e9, w->apart_1e6, total, w->worst_dx);
    }
    return 0;
}
