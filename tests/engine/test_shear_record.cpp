// The shear record's field table: record_of fills every observable from the frame, the sweep's
// shear CSV keeps its columns and reads back exactly through the table and the one CSV reader.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/csv_table.hpp"
#include "engine/errors.hpp"
#include "engine/protocols/shear_record.hpp"

namespace jam {
namespace {

// A record with a distinct, awkward value in every field.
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
