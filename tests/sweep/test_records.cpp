// The sweep's record tables (sweep/records.hpp): the CSV files keep their
// columns, and what is written reads back to the same values and the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/csv_table.hpp"
#include "engine/errors.hpp"
#include "engine/protocols/shear_record.hpp"
#include "sweep/records.hpp"

namespace jam::sweep {
namespace {

ShearRecord sample_record(int k) {
    ShearRecord r;
    r.step = 40 + k;
    r.gamma = 0.1 / 3 + k;
    r.dgamma = 1e-7 / 7;
    r.sigma_xy = -2.0 / 3e5;
    r.pressure = 1.0 / 9e3;
    r.energy = 5e-17 / 3;
    r.phi = 0.8431234567891234;
    r.z = 4.0123456789;
    r.n_contacts = 1234 + k;
    r.n_rattlers = 17;
    r.contacts_made = 3;
    r.contacts_broken = 4;
    r.plastic = k % 2 == 1;
    r.iterations = 123456789012L;
    r.stop_reason = "converged";
    r.newton_solves = 6;
    return r;
}

bool same_field(const ShearRecord& a, const ShearRecord& b, const ShearRecordField& f) {
    return field_text(a, f) == field_text(b, f);  // precision 17: doubles exactly
}


// Two replicas, the second with two state points; values with all 17 digits.
std::vector<ReplicaResult> sample_results() {
    std::vector<ReplicaResult> out;
    for (int k = 0; k < 2; ++k) {
        ReplicaResult r;
        r.replica = 4 + k;
        r.seed_index = 2 + k;
        r.seed = 18446744073709551557ull - k;  // above 2^53: must not go through a double
        r.phi_max = k ? 1.2 : 0.8415;
        r.phi_j0 = 0.84 + 1.0 / 3e3 + k * 1e-4;
        r.failure = k ? "" : "training: something odd";
        for (int j = 0; j <= k; ++j) {
            StatePoint s;
            s.dphi = j ? 1e-2 : 1e-3;
            s.phi = r.phi_j0 + s.dphi;
            s.energy = 1e-9 / 7 * (j + 1), s.pressure = 2e-3 / 9, s.sigma_xy = -1e-7 / 3;
            s.z = 4.0 + 1.0 / 7, s.n_rattlers = 13 + j;
            s.g_hessian = 0.11 / 3, s.bulk_hessian = 0.5 / 7, s.g_slope = 0.0366;
            s.yield_stress = 1e-4 / 3;
            if (j) s.gamma_s = 0.015 / 7;  // the other stays NaN
            r.points.push_back(s);
        }
        out.push_back(r);
    }
    return out;
}

CsvTable parse(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return CsvTable::parse(in, name);
}

TEST(EnsembleTables, ReplicaCsvKeepsItsColumnsAndReadsBackToTheSameBytes) {
    const auto results = sample_results();
    std::ostringstream os;
    write_replica_csv(os, results);
    const std::string text = os.str();
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "replica,seed_index,seed,phi_max,phi_j0,dphi,phi,energy,pressure,sigma_xy,z,"
              "n_rattlers,g_hessian,bulk_hessian,g_slope,yield_stress,gamma_s,failure");
    EXPECT_NE(text.find(",18446744073709551557,"), std::string::npos);
    EXPECT_NE(text.find(",\"training: something odd\"\n"), std::string::npos);
    const std::vector<ReplicaResult> back = read_replica_table(parse(text, "replicas.csv"));
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].seed, results[0].seed);
    EXPECT_EQ(back[1].points.size(), 2u);
    EXPECT_EQ(back[0].failure, results[0].failure);
    EXPECT_TRUE(std::isnan(back[0].points[0].gamma_s));
    std::ostringstream again;
    write_replica_csv(again, back);
    EXPECT_EQ(again.str(), text);
}

