#include "engine/protocols/shear_record.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>

#include "engine/errors.hpp"

namespace jam {

const std::vector<ShearRecordField>& shear_record_fields() {
    static const std::vector<ShearRecordField> table = [] {
        std::vector<ShearRecordField> t = {{"step", &ShearRecord::step}};
        for (const ObservableField& o : observable_fields()) {
            if (!(o.views & ObservableField::kRecord)) continue;
            // A member of the base Observables is a member of the record.
            const auto member = std::visit(
                [](auto m) -> ShearRecordField::Member {
                    using T = std::remove_reference_t<decltype(std::declval<Observables&>().*m)>;
                    return static_cast<T ShearRecord::*>(m);
                },
                o.member);
            t.push_back({o.name, member, (o.views & ObservableField::kShearCsv) != 0});
        }
        return t;
    }();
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
    static_cast<Observables&>(r) = f.obs;
    r.step = step;
    r.dgamma = dgamma;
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
