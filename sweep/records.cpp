#include "sweep/records.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <type_traits>

#include "engine/errors.hpp"

namespace jam::sweep {

namespace {

using RF = ReplicaField;
using SF = StatePointField;
constexpr unsigned kAll = RF::kCsv | RF::kWire;

}  // namespace

const std::vector<ReplicaField>& replica_fields() {
    using R = ReplicaResult;
    static const std::vector<ReplicaField> t = {
        {"replica", &R::replica},
        {"seed_index", &R::seed_index},
        {"seed", &R::seed},
        {"phi_max", &R::phi_max, kAll | RF::kRequired},
        {"phi_j0", &R::phi_j0, kAll | RF::kRequired},
        {"seconds", &R::seconds, RF::kWire, 4},  // timing.csv only: runs differ in it
        {"stopped", &R::stopped, RF::kWire},
        {"failure", &R::failure, RF::kCsvLast | RF::kWire, 0, true},
    };
    return t;
}

const std::vector<StatePointField>& state_point_fields() {
    using S = StatePoint;
    constexpr unsigned kNeeded = kAll | SF::kRequired;
    constexpr unsigned kMeasured = kAll | SF::kFromObservable;
    static const std::vector<StatePointField> t = {
        {"dphi", &S::dphi, kNeeded},
        {"phi", &S::phi, kMeasured | SF::kRequired},
        {"energy", &S::energy, kMeasured | SF::kRequired},
        {"pressure", &S::pressure, kMeasured | SF::kRequired},
        {"sigma_xy", &S::sigma_xy, kMeasured},
        {"z", &S::z, kMeasured | SF::kRequired},
        {"n_rattlers", &S::n_rattlers, kMeasured},
        {"g_hessian", &S::g_hessian, kNeeded},
        {"bulk_hessian", &S::bulk_hessian},
        {"g_slope", &S::g_slope},
        {"yield_stress", &S::yield_stress, kNeeded},
        {"gamma_s", &S::gamma_s},  // NaN in a table older than the column
    };
    return t;
}

const std::vector<TrainingPointField>& training_point_fields() {
    using T = TrainingPoint;
    static const std::vector<TrainingPointField> t = {
        {"phi", &T::phi},           {"energy", &T::energy},         {"pressure", &T::pressure},
        {"sigma_xy", &T::sigma_xy}, {"iterations", &T::iterations}, {"compressing", &T::compressing},
    };
    return t;
}

const std::vector<PhiJRecordField>& phij_record_fields() {
    static const std::vector<PhiJRecordField> t = {{"gamma", &PhiJRecord::gamma},
                                                   {"phi_j", &PhiJRecord::phi_j}};
    return t;
}

const std::vector<AggregateKeyField>& aggregate_key_fields() {
    using A = Aggregate;
    constexpr unsigned kKey = AggregateKeyField::kCsv | AggregateKeyField::kRequired;
    static const std::vector<AggregateKeyField> t = {
        {"phi_max", &A::phi_max, kKey, 0, false, "phimax"},
        {"dphi", &A::dphi, kKey, 0, false, "dphi"},
        {"count", &A::count, kKey, 0, false, "count"},
    };
    return t;
}

const std::vector<AggregateField>& aggregate_fields() {
    using A = Aggregate;
    using R = ReplicaResult;
    using S = StatePoint;
    static const std::vector<AggregateField> t = {
        {"phi_j0", &A::phi_j0, &R::phi_j0, true, true, "phi_j0"},
        {"phi", &A::phi, &S::phi, false},  // aggregate.csv leaves it out: phi_j0 + dphi
        {"pressure", &A::pressure, &S::pressure, true, true, "pressure"},
        {"g_hessian", &A::g_hessian, &S::g_hessian, true, true, "g"},
        {"g_slope", &A::g_slope, &S::g_slope},
        {"energy", &A::energy, &S::energy, true, true},
        {"z", &A::z, &S::z, true, true, "z"},
        {"yield_stress", &A::yield_stress, &S::yield_stress, true, true, "yield_stress"},
        {"gamma_s", &A::gamma_s, &S::gamma_s},
    };
    return t;
}

namespace {

template <class R>
const RecordField<R>& field_named(const std::vector<RecordField<R>>& table, std::string_view name) {
    for (const RecordField<R>& f : table)
        if (name == f.name) return f;
    JAM_ASSERT(false, "sweep records: no field of that name in its table");
    return table.front();
}

// One cell: doubles at the stream's precision unless the field has its own, bool as 0/1.
template <class R>
void put(std::ostream& os, const R& r, const RecordField<R>& f) {
    visit_record(r, f, [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
            if (f.precision == 0) {
                os << v;
            } else {
                const std::streamsize before = os.precision(f.precision);
                os << v;
                os.precision(before);
            }
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (f.quoted)
                os << '"' << v << '"';
            else
                os << v;
        } else {
            os << v;
        }
    });
}

// The replica's columns that lead the rows of its other tables (replica_fields() names).
using Keys = std::vector<const char*>;
const Keys kShearKeys = {"replica", "phi_max", "phi_j0"};  // shear, phij, np_shear
const Keys kTrainingKeys = {"replica", "phi_max"};

void keys_header(std::ostream& os, const Keys& names) {
    for (const char* n : names) os << (n == names.front() ? "" : ",") << replica_field(n).name;
}
void put_keys(std::ostream& os, const ReplicaResult& r, const Keys& names) {
    for (const char* n : names) {
        if (n != names.front()) os << ',';
        put(os, r, replica_field(n));
    }
}

template <class R>
void header_of(std::ostream& os, const std::vector<RecordField<R>>& table, unsigned view,
               bool& first) {
    for (const RecordField<R>& f : table)
        if (f.has(static_cast<typename RecordField<R>::View>(view))) {
            os << (first ? "" : ",") << f.name;
            first = false;
        }
}

template <class R>
void row_of(std::ostream& os, const R& r, const std::vector<RecordField<R>>& table, unsigned view,
            bool& first) {
    for (const RecordField<R>& f : table)
        if (f.has(static_cast<typename RecordField<R>::View>(view))) {
            if (!first) os << ',';
            put(os, r, f);
            first = false;
        }
}

// A cell of the table read into the field's member (a column the table lacks leaves it).
template <class R>
void get(const CsvTable& t, std::size_t row, R& r, const RecordField<R>& f) {
    if (!t.has(f.name)) return;
    visit_record(r, f, [&](auto& v) {
        using T = std::decay_t<decltype(v)>;
        const double x = t.col(f.name)[row];
        if constexpr (std::is_same_v<T, double>) {
            v = x;
        } else if constexpr (std::is_same_v<T, std::string>) {
            v = t.text(f.name)[row];
        } else if constexpr (std::is_same_v<T, bool>) {
            v = std::isfinite(x) && x != 0;
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            // Seeds use all 64 bits: from the text (a double keeps 53).
            const std::string& s = t.text(f.name)[row];
            char* end = nullptr;
            const unsigned long long u = std::strtoull(s.c_str(), &end, 10);
            v = end != s.c_str() && *end == '\0' ? static_cast<T>(u) : T{0};
        } else {
            v = std::isfinite(x) ? static_cast<T>(x) : T{0};
        }
    });
}

template <class R>
void require_fields(const std::vector<RecordField<R>>& table, std::vector<std::string>& need) {
    for (const RecordField<R>& f : table)
        if (f.has(RecordField<R>::kRequired)) need.push_back(f.name);
}

bool same_bits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

const ReplicaField& replica_field(std::string_view name) {
    return field_named(replica_fields(), name);
}
const StatePointField& state_point_field(std::string_view name) {
    return field_named(state_point_fields(), name);
}

void write_replica_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    // No wall times here (timing.csv has them), so tables from different runs compare exactly.
    bool first = true;
    header_of(os, replica_fields(), RF::kCsv, first);
    header_of(os, state_point_fields(), SF::kCsv, first);
    header_of(os, replica_fields(), RF::kCsvLast, first);
    os << '\n' << std::setprecision(17);
    for (const ReplicaResult& r : results) {
        for (const StatePoint& s : r.points) {
            first = true;
            row_of(os, r, replica_fields(), RF::kCsv, first);
            row_of(os, s, state_point_fields(), SF::kCsv, first);
            row_of(os, r, replica_fields(), RF::kCsvLast, first);
            os << '\n';
        }
        // A replica that failed before its first state point still has its row: its fields and
        // its failure, the state point's cells empty (read back as a replica without points).
        if (r.points.empty() && !r.failure.empty()) {
            first = true;
            row_of(os, r, replica_fields(), RF::kCsv, first);
            for (const StatePointField& f : state_point_fields())
                if (f.has(SF::kCsv)) os << ',';
            row_of(os, r, replica_fields(), RF::kCsvLast, first);
            os << '\n';
        }
    }
}

