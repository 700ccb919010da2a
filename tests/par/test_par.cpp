// Ensembles across MPI ranks equal the serial run; the replica codec round-trips exactly.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/errors.hpp"
#include "mpi/mpi_sweep.hpp"
#include "sweep/records.hpp"
#include "sweep/replica_codec.hpp"

using namespace jam;
using namespace jam::sweep;

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

TEST(ReplicaCodec, RoundTripsExactly) {
    SweepParams p;
    p.packing.n = 32;
    p.seeds = 1;
    p.phi_maxes = {0.88};
    p.dphis = {1e-2};
    p.do_shear = true;
    p.shear.schedule.gamma_max = 0.003;
    const ReplicaResult r = run_replica(p, sweep_replicas(p)[0], nullptr);
    ASSERT_FALSE(r.points.empty());
    const std::string bytes = sweep::encode(r);
    const ReplicaResult back = sweep::decode(bytes);
    EXPECT_EQ(sweep::encode(back), bytes);
    EXPECT_EQ(back.phi_j0, r.phi_j0);
    EXPECT_EQ(back.points[0].shear.size(), r.points[0].shear.size());
    EXPECT_THROW(sweep::decode(bytes.substr(0, bytes.size() / 2)), InputError);
    EXPECT_THROW(sweep::decode("garbage"), InputError);
}

// The records travel field by field in shear_record_fields() order, each as its member's type:
// the same bytes as the hand-written layout the codec had before the table (wire format "JAM2").
TEST(ReplicaCodec, ShearRecordsTravelThroughTheFieldTable) {
    ShearRecord k;
    k.step = 7, k.gamma = 0.1 / 3, k.dgamma = 1e-7 / 3, k.sigma_xy = -1e-5 / 7;
    k.pressure = 2e-3 / 9, k.energy = 1e-9 / 11, k.phi = 0.84312, k.z = 4.0625;
    k.n_contacts = 901, k.n_rattlers = 13, k.contacts_made = 2, k.contacts_broken = 5;
    k.plastic = true, k.iterations = 123456789012L, k.stop_reason = "converged";
    k.newton_solves = 4;
    std::string expect;
    auto put = [&](const auto& v) { expect.append(reinterpret_cast<const char*>(&v), sizeof v); };
    put(k.step), put(k.gamma), put(k.dgamma), put(k.sigma_xy), put(k.pressure);
    put(k.energy), put(k.phi), put(k.z), put(k.n_contacts), put(k.n_rattlers);
    put(k.contacts_made), put(k.contacts_broken), put(k.plastic), put(k.iterations);
    put(std::uint64_t(k.stop_reason.size())), expect += k.stop_reason;
    put(k.newton_solves);
    ReplicaResult r;
    StatePoint sp;
    sp.shear = {k};
    r.points = {sp};
    r.np_shear = {k, k};
    const std::string bytes = sweep::encode(r);
    EXPECT_NE(bytes.find(expect), std::string::npos);
    const ReplicaResult back = sweep::decode(bytes);
    ASSERT_EQ(back.points.size(), 1u);
    ASSERT_EQ(back.points[0].shear.size(), 1u);
    ASSERT_EQ(back.np_shear.size(), 2u);
    for (const ShearRecord* b : {&back.points[0].shear[0], &back.np_shear[1]})
        for (const ShearRecordField& f : shear_record_fields())
            EXPECT_EQ(field_text(*b, f), field_text(k, f)) << f.name;
}