TEST(EnsembleTables, AFailedReplicaKeepsItsRowWithItsFailure) {
    std::vector<ReplicaResult> rs = sample_results();
    ReplicaResult failed;
    failed.replica = 9, failed.seed_index = 7, failed.seed = 12345, failed.phi_max = 0.8397;
    failed.phi_j0 = NAN;
    failed.failure = "training: not jammed at phi_max";
    rs.insert(rs.begin() + 1, failed);
    std::ostringstream os;
    write_replica_csv(os, rs);
    const std::string text = os.str();
    EXPECT_NE(text.find("\n9,7,12345,0.8397,nan,,,,,,,,,,,,,\"training: not jammed at phi_max\"\n"),
              std::string::npos)
        << text;
    const std::vector<ReplicaResult> back = read_replica_table(parse(text, "replicas.csv"));
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[1].replica, 9);
    EXPECT_TRUE(back[1].points.empty());
    EXPECT_EQ(back[1].failure, failed.failure);
    std::ostringstream again;
    write_replica_csv(again, back);
    EXPECT_EQ(again.str(), text);
    // It averages into nothing: the aggregate is that of the other replicas.
    std::ostringstream a, b;
    write_aggregate_csv(a, aggregate(back));
    write_aggregate_csv(b, aggregate(sample_results()));
    EXPECT_EQ(a.str(), b.str());
}

TEST(EnsembleTables, AggregateCsvKeepsItsColumnsAndReadsBack) {
    const auto agg = aggregate(sample_results());
    ASSERT_EQ(agg.size(), 3u);  // (0.8415, 1e-3), (1.2, 1e-3), (1.2, 1e-2)
    EXPECT_EQ(agg[0].count, 1);
    EXPECT_TRUE(std::isnan(agg[0].pressure.err));  // one sample: no error estimate
    std::ostringstream os;
    write_aggregate_csv(os, agg);
    const std::string text = os.str();
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "phi_max,dphi,count,phi_j0,phi_j0_err,pressure,pressure_err,g_hessian,"
              "g_hessian_err,g_slope,g_slope_err,energy,energy_err,z,z_err,yield_stress,"
              "yield_stress_err,gamma_s,gamma_s_err");
    const std::vector<Aggregate> back = read_aggregate_table(parse(text, "aggregate.csv"));
    ASSERT_EQ(back.size(), agg.size());
    for (std::size_t k = 0; k < agg.size(); ++k) {
        EXPECT_EQ(back[k].count, agg[k].count);
        EXPECT_NEAR(back[k].energy.mean, agg[k].energy.mean, 1e-11 * agg[k].energy.mean);
        EXPECT_NEAR(back[k].phi.mean, agg[k].phi_j0.mean + agg[k].dphi, 1e-11);
    }
    std::ostringstream again;
    write_aggregate_csv(again, back);
    EXPECT_EQ(again.str(), text);
}

TEST(EnsembleTables, AggregateAveragesEachDeclaredSample) {
    std::vector<ReplicaResult> rs = sample_results();
    rs[0].phi_max = 1.2;  // both replicas at (1.2, 1e-3) now
    rs[0].points[0].pressure = 1.0, rs[1].points[0].pressure = 3.0;
    const auto agg = aggregate(rs);
    ASSERT_EQ(agg.size(), 2u);
    EXPECT_EQ(agg[0].count, 2);
    // Every estimate counts both samples, but gamma_s: NaN at dphi = 1e-3 (no crossover).
    for (const AggregateField& f : aggregate_fields())
        EXPECT_EQ((agg[0].*f.member).count, std::string(f.name) == "gamma_s" ? 0 : 2) << f.name;
    EXPECT_DOUBLE_EQ(agg[0].pressure.mean, 2.0);
    EXPECT_DOUBLE_EQ(agg[0].pressure.err, 1.0);  // s = sqrt(2), s / sqrt(2)
    EXPECT_DOUBLE_EQ(agg[0].phi_j0.mean, (rs[0].phi_j0 + rs[1].phi_j0) / 2);
}

