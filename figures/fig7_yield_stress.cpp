// Fig. 7: the yield stress against phi - phi_J0 and against phi - phi_JS (the pipeline's fit).
#include "figures/figures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>

#include "figures/kit.hpp"

namespace jam::figures {

using namespace jam::viz;
using namespace jam::sweep;
using namespace kit;

Plot yield_stress_plot(const std::vector<StateStats>& stats, bool vs_phi_js) {
    return yield_stress_plot(std::vector<LabelledStats>{{stats, "", {}, {}}}, vs_phi_js);
}

Plot yield_stress_plot(const std::vector<LabelledStats>& tables, bool vs_phi_js) {
    Plot p;
    p.title = vs_phi_js ? "Fig. 7b  yield stress vs φ − φ_JS (" + phi_js_label() + ")"
                        : "Fig. 7a  yield stress vs φ − φ_J0";
    p.x = {vs_phi_js ? "φ − φ_JS" : kDphiJ0, true};
    p.y = {"σ^Y (ε/σ_S²)", true};
    p.legend = LegendPos::TopLeft;
    auto get = [](const StateStats& s) { return s.yield_stress; };
    int color = 0;
    std::vector<const std::vector<StateStats>*> all;
    for (const LabelledStats& t : tables) {
        all.push_back(&t.stats);
        if (vs_phi_js)
            color = add_state_series(
                p, t.stats, get, [](const StateStats& s) { return s.phi.mean - paper::kPhiJS; },
                nullptr, nullptr, color, t.label);
        else
            color = add_state_series(
                p, t.stats, get, [](const StateStats& s) { return s.dphi; }, nullptr, nullptr,
                color, t.label);
    }
    // The points above phi_JS and the yield-stress floor, fitted as repro_report fits them.
    if (vs_phi_js) {
        const YieldStressFit f = yield_stress_fit(all);
        add_fit(p, f.x, f.y, "σ^Y", "φ − φ_JS", "", kFitInk, 2, &f.fit);
    }
    fit_axes_to_named(p, 10);
    return p;
}

}  // namespace jam::figures
