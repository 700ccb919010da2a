#include "mpi/replica_codec.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "engine/errors.hpp"

namespace jam::par {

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

}  // namespace

std::string encode(const ReplicaResult& r) {
    Writer w;
    w.put(kMagic);
    w.put(r.replica);
    w.put(r.seed_index);
    w.put(r.seed);
    w.put(r.phi_max);
    w.put(r.phi_j0);
    w.put(r.seconds);
    w.put(r.stopped);
    w.put_str(r.failure);
    w.put<std::uint64_t>(r.training_curve.size());
    for (const TrainingPoint& t : r.training_curve) {
        w.put(t.phi), w.put(t.energy), w.put(t.pressure), w.put(t.sigma_xy), w.put(t.iterations);
        w.put(t.compressing);
    }
    w.put<std::uint64_t>(r.points.size());
    for (const StatePoint& s : r.points) {
        w.put(s.dphi), w.put(s.phi), w.put(s.energy), w.put(s.pressure), w.put(s.sigma_xy);
        w.put(s.z), w.put(s.n_rattlers), w.put(s.g_hessian), w.put(s.bulk_hessian);
        w.put(s.g_slope), w.put(s.yield_stress), w.put(s.gamma_s);
        put_records(w, s.shear);
    }
    w.put<std::uint64_t>(r.phij_gamma.size());
    for (const auto& [g, p] : r.phij_gamma) w.put(g), w.put(p);
    put_records(w, r.np_shear);
    return w.take();
}

ReplicaResult decode(const std::string& bytes) {
    Reader rd(bytes);
    if (rd.get<std::uint32_t>() != kMagic) throw InputError("replica record: bad magic");
    ReplicaResult r;
    r.replica = rd.get<int>();
    r.seed_index = rd.get<int>();
    r.seed = rd.get<std::uint64_t>();
    r.phi_max = rd.get<double>();
    r.phi_j0 = rd.get<double>();
    r.seconds = rd.get<double>();
    r.stopped = rd.get<bool>();
    r.failure = rd.get_str();
    r.training_curve.resize(rd.count());
    for (TrainingPoint& t : r.training_curve) {
        t.phi = rd.get<double>(), t.energy = rd.get<double>(), t.pressure = rd.get<double>();
        t.sigma_xy = rd.get<double>(), t.iterations = rd.get<long>(),
        t.compressing = rd.get<bool>();
    }
    r.points.resize(rd.count());
    for (StatePoint& s : r.points) {
        s.dphi = rd.get<double>(), s.phi = rd.get<double>(), s.energy = rd.get<double>();
        s.pressure = rd.get<double>(), s.sigma_xy = rd.get<double>(), s.z = rd.get<double>();
        s.n_rattlers = rd.get<int>(), s.g_hessian = rd.get<double>();
        s.bulk_hessian = rd.get<double>(), s.g_slope = rd.get<double>();
        s.yield_stress = rd.get<double>();
        s.gamma_s = rd.get<double>();
        s.shear = get_records(rd);
    }
    r.phij_gamma.resize(rd.count());
    for (auto& [g, p] : r.phij_gamma) g = rd.get<double>(), p = rd.get<double>();
    r.np_shear = get_records(rd);
    if (!rd.done()) throw InputError("replica record: trailing bytes");
    return r;
}

}  // namespace jam::par
