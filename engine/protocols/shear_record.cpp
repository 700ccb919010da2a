#include "engine/protocols/shear_record.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>

#include "engine/errors.hpp"

namespace jam {

const std::vector<ShearRecordField>& shear_record_fields() {
    using R = ShearRecord;
    using F = const Frame&;
    // newton_solves came after the shear.csv columns were fixed: it travels over MPI only.
    static const std::vector<ShearRecordField> table = {
        {"step", &R::step},
        {"gamma", &R::gamma, [](R& r, F f) { r.gamma = f.obs.gamma; }},
        {"dgamma", &R::dgamma},
        {"sigma_xy", &R::sigma_xy, [](R& r, F f) { r.sigma_xy = f.obs.sigma_xy; }},
        {"pressure", &R::pressure, [](R& r, F f) { r.pressure = f.obs.pressure; }},
        {"energy", &R::energy, [](R& r, F f) { r.energy = f.obs.energy; }},
        {"phi", &R::phi, [](R& r, F f) { r.phi = f.obs.phi; }},
        {"z", &R::z, [](R& r, F f) { r.z = f.obs.z; }},
        {"n_contacts", &R::n_contacts, [](R& r, F f) { r.n_contacts = f.obs.n_contacts; }},
        {"n_rattlers", &R::n_rattlers, [](R& r, F f) { r.n_rattlers = f.obs.n_rattlers; }},
        {"contacts_made", &R::contacts_made, [](R& r, F f) { r.contacts_made = f.contacts_made; }},
        {"contacts_broken", &R::contacts_broken,
         [](R& r, F f) { r.contacts_broken = f.contacts_broken; }},
        {"plastic", &R::plastic, [](R& r, F f) { r.plastic = f.plastic_event; }},
        {"iterations", &R::iterations, [](R& r, F f) { r.iterations = f.obs.iterations; }},
        {"stop_reason", &R::stop_reason, [](R& r, F f) { r.stop_reason = f.obs.stop_reason; }},
        {"newton_solves", &R::newton_solves,
         [](R& r, F f) { r.newton_solves = f.obs.newton_solves; }, false},
    };
    return table;
}

const ShearRecordField& shear_record_field(std::string_view name) {
    for (const ShearRecordField& f : shear_record_fields())
        if (name == f.name) return f;
    JAM_ASSERT(false, "shear_record_field: no field of that name in shear_record_fields()");
    return shear_record_fields().front();
}

ShearRecord record_of(const Frame& f, double dgamma, long step) {
    ShearRecord r;
    r.step = step;
    r.dgamma = dgamma;
    for (const ShearRecordField& k : shear_record_fields())
        if (k.from_frame) k.from_frame(r, f);
    return r;
}

double field_number(const ShearRecord& r, const ShearRecordField& f) {
    double out = NAN;
    visit_field(r, f, [&](const auto& v) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, std::string>)
            out = static_cast<double>(v);
    });
    return out;
}

std::string field_text(const ShearRecord& r, const ShearRecordField& f, int precision) {
    std::ostringstream os;
    os.precision(precision);
    visit_field(r, f, [&](const auto& v) { os << v; });
    return os.str();
}

void set_field_from_text(ShearRecord& r, const ShearRecordField& f, const std::string& text) {
    visit_field(r, f, [&](auto& v) {
        using T = std::remove_reference_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
            v = text;
        } else if constexpr (std::is_same_v<T, double>) {  // also inf, nan
            char* end = nullptr;
            v = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0')
                throw InputError(std::string("shear record: field '") + f.name +
                                 "' expects a number, got '" + text + "'");
        } else {
            std::istringstream is(text);
            T x{};
            if (!(is >> x) || !is.eof())
                throw InputError(std::string("shear record: field '") + f.name +
                                 "' expects a number, got '" + text + "'");
            v = x;
        }
    });
}

}  // namespace jam
