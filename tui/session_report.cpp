// Text and JSON forms of the observables report (`show`), shared by other reports.
#include <cstdio>
#include <type_traits>

#include "tui/session_internal.hpp"

namespace jam::tui {

std::string format_number(double v) {
    if (v == 0) v = 0;  // -0 (a sum of tiny negative terms) prints as 0
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

namespace {
std::string observable_text(const Observables& o, const ObservableField& k) {
    std::string out;
    visit_observable(o, k, [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
            out = v.empty() ? "-" : v;
        else if constexpr (std::is_same_v<T, double>)
            out = format_number(v);
        else
            out = std::to_string(v);
    });
    return out;
}
}  // namespace

// The kShow entries of observable_fields() in their order, around the frame's own rows.
void write_observables_text(std::ostream& os, const Frame& f) {
    const Observables& o = f.obs;
    const Configuration& c = f.config;
    auto row = [&](const char* name, const std::string& value, const char* unit = "") {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %-12s %s%s%s\n", name, value.c_str(), *unit ? "  " : "",
                      unit);
        os << buf;
    };
    auto num = [](double v) { return format_number(v); };
    row("box", num(c.box.lx()) + " x " + num(c.box.ly()), "sigma_S");
    row("strain", num(o.gamma - f.strain_origin),
        ("applied, since the start of the last run (step " + std::to_string(f.step) + ", " +
         f.protocol + ")")
            .c_str());
    for (const ObservableField& k : observable_fields())
        if (k.views & ObservableField::kShow) row(k.name, observable_text(o, k), k.unit);
    row("stress", "[[" + num(o.stress(0, 0)) + ", " + num(o.stress(0, 1)) + "], [" +
                      num(o.stress(1, 0)) + ", " + num(o.stress(1, 1)) + "]]");
}

void write_observables_json(JsonWriter& w, const Frame& f) {
    const Observables& o = f.obs;
    const Configuration& c = f.config;
    for (const ObservableField& k : observable_fields())
        if (k.views & ObservableField::kShow)
            visit_observable(o, k, [&](const auto& v) { w.field(k.name, v); });
    w.field("strain", o.gamma - f.strain_origin).field("strain_origin", f.strain_origin);
    w.field("step", f.step).field("protocol", f.protocol);
    w.key("stress").begin_array();
    for (int a = 0; a < 2; ++a) {
        w.begin_array().value(o.stress(a, 0)).value(o.stress(a, 1)).end_array();
    }
    w.end_array();
    w.field("lx", c.box.lx()).field("ly", c.box.ly());
}

}  // namespace jam::tui
