// Text and JSON forms of the observables report (`show`), shared by other reports.
#include <cstdio>

#include "tui/session_internal.hpp"

namespace jam::tui {

std::string format_number(double v) {
    if (v == 0) v = 0;  // -0 (a sum of tiny negative terms) prints as 0
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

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
    row("n", std::to_string(o.n));
    row("phi", num(o.phi));
    row("box", num(c.box.lx()) + " x " + num(c.box.ly()), "sigma_S");
    row("strain", num(o.gamma - f.strain_origin),
        ("applied, since the start of the last run (step " + std::to_string(f.step) + ", " +
         f.protocol + ")")
            .c_str());
    row("gamma", num(o.gamma), "box strain (Lees-Edwards offset / L_y)");
    row("energy", num(o.energy), "eps per particle");
    row("pressure", num(o.pressure), "eps/sigma_S^2");
    row("sigma_xy", num(o.sigma_xy), "eps/sigma_S^2");
    row("stress", "[[" + num(o.stress(0, 0)) + ", " + num(o.stress(0, 1)) + "], [" +
                      num(o.stress(1, 0)) + ", " + num(o.stress(1, 1)) + "]]");
    row("z", num(o.z), "contacts per non-rattler");
    row("n_rattlers", std::to_string(o.n_rattlers));
    row("n_contacts", std::to_string(o.n_contacts) + " (" + std::to_string(o.n_contacts_nr) +
                          " between non-rattlers)");
    row("mean_force", num(o.mean_force), "eps/sigma_S");
    row("iterations", std::to_string(o.iterations));
    row("stop_reason", o.stop_reason.empty() ? "-" : o.stop_reason);
}

void write_observables_json(JsonWriter& w, const Frame& f) {
    const Observables& o = f.obs;
    const Configuration& c = f.config;
    w.field("n", o.n).field("phi", o.phi).field("strain", o.gamma - f.strain_origin);
    w.field("gamma", o.gamma).field("strain_origin", f.strain_origin);
    w.field("step", f.step).field("protocol", f.protocol).field("energy", o.energy);
    w.field("pressure", o.pressure).field("sigma_xy", o.sigma_xy);
    w.key("stress").begin_array();
    for (int a = 0; a < 2; ++a) {
        w.begin_array().value(o.stress(a, 0)).value(o.stress(a, 1)).end_array();
    }
    w.end_array();
    w.field("z", o.z).field("n_rattlers", o.n_rattlers).field("n_contacts", o.n_contacts);
    w.field("n_contacts_nr", o.n_contacts_nr).field("mean_force", o.mean_force);
    w.field("iterations", static_cast<long long>(o.iterations));
    w.field("stop_reason", o.stop_reason);
    w.field("lx", c.box.lx()).field("ly", c.box.ly());
}

}  // namespace jam::tui
