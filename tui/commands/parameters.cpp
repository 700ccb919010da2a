// The `set` parameter table: each entry its spec, how `set` stores it in SessionParams and how
// `show params` reads it back, and whether it is part of a run's physics. Users' scripts depend
// on these names: add, alias, but do not rename.
#include <algorithm>

#include "engine/newton.hpp"
#include "tui/commands/keys.hpp"
#include "tui/language/report.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;

// The entries use designated initialisers that leave members at their defaults on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
using T = ValueType;

namespace {

// What a parameter is part of beyond the session: a run's physics (ParameterSpec::exact or
// codes) and the energy model.
struct Physics {
    double (*exact)(const SessionParams&) = nullptr;
    std::vector<std::string> codes;
    bool energy_model = false;
};

// One entry per parameter: its spec, how `set` stores it and how `show params` reads it back.
ParameterSpec param(ValueSpec v, void (*assign)(SessionParams&, const Value&),
                    std::string (*show)(const SessionParams&), Physics physics = {}) {
    ParameterSpec p;
    static_cast<ValueSpec&>(p) = std::move(v);
    p.assign = assign;
    p.show = show;
    p.exact = physics.exact;
    p.codes = std::move(physics.codes);
    p.energy_model = physics.energy_model;
    return p;
}

std::string on_off(bool b) { return b ? "on" : "off"; }

}  // namespace

double ParameterSpec::number(const SessionParams& s) const {
    if (exact) return exact(s);
    const auto it = std::find(codes.begin(), codes.end(), show(s));
    return it == codes.end() ? -1 : static_cast<double>(it - codes.begin());
}

std::string ParameterSpec::text(double v) const {
    if (codes.empty()) return format_number(v);
    for (size_t k = 0; k < codes.size(); ++k)
        if (v == static_cast<double>(k)) return codes[k];
    return "?";
}

void ParameterSpec::set_number(SessionParams& s, double v) const {
    Value x;
    x.type = type;
    x.given = true;
    if (codes.empty()) {
        x.number = v;
        x.integer = static_cast<long long>(v);
    } else {
        x.text = text(v);
        if (x.text == "?")
            throw InputError("setting " + name + " = " + format_number(v) +
                             " is not a code this jamscope knows");
    }
    assign(s, x);
}

namespace {

std::vector<ParameterSpec> parameters() {
    using P = SessionParams;
    using V = const Value&;
    return {
        param(
            pos("ftol", "1e-14", "default FIRE tolerance on mean |f_j| (eps/sigma_S)"),
            [](P& p, V v) { p.fire.ftol = v.number; },
            [](const P& p) { return format_number(p.fire.ftol); },
            {.exact = [](const P& p) { return p.fire.ftol; }}),
        param(
            pos("box_tol", "1e-14", "tolerance on |sigma_xy| and |P - P0| with box dofs"),
            [](P& p, V v) { p.fire.box_tol = v.number; },
            [](const P& p) { return format_number(p.fire.box_tol); },
            {.exact = [](const P& p) { return p.fire.box_tol; }}),
        param(
            enumeration("algorithm", "fire2",
                        "default minimiser: FIRE 2.0 with jamscope's step (fire2), FIRE 2.0 step "
                        "for step as LAMMPS' min_style fire (lammps), or Bitzek 2006 (bitzek)",
                        FireParams::algorithms()),
            [](P& p, V v) { p.fire.set_algorithm(v.text); },
            [](const P& p) { return p.fire.algorithm(); },
            // 0 fire2 and 1 bitzek from before "lammps" was added: old checkpoints stay readable.
            {.codes = {"fire2", "bitzek", "lammps"}}),
        param(
            enumeration("minimizer", "fire+newton",
                        "every relaxation: FIRE, then a Newton finish once FIRE has chosen the "
                        "basin (fire+newton: the same minima in 0.75-1x the time), or FIRE "
                        "alone (fire; see README)",
                        {"fire+newton", "fire"}),
            [](P& p, V v) { p.newton.enabled = v.text == "fire+newton"; },
            [](const P& p) { return minimizer_name(p.newton); },
            {.codes = {"fire", "fire+newton"}}),  // a run is exact only with its minimiser
        param(
            integer("max_iterations", "20000000", "default FIRE iteration cap", 1),
            [](P& p, V v) { p.fire.max_iterations = v.integer; },
            [](const P& p) { return std::to_string(p.fire.max_iterations); },
            {.exact = [](const P& p) { return static_cast<double>(p.fire.max_iterations); }}),
        param(
            num("alpha", "2", "pair exponent: U = eps/alpha (1 - r/s)^alpha (2.5: Hertz)", 1, 10),
            [](P& p, V v) { p.model.alpha = v.number; },
            [](const P& p) { return format_number(p.model.alpha); },
            {.exact = [](const P& p) { return p.model.alpha; }, .energy_model = true}),
        param(
            pos("eps", "1", "energy scale eps"), [](P& p, V v) { p.model.eps = v.number; },
            [](const P& p) { return format_number(p.model.eps); },
            {.exact = [](const P& p) { return p.model.eps; }, .energy_model = true}),
        param(
            pos("skin", "0.2",
                "Verlet skin (sigma_S); a larger skin rebuilds the list less often at large N "
                "(bench_fire --skin X measures it)"),
            [](P& p, V v) { p.model.skin = v.number; },
            [](const P& p) { return format_number(p.model.skin); },
            {.exact = [](const P& p) { return p.model.skin; }, .energy_model = true}),
        param(
            integer("threads", "1",
                    "threads inside one replica from N = 1024 on (force pass, neighbour list, "
                    "FIRE's per-dof loops): the same bits on any number; recorded in run files; "
                    "a sweep sets its own (sweep threads=)",
                    1, 1024),
            [](P& p, V v) { p.model.threads = static_cast<int>(v.integer); },
            [](const P& p) { return std::to_string(p.model.threads); }),
        param(
            word("progress", T::Bool, "on", "print progress lines with ETA"),
            [](P& p, V v) { p.progress = v.boolean; },
            [](const P& p) { return on_off(p.progress); }),
        param(
            word("overwrite", T::Bool, "off", "allow writing over existing files without --force"),
            [](P& p, V v) { p.overwrite = v.boolean; },
            [](const P& p) { return on_off(p.overwrite); }),
        param(
            enumeration("color", "auto", "colour in the terminal", {"auto", "on", "off"}),
            [](P& p, V v) { p.color = v.text; }, [](const P& p) { return p.color; }),
        param(
            enumeration("plot_log", "none", "dashboard plots: logarithmic axes",
                        {"none", "x", "y", "xy"}),
            [](P& p, V v) { p.plot_log = v.text; }, [](const P& p) { return p.plot_log; }),
        param(
            enumeration("follow", "none",
                        "analysis printed again after every `frame` move (frame next|prev "
                        "walks)",
                        {"none", "rigidity", "d2min", "forces"}),
            [](P& p, V v) { p.follow = v.text; }, [](const P& p) { return p.follow; }),
    };
}

}  // namespace

const std::vector<ParameterSpec>& parameter_table() {
    static const std::vector<ParameterSpec> table = parameters();
    return table;
}

}  // namespace jam::tui
