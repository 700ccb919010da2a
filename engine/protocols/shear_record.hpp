// ShearRecord: the observables of one AQS shear step. The sweep's shear CSV (ensemble.cpp), the
// MPI replica codec (sweep/replica_codec.cpp) and the console history (tui/session/history.hpp)
// read and write records through shear_record_fields(): the step, then the observable_fields()
// (engine/observables.hpp) marked kRecord. A new per-step observable is an entry there.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/frame.hpp"

namespace jam {

// The frame's observables (gamma: box strain; dgamma: the step's strain increment) and the
// protocol step. Only the kRecord fields travel and are stored.
struct ShearRecord : Observables {
    long step = 0;
};

// One field of ShearRecord. The table's order is the MPI wire order and the shear CSV's column
// order; the member's type is its wire type.
struct ShearRecordField {
    using Member = std::variant<long ShearRecord::*, int ShearRecord::*, double ShearRecord::*,
                                bool ShearRecord::*, std::string ShearRecord::*>;
    const char* name;  // CSV column name
    Member member;
    bool in_csv = true;  // a column of the sweep's shear.csv
};

const std::vector<ShearRecordField>& shear_record_fields();
// The field called `name`; JAM_ASSERT if there is none.
const ShearRecordField& shear_record_field(std::string_view name);

// Calls fn(value) with a reference to the field's member of r (long&, int&, double&, bool& or
// std::string&; const for a const record).
template <class Record, class Fn>
void visit_field(Record& r, const ShearRecordField& f, Fn&& fn) {
    std::visit([&](auto m) { fn(r.*m); }, f.member);
}

// The record of a step from the frame it emitted: its observables, with the protocol's step and
// strain increment.
ShearRecord record_of(const Frame& f, double dgamma, long step);

// A numeric field as a double (exact for the integers involved); NaN for stop_reason.
double field_number(const ShearRecord& r, const ShearRecordField& f);

// A field as CSV text (doubles at the stream's precision, bool as 0/1) and back. from_text
// throws InputError naming the field for text that is not a value of its type.
std::string field_text(const ShearRecord& r, const ShearRecordField& f, int precision = 17);
void set_field_from_text(ShearRecord& r, const ShearRecordField& f, const std::string& text);

}  // namespace jam
