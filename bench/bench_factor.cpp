// Benchmark of the sparse factorisations the Newton finish (engine/newton.hpp) could use, on
// the Newton model of a relaxed packing (N disks, default 1156, at phi = 0.85 and 0.90, FIRE to
// 1e-14):
//   - the fill-reducing order jamscope computes (AMD on the contact graph) and the factor's fill;
//   - Eigen's SimplicialLDLT and SimplicialLLT in that order (the finish uses SimplicialLDLT);
//   - when built with CHOLMOD (libsuitesparse-dev present at configure time, not a dependency of
//     jamscope): its simplicial LDL' and its supernodal LL' (which calls BLAS) in natural order
//     (the same AMD dofs) and with its own AMD.
// Best of 10 factorisations each (numeric only; the symbolic analysis timed apart), one core.
//   bench_factor [--n N] [--seed S]
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <functional>

#include "bench/bench_clock.hpp"
#include "engine/fire.hpp"
#include "engine/hessian.hpp"
#include "engine/measure.hpp"

#if JAM_BENCH_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

using namespace jam;
using Clock = std::chrono::steady_clock;
using SpMat = Eigen::SparseMatrix<double>;

namespace {

double best_ms(int reps, const std::function<void()>& f) {
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return 1e3 * best;
}

template <class Solver>
void row(const char* name, Solver& s, const SpMat& a) {
    const double ta = best_ms(3, [&] { s.analyzePattern(a); });
    const double tf = best_ms(10, [&] { s.factorize(a); });
    std::printf("  %-44s analyse %7.3f ms, factorise %7.3f ms%s\n", name, ta, tf,
                s.info() == Eigen::Success ? "" : "  (FAILED)");
}

#if JAM_BENCH_HAVE_CHOLMOD
template <class Solver>
void cholmod_row(const char* name, int ordering, const SpMat& a) {
    Solver s;
    s.cholmod().nmethods = 1;
    s.cholmod().method[0].ordering = ordering;
    row(name, s, a);
}
#endif

}  // namespace

int main(int argc, char** argv) {
    int n = 1156;
    std::uint64_t seed = 1;
    if (!bench::parse_n_seed(argc, argv, "bench_factor [--n N] [--seed S]", n, seed)) return 2;
    for (double phi : {0.85, 0.90}) {
        Configuration c = random_packing({.n = n, .phi = phi, .seed = seed});
        EnergyModel model;
        minimize_fire(c, model, {});
        const ContactList contacts = model.contacts(c);
        HessianOptions o;
        o.rattler_model = true;  // the Newton model the finish factorises
        o.lower_only = true;
        const double t_order = best_ms(3, [&] { o.rank = contact_graph_order(n, contacts); });
        const double t_asm = best_ms(3, [&] { assemble_hessian(c, contacts, model.potential(), o); });
        const SpMat a = assemble_hessian(c, contacts, model.potential(), o).particles;
        Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
        ldlt.compute(a);
        std::printf(
            "N = %d, phi = %.2f: %ld dofs, %ld nonzeros (lower), factor %ld nonzeros; AMD order "
            "%.3f ms, assembly %.3f ms\n",
            n, phi, static_cast<long>(a.rows()), static_cast<long>(a.nonZeros()),
            static_cast<long>(ldlt.matrixL().nestedExpression().nonZeros()), t_order, t_asm);
        row("Eigen SimplicialLDLT (the finish's)", ldlt, a);
        Eigen::SimplicialLLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> llt;
        row("Eigen SimplicialLLT", llt, a);
#if JAM_BENCH_HAVE_CHOLMOD
        using Simp = Eigen::CholmodSimplicialLDLT<SpMat, Eigen::Lower>;
        using Super = Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower>;
        cholmod_row<Simp>("CHOLMOD simplicial LDL' (natural)", CHOLMOD_NATURAL, a);
        cholmod_row<Simp>("CHOLMOD simplicial LDL' (its AMD)", CHOLMOD_AMD, a);
        cholmod_row<Super>("CHOLMOD supernodal LL' (natural)", CHOLMOD_NATURAL, a);
        cholmod_row<Super>("CHOLMOD supernodal LL' (its AMD)", CHOLMOD_AMD, a);
#else
        std::printf("  (CHOLMOD rows: configure with libsuitesparse-dev installed)\n");
#endif
        std::fflush(stdout);
    }
    return 0;
}
