#include "sweep/replica_codec.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "engine/errors.hpp"
#include "sweep/records.hpp"

namespace jam::sweep {

namespace {

class Writer {
  public:
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    void put_str(const std::string& s) {
        put<std::uint64_t>(s.size());
        buf_ += s;
    }
    std::string take() { return std::move(buf_); }

  private:
    std::string buf_;
};

class Reader {
  public:
    explicit Reader(const std::string& b) : b_(b) {}
    template <class T>
    T get() {
        T v;
        need(sizeof(T));
        std::memcpy(&v, b_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string get_str() {
        const auto n = get<std::uint64_t>();
        need(n);
        std::string s = b_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    std::uint64_t count() {
        const auto n = get<std::uint64_t>();
        if (n > b_.size()) throw InputError("replica record: corrupt element count");
        return n;
    }
    bool done() const { return pos_ == b_.size(); }

  private:
    void need(size_t n) const {
        if (pos_ + n > b_.size()) throw InputError("replica record: truncated");
    }
    const std::string& b_;
    size_t pos_ = 0;
};

constexpr std::uint32_t kMagic = 0x4A414D32;  // "JAM2"

// Field by field in shear_record_fields() order, each as its member's type (the wire layout).
void put_records(Writer& w, const std::vector<ShearRecord>& recs) {
    w.put<std::uint64_t>(recs.size());
    for (const ShearRecord& k : recs)
        for (const ShearRecordField& f : shear_record_fields())
            visit_field(k, f, [&](const auto& v) {
                if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>)
                    w.put_str(v);
                else
                    w.put(v);
            });
}

std::vector<ShearRecord> get_records(Reader& rd) {
    std::vector<ShearRecord> recs(rd.count());
    for (ShearRecord& k : recs)
        for (const ShearRecordField& f : shear_record_fields())
            visit_field(k, f, [&](auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, std::string>)
                    v = rd.get_str();
                else
                    v = rd.get<T>();
            });
    return recs;
}

// A record's fields in table order, each as its member's type (the wire layout).
template <class R>
void put_fields(Writer& w, const R& rec, const std::vector<RecordField<R>>& table) {
    for (const RecordField<R>& f : table)
        if (f.has(RecordField<R>::kWire))
            visit_record(rec, f, [&](const auto& v) {
                if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>)
                    w.put_str(v);
                else
                    w.put(v);
            });
}

template <class R>
void get_fields(Reader& rd, R& rec, const std::vector<RecordField<R>>& table) {
    for (const RecordField<R>& f : table)
        if (f.has(RecordField<R>::kWire))
            visit_record(rec, f, [&](auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, std::string>)
                    v = rd.get_str();
                else
                    v = rd.get<T>();
            });
}

template <class R>
void put_list(Writer& w, const std::vector<R>& list, const std::vector<RecordField<R>>& table) {
    w.put<std::uint64_t>(list.size());
    for (const R& rec : list) put_fields(w, rec, table);
}

template <class R>
void get_list(Reader& rd, std::vector<R>& list, const std::vector<RecordField<R>>& table) {
    list.resize(rd.count());
    for (R& rec : list) get_fields(rd, rec, table);
}

}  // namespace

// The replica's fields, its training curve, its state points (each with its shear records),
// phi_J(gamma) and the constant-pressure records: replica_fields(), training_point_fields(),
// state_point_fields(), phij_record_fields(), shear_record_fields() (records.hpp).
std::string encode(const ReplicaResult& r) {
    Writer w;
    w.put(kMagic);
    put_fields(w, r, replica_fields());
    put_list(w, r.training_curve, training_point_fields());
    w.put<std::uint64_t>(r.points.size());
    for (const StatePoint& s : r.points) {
        put_fields(w, s, state_point_fields());
        put_records(w, s.shear);
    }
    put_list(w, r.phij_gamma, phij_record_fields());
    put_records(w, r.np_shear);
    return w.take();
}

ReplicaResult decode(const std::string& bytes) {
    Reader rd(bytes);
    if (rd.get<std::uint32_t>() != kMagic) throw InputError("replica record: bad magic");
    ReplicaResult r;
    get_fields(rd, r, replica_fields());
    get_list(rd, r.training_curve, training_point_fields());
    r.points.resize(rd.count());
    for (StatePoint& s : r.points) {
        get_fields(rd, s, state_point_fields());
        s.shear = get_records(rd);
    }
    get_list(rd, r.phij_gamma, phij_record_fields());
    r.np_shear = get_records(rd);
    if (!rd.done()) throw InputError("replica record: trailing bytes");
    return r;
}

}  // namespace jam::sweep
