// The records of an ensemble sweep, each declared once as a table of fields: its name (the CSV
// column, the JSON key unless it says otherwise), its member (whose type is its wire type), its
// CSV format. The tables drive the sweep's CSV writers and readers here, the replica codec
// (sweep/replica_codec.cpp: the wire order is the table order) and the console's JSON report
// (tui/commands/sweep.cpp):
//   replica_fields()        ReplicaResult: replicas.csv's leading and trailing columns, timing.csv
//   state_point_fields()    StatePoint: a row of replicas.csv per state point
//   training_point_fields() TrainingPoint: training.csv
//   phij_record_fields()    PhiJRecord: phij.csv
//   aggregate_key_fields(), aggregate_fields()   Aggregate: aggregate.csv, the JSON report
// The shear records (shear.csv, np_shear.csv) have theirs in shear_record_fields()
// (shear_record.hpp). A new per-state quantity is a member and one entry here.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/csv_table.hpp"
#include "sweep/ensemble.hpp"

namespace jam::sweep {

// One field of a record type R.
template <class R>
struct RecordField {
    using Member = std::variant<int R::*, long R::*, std::uint64_t R::*, double R::*, bool R::*,
                                std::string R::*>;
    enum View : unsigned {
        kCsv = 1,       // a column of the record's table (replicas.csv for ReplicaResult: leading)
        kCsvLast = 2,   // ReplicaResult: a column of replicas.csv after the state point's
        kWire = 4,      // travels in the replica codec (and a sweep's saved progress)
        kRequired = 8,  // the table readers need the column (older tables may lack the others)
        kFromObservable = 16,  // StatePoint: measured, the observable of the same name
    };
    const char* name;
    Member member;
    unsigned views = kCsv | kWire;
    int precision = 0;      // significant digits of a double in CSV (0: the table's)
    bool quoted = false;    // CSV text in double quotes
    const char* json = nullptr;  // key in the console's JSON report (nullptr: not in it)
    bool has(View v) const { return (views & v) != 0; }
};

using ReplicaField = RecordField<ReplicaResult>;
using StatePointField = RecordField<StatePoint>;
using TrainingPointField = RecordField<TrainingPoint>;
using PhiJRecordField = RecordField<PhiJRecord>;
using AggregateKeyField = RecordField<Aggregate>;

const std::vector<ReplicaField>& replica_fields();
const std::vector<StatePointField>& state_point_fields();
const std::vector<TrainingPointField>& training_point_fields();
const std::vector<PhiJRecordField>& phij_record_fields();
// phi_max, dphi, count: the columns that name an aggregate.
const std::vector<AggregateKeyField>& aggregate_key_fields();

// The field called `name`; JAM_ASSERT if there is none.
const ReplicaField& replica_field(std::string_view name);
const StatePointField& state_point_field(std::string_view name);

// Calls fn(value) with a reference to the field's member of r (const for a const record).
template <class Record, class R, class Fn>
void visit_record(Record& r, const RecordField<R>& f, Fn&& fn) {
    std::visit([&](auto m) { fn(r.*m); }, f.member);
}

// One estimate of Aggregate: aggregate() averages `sample` (of each replica or of each state
// point) over the seeds; aggregate.csv has the columns NAME and NAME_err.
struct AggregateField {
    const char* name;
    Estimate Aggregate::*member;
    std::variant<double ReplicaResult::*, double StatePoint::*> sample;
    bool in_csv = true;
    bool required = false;       // the aggregate.csv reader needs NAME and NAME_err
    const char* json = nullptr;  // key in the console's JSON report (and KEY_err)
};
const std::vector<AggregateField>& aggregate_fields();

// CSV tables (header line first) to any stream: one row per state point of each replica (and
// one with empty state-point cells for a replica that failed before its first state point),
// one row per aggregate; the shear records of every state point; phi_J(gamma); the training
// curves; the constant-pressure records; the wall time of each replica.
void write_replica_csv(std::ostream& os, const std::vector<ReplicaResult>& results);
void write_aggregate_csv(std::ostream& os, const std::vector<Aggregate>& agg);
void write_shear_csv(std::ostream& os, const std::vector<ReplicaResult>& results);
void write_phij_csv(std::ostream& os, const std::vector<ReplicaResult>& results);
void write_training_csv(std::ostream& os, const std::vector<ReplicaResult>& results);
void write_np_shear_csv(std::ostream& os, const std::vector<ReplicaResult>& results);
void write_timing_csv(std::ostream& os, const std::vector<ReplicaResult>& results);

// replicas.csv (or partial.csv) read back: the rows of each replica (consecutive rows with the
// same replica index and phi_MAX) as one result with its state points (a replica that failed
// before its first state point has a row without dphi and comes back without points). Columns the table lacks
// keep their defaults, except the kRequired ones: InputError naming the file and every absent
// column. No shear records, training curve or phi_J(gamma) (those are other tables).
std::vector<ReplicaResult> read_replica_table(const CsvTable& replicas);
// aggregate.csv read back (phi = phi_J0 + dphi, with phi_J0's error: the file has no phi); the
// estimates the file lacks are NaN. InputError naming the file and the absent required columns.
std::vector<Aggregate> read_aggregate_table(const CsvTable& aggregate);

}  // namespace jam::sweep