// The replica's, the training point's and the state point's fields travel in their tables'
// order (records.hpp), each as its member's type: the layout of "JAM2" (a sweep's saved
// progress keeps these bytes).
TEST(ReplicaCodec, ReplicaAndStatePointTravelThroughTheFieldTables) {
    ReplicaResult r;
    r.replica = 5, r.seed_index = 3, r.seed = 0x0123456789abcdefull, r.phi_max = 1.2;
    r.phi_j0 = 0.8461, r.seconds = 12.5, r.stopped = true, r.failure = "training: x";
    r.training_curve = {{0.85, 1e-9, 1e-4, -1e-6, 77, true}};
    StatePoint s;
    s.dphi = 1e-3, s.phi = 0.8471, s.energy = 1e-9 / 3, s.pressure = 2e-4 / 3, s.sigma_xy = 1e-7;
    s.z = 4.1, s.n_rattlers = 9, s.g_hessian = 0.03, s.bulk_hessian = 0.4, s.g_slope = 0.031;
    s.yield_stress = 2e-5, s.gamma_s = 0.004;
    r.points = {s};
    r.phij_gamma = {{0.01, 0.8427}};
    std::string expect;
    auto put = [&](const auto& v) { expect.append(reinterpret_cast<const char*>(&v), sizeof v); };
    put(std::uint32_t(0x4A414D32));
    put(r.replica), put(r.seed_index), put(r.seed), put(r.phi_max), put(r.phi_j0);
    put(r.seconds), put(r.stopped), put(std::uint64_t(r.failure.size())), expect += r.failure;
    put(std::uint64_t(1));
    const TrainingPoint& t = r.training_curve[0];
    put(t.phi), put(t.energy), put(t.pressure), put(t.sigma_xy), put(t.iterations);
    put(t.compressing);
    put(std::uint64_t(1));
    put(s.dphi), put(s.phi), put(s.energy), put(s.pressure), put(s.sigma_xy), put(s.z);
    put(s.n_rattlers), put(s.g_hessian), put(s.bulk_hessian), put(s.g_slope);
    put(s.yield_stress), put(s.gamma_s), put(std::uint64_t(0));
    put(std::uint64_t(1)), put(0.01), put(0.8427);
    put(std::uint64_t(0));
    EXPECT_EQ(sweep::encode(r), expect);
    const ReplicaResult back = sweep::decode(expect);
    EXPECT_EQ(back.seed, r.seed);
    EXPECT_EQ(back.failure, r.failure);
    EXPECT_EQ(back.points[0].n_rattlers, 9);
    EXPECT_EQ(back.phij_gamma, r.phij_gamma);
}

TEST(MpiSweep, TwoRanksEqualSerial) {
    if (!par::MpiSession::compiled_with_mpi()) GTEST_SKIP() << "built without MPI";
    if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
    const auto base =
        std::filesystem::temp_directory_path() / ("jam_mpi_" + std::to_string(::getpid()));
    std::filesystem::remove_all(base);
    const std::string probe = JAM_SWEEP_PROBE;
    ASSERT_EQ(std::system((probe + " " + (base / "serial").string() + " > /dev/null").c_str()), 0);
    const std::string mpirun =
        // OpenMPI's dlopen'ed components leak by design; under the sanitizer build the ranks
        // run without leak detection (the serial probe above keeps it).
        "ASAN_OPTIONS=detect_leaks=0 "
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp "
        "OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo "
        "mpirun --oversubscribe -np 2 " +
        probe + " " + (base / "mpi").string() + " > " + (base / "mpirun.log").string() + " 2>&1";
    std::filesystem::create_directories(base);
    const int rc = std::system(mpirun.c_str());
    ASSERT_EQ(rc, 0) << slurp(base / "mpirun.log");
    for (const char* f : {"replicas.csv", "aggregate.csv", "shear.csv", "training.csv"}) {
        const std::string a = slurp(base / "serial" / f), b = slurp(base / "mpi" / f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_EQ(a, b) << f << " differs between serial and 2 ranks";
    }
    // Each rank wrote its own replica file.
    EXPECT_TRUE(std::filesystem::exists(base / "mpi" / "rank-0.csv"));
    EXPECT_TRUE(std::filesystem::exists(base / "mpi" / "rank-1.csv"));
    std::filesystem::remove_all(base);
}

}  // namespace