void write_aggregate_csv(std::ostream& os, const std::vector<Aggregate>& agg) {
    bool first = true;
    header_of(os, aggregate_key_fields(), AggregateKeyField::kCsv, first);
    for (const AggregateField& f : aggregate_fields())
        if (f.in_csv) os << ',' << f.name << ',' << f.name << "_err";
    os << '\n' << std::setprecision(12);
    for (const Aggregate& a : agg) {
        first = true;
        row_of(os, a, aggregate_key_fields(), AggregateKeyField::kCsv, first);
        for (const AggregateField& f : aggregate_fields())
            if (f.in_csv) os << ',' << (a.*f.member).mean << ',' << (a.*f.member).err;
        os << '\n';
    }
}

void write_shear_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    keys_header(os, kShearKeys);
    os << ',' << state_point_field("dphi").name;
    for (const ShearRecordField& f : shear_record_fields())
        if (f.in_csv) os << ',' << f.name;
    os << '\n' << std::setprecision(17);
    for (const ReplicaResult& r : results)
        for (const StatePoint& s : r.points)
            for (const ShearRecord& k : s.shear) {
                put_keys(os, r, kShearKeys);
                os << ',';
                put(os, s, state_point_field("dphi"));
                for (const ShearRecordField& f : shear_record_fields())
                    if (f.in_csv) visit_field(k, f, [&](const auto& v) { os << ',' << v; });
                os << '\n';
            }
}

