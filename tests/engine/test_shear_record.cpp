// The shear record's field table: record_of fills every observable from the frame, the sweep's
// shear CSV keeps its columns and reads back exactly through the table and the one CSV reader.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/csv_table.hpp"
#include "engine/errors.hpp"
#include "engine/protocols/ensemble_tables.hpp"
#include "engine/protocols/shear_record.hpp"

namespace jam {
namespace {

// A record with a distinct, awkward value in every field.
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

TEST(ShearRecordTable, NamesAreUniqueAndLookedUp) {
    const auto& t = shear_record_fields();
    for (size_t i = 0; i < t.size(); ++i) {
        EXPECT_EQ(&shear_record_field(t[i].name), &t[i]);
        for (size_t j = 0; j < i; ++j) EXPECT_STRNE(t[i].name, t[j].name);
    }
}

// The record's fields are the step, then the table's kRecord entries in its order.
TEST(ShearRecordTable, FieldsAreTheStepAndTheObservableTablesRecordEntries) {
    std::vector<std::string> want = {"step"}, csv = {"step"}, got, got_csv;
    for (const ObservableField& o : observable_fields()) {
        if (o.views & ObservableField::kRecord) want.push_back(o.name);
        if (o.views & ObservableField::kShearCsv) {
            EXPECT_TRUE(o.views & ObservableField::kRecord) << o.name;
            csv.push_back(o.name);
        }
    }
    for (const ShearRecordField& f : shear_record_fields()) {
        got.push_back(f.name);
        if (f.in_csv) got_csv.push_back(f.name);
    }
    EXPECT_EQ(got, want);
    EXPECT_EQ(got_csv, csv);
}

TEST(ShearRecordTable, RecordOfFillsEveryObservableFromTheFrame) {
    Frame f;
    f.obs.gamma = 0.25;
    f.obs.sigma_xy = 1e-4;
    f.obs.pressure = 2e-3;
    f.obs.energy = 3e-7;
    f.obs.phi = 0.85;
    f.obs.z = 4.1;
    f.obs.n_contacts = 500;
    f.obs.n_rattlers = 12;
    f.obs.dgamma = 2e-5;  // the protocol's increment wins
    f.obs.contacts_made = 7;
    f.obs.contacts_broken = 8;
    f.obs.plastic = true;
    f.obs.iterations = 999;
    f.obs.stop_reason = "force";
    f.obs.newton_solves = 3;
    const ShearRecord r = record_of(f, 1e-5, 42);
    EXPECT_EQ(r.step, 42);
    EXPECT_EQ(r.dgamma, 1e-5);
    EXPECT_EQ(r.gamma, 0.25);
    EXPECT_EQ(r.sigma_xy, 1e-4);
    EXPECT_EQ(r.pressure, 2e-3);
    EXPECT_EQ(r.energy, 3e-7);
    EXPECT_EQ(r.phi, 0.85);
    EXPECT_EQ(r.z, 4.1);
    EXPECT_EQ(r.n_contacts, 500);
    EXPECT_EQ(r.n_rattlers, 12);
    EXPECT_EQ(r.contacts_made, 7);
    EXPECT_EQ(r.contacts_broken, 8);
    EXPECT_TRUE(r.plastic);
    EXPECT_EQ(r.iterations, 999);
    EXPECT_EQ(r.stop_reason, "force");
    EXPECT_EQ(r.newton_solves, 3);
}

TEST(ShearRecordTable, ShearCsvKeepsItsColumnsAndRoundTrips) {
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

TEST(ShearRecordTable, TextOfTheWrongTypeIsRefusedNamingTheField) {
    ShearRecord r;
    try {
        set_field_from_text(r, shear_record_field("n_contacts"), "12x");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'n_contacts'"), std::string::npos) << e.what();
    }
    set_field_from_text(r, shear_record_field("pressure"), "nan");
    EXPECT_TRUE(std::isnan(r.pressure));
}

}  // namespace
}  // namespace jam