TEST(EnsembleTables, ReadersNameTheFileAndEveryMissingColumn) {
    const CsvTable t = parse("replica,phi_max,dphi,phi,energy,pressure,z,g_hessian\n0,1.2,1e-3,"
                             "0.85,1,1,4,0.1\n",
                             "old/replicas.csv");
    try {
        read_replica_table(t);
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("old/replicas.csv"), std::string::npos) << m;
        EXPECT_NE(m.find("'phi_j0', 'yield_stress'"), std::string::npos) << m;
    }
    const CsvTable a = parse("phi_max,dphi,count,phi_j0\n1.2,1e-3,2,0.84\n", "aggregate.csv");
    try {
        read_aggregate_table(a);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'phi_j0_err', 'pressure'"), std::string::npos)
            << e.what();
    }
}

TEST(EnsembleTables, TrainingPhiJAndTimingTablesKeepTheirColumns) {
    std::vector<ReplicaResult> rs = sample_results();
    rs[1].training_curve = {{0.84, 1e-9, 1e-4, 1e-6, 123, true}};
    rs[1].phij_gamma = {{0.01, 0.8431}};
    rs[1].seconds = 12.345678;
    auto text = [&](auto writer) {
        std::ostringstream os;
        writer(os, rs);
        return os.str();
    };
    EXPECT_EQ(text(write_training_csv),
              "replica,phi_max,phi,energy,pressure,sigma_xy,iterations,compressing\n"
              "5,1.2,0.83999999999999997,1.0000000000000001e-09,0.0001,9.9999999999999995e-07,"
              "123,1\n");
    const std::string phij = text(write_phij_csv);
    EXPECT_EQ(phij.substr(0, phij.find('\n')), "replica,phi_max,phi_j0,gamma,phi_j");
    const CsvTable pj = parse(phij, "phij.csv");
    ASSERT_EQ(pj.rows(), 1u);
    EXPECT_EQ(pj.col("phi_j0")[0], rs[1].phi_j0);
    EXPECT_EQ(pj.col("phi_j")[0], 0.8431);
    EXPECT_EQ(text(write_timing_csv),
              "replica,phi_max,seed_index,seconds,stopped,failure\n"
              "4,0.8415,2,0,0,\"training: something odd\"\n"
              "5,1.2,3,12.35,0,\"\"\n");
}

TEST(EnsembleTables, ShearCsvKeepsItsColumnsAndRoundTrips) {
    ReplicaResult rr;
    rr.replica = 3;
    rr.phi_max = 1.2;
    rr.phi_j0 = 0.84;
    StatePoint sp;
    sp.dphi = 1e-3;
    sp.shear = {sample_record(0), sample_record(1)};
    rr.points = {sp};
    rr.np_shear = {sample_record(2)};
    std::stringstream os;
    write_shear_csv(os, {rr});
    const std::string text = os.str();
    // The file format: these columns, in this order (scripts and old sweeps depend on it).
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "replica,phi_max,phi_j0,dphi,step,gamma,dgamma,sigma_xy,pressure,energy,phi,z,"
              "n_contacts,n_rattlers,contacts_made,contacts_broken,plastic,iterations,"
              "stop_reason");
    const CsvTable t = CsvTable::parse(os, "shear.csv");
    ASSERT_EQ(t.rows(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        ShearRecord back;
        for (const ShearRecordField& f : shear_record_fields())
            if (f.in_csv) set_field_from_text(back, f, t.text(f.name)[i]);
        for (const ShearRecordField& f : shear_record_fields()) {
            if (f.in_csv) {
                EXPECT_TRUE(same_field(back, rr.points[0].shear[i], f)) << f.name;
            }
        }
    }
    std::stringstream np;
    write_np_shear_csv(np, {rr});
    const std::string np_text = np.str();
    EXPECT_EQ(np_text.substr(0, np_text.find('\n')),
              "replica,phi_max,phi_j0,step,gamma,phi,pressure,sigma_xy,energy,z,iterations");
    const CsvTable n = CsvTable::parse(np, "np_shear.csv");
    ASSERT_EQ(n.rows(), 1u);
    EXPECT_EQ(n.col("sigma_xy")[0], rr.np_shear[0].sigma_xy);
    EXPECT_EQ(n.col("iterations")[0], double(rr.np_shear[0].iterations));
}

}  // namespace
}  // namespace jam::sweep
