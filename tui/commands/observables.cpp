// The observables of a frame as report values and rows: `show`, and `frame` after a move.
#include <type_traits>

#include "engine/observables.hpp"
#include "tui/commands/common.hpp"

namespace jam::tui {

// The kShow entries of observable_fields() in their order, then the frame's own values.
void add_observables(Report& r, const Frame& f) {
    const Observables& o = f.obs;
    for (const ObservableField& k : observable_fields())
        if (k.views & ObservableField::kShow)
            visit_observable(o, k, [&](const auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool>)
                    r.add(k.name, v);
                else
                    r.add(k.name, v, k.unit);
            });
    r.add("strain", o.gamma - f.strain_origin).add("strain_origin", f.strain_origin);
    r.add("step", f.step).add("protocol", f.protocol);
    r.add("stress", o.stress);
    r.add("lx", f.config.box.lx()).add("ly", f.config.box.ly());
}

// Rows of the values add_observables() added, around the frame's box and stress.
void observable_rows(Report& r, const Frame& f) {
    const Observables& o = f.obs;
    auto num = [](double v) { return format_number(v); };
    r.row("box", num(f.config.box.lx()) + " x " + num(f.config.box.ly()), "sigma_S");
    r.row("strain", r.text_of("strain"),
          "applied, since the start of the last run (step " + std::to_string(f.step) + ", " +
              f.protocol + ")");
    for (const ObservableField& k : observable_fields())
        if (k.views & ObservableField::kShow) r.row(k.name);
    r.row("stress",
          "[[" + num(o.stress(0, 0)) + ", " + num(o.stress(0, 1)) + "], [" +
              num(o.stress(1, 0)) + ", " + num(o.stress(1, 1)) + "]]",
          "");
}

}  // namespace jam::tui