void write_phij_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    keys_header(os, kShearKeys);
    for (const PhiJRecordField& f : phij_record_fields()) os << ',' << f.name;
    os << '\n' << std::setprecision(17);
    for (const ReplicaResult& r : results)
        for (const PhiJRecord& q : r.phij_gamma) {
            put_keys(os, r, kShearKeys);
            bool first = false;
            row_of(os, q, phij_record_fields(), PhiJRecordField::kCsv, first);
            os << '\n';
        }
}

void write_training_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    keys_header(os, kTrainingKeys);
    for (const TrainingPointField& f : training_point_fields()) os << ',' << f.name;
    os << '\n' << std::setprecision(17);
    for (const ReplicaResult& r : results)
        for (const TrainingPoint& t : r.training_curve) {
            put_keys(os, r, kTrainingKeys);
            bool first = false;
            row_of(os, t, training_point_fields(), TrainingPointField::kCsv, first);
            os << '\n';
        }
}

void write_np_shear_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    static const char* const columns[] = {"step",     "gamma",  "phi", "pressure",
                                          "sigma_xy", "energy", "z",   "iterations"};
    keys_header(os, kShearKeys);
    for (const char* c : columns) os << ',' << c;
    os << '\n' << std::setprecision(17);
    for (const ReplicaResult& r : results)
        for (const ShearRecord& k : r.np_shear) {
            put_keys(os, r, kShearKeys);
            for (const char* c : columns)
                visit_field(k, shear_record_field(c), [&](const auto& v) { os << ',' << v; });
            os << '\n';
        }
}

void write_timing_csv(std::ostream& os, const std::vector<ReplicaResult>& results) {
    static const char* const columns[] = {"replica", "phi_max", "seed_index",
                                          "seconds", "stopped", "failure"};
    for (const char* c : columns) os << (c == columns[0] ? "" : ",") << c;
    os << '\n' << std::setprecision(12);
    for (const ReplicaResult& r : results) {
        for (const char* c : columns) {
            if (c != columns[0]) os << ',';
            put(os, r, replica_field(c));
        }
        os << '\n';
    }
}

std::vector<ReplicaResult> read_replica_table(const CsvTable& t) {
    std::vector<std::string> need;
    require_fields(replica_fields(), need);
    require_fields(state_point_fields(), need);
    t.require(need);
    const bool by_replica = t.has("replica");
    std::vector<ReplicaResult> out;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        ReplicaResult r;
        for (const ReplicaField& f : replica_fields())
            if (f.has(RF::kCsv) || f.has(RF::kCsvLast)) get(t, k, r, f);
        StatePoint s;
        for (const StatePointField& f : state_point_fields())
            if (f.has(SF::kCsv)) get(t, k, s, f);
        // The rows of one replica follow each other; they share its index, depth and phi_J0.
        const bool same = by_replica && !out.empty() && out.back().replica == r.replica &&
                          same_bits(out.back().phi_max, r.phi_max) &&
                          same_bits(out.back().phi_j0, r.phi_j0);
        if (!same) out.push_back(std::move(r));
        // A failed replica's row without a state point (no dphi) adds none.
        if (std::isfinite(s.dphi)) out.back().points.push_back(std::move(s));
    }
    return out;
}

std::vector<Aggregate> read_aggregate_table(const CsvTable& t) {
    std::vector<std::string> need;
    require_fields(aggregate_key_fields(), need);
    for (const AggregateField& f : aggregate_fields())
        if (f.in_csv && f.required) need.insert(need.end(), {f.name, std::string(f.name) + "_err"});
    t.require(need);
    std::vector<Aggregate> out;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        Aggregate a;
        for (const AggregateKeyField& f : aggregate_key_fields()) get(t, k, a, f);
        for (const AggregateField& f : aggregate_fields()) {
            Estimate& e = a.*f.member;
            e.count = a.count;
            if (!f.in_csv || !t.has(f.name)) continue;
            e.mean = t.col(f.name)[k];
            const std::string err = std::string(f.name) + "_err";
            if (t.has(err)) e.err = t.col(err)[k];
        }
        a.phi = {a.phi_j0.mean + a.dphi, a.phi_j0.err, a.count};
        out.push_back(a);
    }
    return out;
}

}  // namespace jam::sweep
