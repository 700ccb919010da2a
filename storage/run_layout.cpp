#include "storage/run_layout.hpp"

#include <type_traits>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"

namespace jam::io::layout {

namespace {

// The scalar of one observable_fields() entry: bool as an I32 0/1.
Scalar observable_scalar(const ObservableField& o) {
    Scalar s{o.run_file_name(), Scalar::F64, nullptr, nullptr};
    std::visit(
        [&](auto m) {
            using T = std::remove_reference_t<decltype(std::declval<Observables&>().*m)>;
            JAM_ASSERT((!std::is_same_v<T, std::string>),
                       "run_layout: a text observable cannot be a run-file scalar; drop kRunFile "
                       "from its views (stop_reason has a string dataset of its own)");
            if constexpr (!std::is_same_v<T, std::string>) {
                s.kind = std::is_same_v<T, double> ? Scalar::F64
                         : std::is_same_v<T, long> ? Scalar::I64
                                                   : Scalar::I32;
                s.get = [m](const Frame& f) { return static_cast<double>(f.obs.*m); };
                if constexpr (std::is_same_v<T, bool>)
                    s.set = [m](Frame& f, double v) { f.obs.*m = v != 0; };
                else
                    s.set = [m](Frame& f, double v) { f.obs.*m = static_cast<T>(v); };
            }
        },
        o.member);
    return s;
}

}  // namespace

const std::vector<Scalar>& scalars() {
    // "gamma" is the observable; time is the box strain.
    static const std::vector<Scalar> table = [] {
        std::vector<Scalar> t;
        for (const ObservableField& o : observable_fields())
            if (o.views & ObservableField::kRunFile) t.push_back(observable_scalar(o));
        t.push_back({"protocol_step", Scalar::I64, [](const Frame& f) { return double(f.step); },
                     [](Frame& f, double v) { f.step = long(v); }});
        // Box strain where the frame's protocol started: applied strain = gamma - this.
        t.push_back({"strain_origin", Scalar::F64, [](const Frame& f) { return f.strain_origin; },
                     [](Frame& f, double v) { f.strain_origin = v; }});
        return t;
    }();
    return table;
}

const std::vector<RigidityScalar>& rigidity_scalars() {
    using R = RigidityResult;
    static const std::vector<RigidityScalar> table = {
        {"rigid_largest_cluster_fraction", Scalar::F64,
         [](const R& r) { return r.largest_cluster_fraction; }},
        {"rigid_largest_cluster", Scalar::I32,
         [](const R& r) { return double(r.largest_cluster); }},
        {"rigid_clusters", Scalar::I32, [](const R& r) { return double(r.n_clusters); }},
        {"rigid_percolates", Scalar::I32, [](const R& r) { return r.percolates ? 1.0 : 0.0; }},
        {"floppy_modes", Scalar::I32, [](const R& r) { return double(r.floppy_modes); }},
        {"redundant_bonds", Scalar::I32, [](const R& r) { return double(r.redundant_bonds); }},
    };
    return table;
}

std::vector<std::string> absent_scalars(hid_t root) {
    std::vector<std::string> out;
    const auto& t = scalars();
    for (size_t k = 1; k < t.size(); ++k)
        if (!h5::exists(root, std::string(kObservables) + "/" + t[k].name))
            out.emplace_back(t[k].name);
    return out;
}

void require_scalars(hid_t root, const std::string& path, const std::string& action) {
    const std::vector<std::string> absent = absent_scalars(root);
    if (absent.empty()) return;
    std::string names;
    for (const std::string& a : absent) names += (names.empty() ? "" : ", ") + a;
    throw InputError(path + ": written by an older jamscope (no /" + kObservables + " series " +
                     names + "); it can be read but not " + action +
                     ": write a new run file instead");
}

}  // namespace jam::io::layout
