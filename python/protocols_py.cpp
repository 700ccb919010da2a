// packing, minimize, shear and measure: the console's `packing random`, `minimize`, `shear` and
// `show` as functions on a Configuration. Defaults and ranges are the console's (keys.hpp);
// records and observables come from the engine's field tables, so their names are the console's
// and the run files'.
#include <pybind11/stl.h>

#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "python/bindings.hpp"
#include "python/keys.hpp"

namespace jam::python {

namespace {

using OptDouble = std::optional<double>;

// One observable value as a Python object (numbers as numbers, the stop reason as text).
template <class T>
py::object to_py(const T& v) {
    return py::cast(v);
}

py::dict observables_dict(const Observables& o, unsigned view) {
    py::dict d;
    for (const ObservableField& f : observable_fields())
        if (f.views & view) visit_observable(o, f, [&](const auto& v) { d[f.name] = to_py(v); });
    return d;
}

// Every record field (shear_record_fields(): the step, then the observables marked kRecord) as
// a numpy array over the records, and `strain`, the applied strain gamma - origin.
py::dict records_dict(const std::vector<ShearRecord>& records, double origin) {
    py::dict d;
    const auto n = static_cast<py::ssize_t>(records.size());
    for (const ShearRecordField& f : shear_record_fields()) {
        std::visit(
            [&](auto member) {
                using T = std::decay_t<decltype(records[0].*member)>;
                if constexpr (std::is_same_v<T, std::string>) {
                    py::list words;
                    for (const ShearRecord& r : records) words.append(r.*member);
                    d[f.name] = py::module_::import("numpy").attr("array")(words, "U");
                } else {
                    using Out = std::conditional_t<
                        std::is_same_v<T, bool>, bool,
                        std::conditional_t<std::is_same_v<T, double>, double, std::int64_t>>;
                    py::array_t<Out> a(n);
                    auto w = a.template mutable_unchecked<1>();
                    for (py::ssize_t k = 0; k < n; ++k) w(k) = static_cast<Out>(records[k].*member);
                    d[f.name] = a;
                }
            },
            f.member);
    }
    py::array_t<double> strain(n);
    auto w = strain.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < n; ++k) w(k) = records[k].gamma - origin;
    d["strain"] = strain;
    return d;
}

// Hands every frame a protocol emits to a Python callable, as callback(record): a dict of the
// record fields (the observables marked kRecord), with step and strain. It runs on the engine's
// worker thread and takes the GIL for the call. The callable returning False stops the run as
// Ctrl-C does; an exception it raises stops it too and is raised once the run has returned.
class CallbackSink : public FrameSink {
  public:
    CallbackSink(py::object fn, RunControl& control) : fn_(std::move(fn)), control_(control) {}
    ~CallbackSink() override {
        py::gil_scoped_acquire acquire;
        fn_ = py::object();
        error_.reset();
    }
    void consume(const FramePtr& frame) override {
        if (error_ || control_.stop_requested()) return;
        py::gil_scoped_acquire acquire;
        try {
            py::dict d = observables_dict(frame->obs, ObservableField::kRecord);
            d["step"] = frame->step;
            d["strain"] = frame->obs.gamma - frame->strain_origin;
            const py::object r = fn_(d);
            if (r.is(py::bool_(false))) control_.request_stop();
        } catch (py::error_already_set& e) {
            error_.emplace(std::move(e));
            control_.request_stop();
        }
    }
    // Raises what the callable raised, if it did (with the GIL held).
    void raise_if_failed() {
        if (!error_) return;
        py::error_already_set e = std::move(*error_);
        error_.reset();
        throw e;
    }

  private:
    py::object fn_;
    RunControl& control_;
    std::optional<py::error_already_set> error_;
};

Configuration packing(long long n, double phi, long long seed, double ratio, double large_fraction,
                      double aspect) {
    // tui/commands/state.cpp, `packing random`.
    check_key("packing", {"n", 6, 1e7}, static_cast<double>(n));
    check_key("packing", {"phi", 0, 4, true}, phi);
    check_key("packing", {"seed", 0, 9.0e18}, static_cast<double>(seed));
    check_key("packing", {"ratio", 1, 100}, ratio);
    check_key("packing", {"large_fraction", 0, 1}, large_fraction);
    check_key("packing", {"aspect", 0, kUnbounded, true}, aspect);
    RandomPackingParams p;
    p.n = static_cast<int>(n);
    p.phi = phi;
    p.seed = static_cast<std::uint64_t>(seed);
    p.size_ratio = ratio;
    p.large_fraction = large_fraction;
    p.aspect = aspect;
    throw_if_problems(p.problems(), "packing");
    py::gil_scoped_release release;
    return random_packing(p);
}

FireParams fire_params(const char* command, double tolerance, const std::string& algorithm,
                       long long max_iterations) {
    FireParams fp;  // the console's session defaults are FireParams' (tui/commands/parameters.cpp)
    check_key(command, {"tolerance", 0, kUnbounded, true}, tolerance);
    check_key(command, {"max_iterations", 1}, static_cast<double>(max_iterations));
    fp.ftol = tolerance;
    if (!fp.set_algorithm(algorithm)) {
        std::string words;
        for (const std::string& a : FireParams::algorithms())
            words += (words.empty() ? "" : ", ") + a;
        throw py::value_error(std::string(command) + ": algorithm must be one of " + words +
                              ", got '" + algorithm + "'");
    }
    fp.max_iterations = max_iterations;
    throw_if_problems(fp.problems(), command);
    return fp;
}

NewtonParams newton_params(const char* command, const std::string& minimizer) {
    if (minimizer != "fire+newton" && minimizer != "fire")
        throw py::value_error(std::string(command) +
                              ": minimizer must be one of fire+newton, fire, got '" + minimizer +
                              "'");
    NewtonParams np;
    np.enabled = minimizer == "fire+newton";
    return np;
}

py::dict minimize(py::object conf, double tolerance, const std::string& algorithm,
                  const std::string& stabilize, OptDouble pressure, long long max_iterations,
                  const std::string& minimizer) {
    Configuration& c = configuration_of(conf);
    const FireParams fp = fire_params("minimize", tolerance, algorithm, max_iterations);
    const NewtonParams np = newton_params("minimize", minimizer);
    if (stabilize != "none" && stabilize != "shear")
        throw py::value_error("minimize: stabilize must be one of none, shear, got '" + stabilize +
                              "'");
    if (pressure) check_key("minimize", {"pressure", 0, kUnbounded, true}, *pressure);
    BoxDofs dofs;
    dofs.shear = stabilize == "shear";
    dofs.pressure = pressure;
    c.validate();
    // The engine works on a copy; it is committed also when Ctrl-C stopped it (the state where
    // it stopped, as the console's `stop` leaves it), not when the engine failed.
    auto work = std::make_shared<Configuration>(c);
    RunControl control;
    struct Out {
        MinimizeResult r;
        Observables o;
    };
    py::dict d;
    try {
        const Out out = run_interruptible(control, [&] {
            EnergyModel model = make_energy_model(ModelParams{});
            MinimizeResult r = jam::minimize(
                *work, model, {.fire = fp, .newton = np, .box = dofs, .control = &control});
            if (r.reason == StopReason::NonFinite)
                throw InputError("minimize: non-finite forces (is the packing valid?)");
            return Out{r, measure(*work, model)};
        });
        c = *work;
        // The console's `minimize --json` fields.
        d["stop_reason"] = to_string(out.r.reason);
        d["iterations"] = out.r.iterations;
        d["newton_solves"] = out.r.newton_stats.solves;
        d["minimizer"] = minimizer;
        d["newton_finish"] = out.r.newton;
        d["mean_force"] = out.r.mean_force;
        d["energy"] = out.o.energy;
        d["pressure"] = out.o.pressure;
        d["sigma_xy"] = out.o.sigma_xy;
        d["phi"] = out.o.phi;
        d["gamma"] = out.o.gamma;
    } catch (py::error_already_set&) {
        c = *work;  // stopped at a safe point: a consistent state
        throw;
    }
    return d;
}

py::dict shear(py::object conf, OptDouble to, OptDouble dgamma, double dgamma_first,
               double gamma_switch, double dgamma_max, long long per_decade, bool cyclic,
               OptDouble amplitude, long long cycles, OptDouble pressure, long long frame_every,
               py::object callback) {
    Configuration& c = configuration_of(conf);
    if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
        throw py::type_error("shear: callback must be callable (it is given each step's record)");
    // tui/commands/shear.cpp: schedule_keys(), `shear` and its check (check_shear).
    if (to) check_key("shear", {"to", 0, kUnbounded, true}, *to);
    if (dgamma) check_key("shear", {"dgamma", 0, kUnbounded, true}, *dgamma);
    check_key("shear", {"dgamma_first", 0, kUnbounded, true}, dgamma_first);
    check_key("shear", {"gamma_switch", 0, kUnbounded, true}, gamma_switch);
    check_key("shear", {"dgamma_max", 0, kUnbounded, true}, dgamma_max);
    check_key("shear", {"per_decade", 1, 1000}, static_cast<double>(per_decade));
    if (amplitude) check_key("shear", {"amplitude", 0, kUnbounded, true}, *amplitude);
    check_key("shear", {"cycles", 1, 1e6}, static_cast<double>(cycles));
    if (pressure) check_key("shear", {"pressure", 0, kUnbounded, true}, *pressure);
    check_key("shear", {"frame_every", 1}, static_cast<double>(frame_every));
    if (cyclic && to)
        throw py::value_error("shear: to= does not apply to cyclic shear (give amplitude=)");
    if (cyclic && !amplitude) throw py::value_error("shear: cyclic shear needs amplitude=A");
    if (!cyclic && !to)
        throw py::value_error(
            "shear: needs to=STRAIN (the applied strain of the run), or cyclic=True, amplitude=A");
    if (!cyclic && amplitude) throw py::value_error("shear: amplitude= needs cyclic=True");
    ShearParams p;
    ShearSchedule& s = p.schedule;
    s.fixed_dgamma = dgamma;
    s.dgamma_first = dgamma_first;
    s.gamma_switch = gamma_switch;
    s.dgamma_max = dgamma_max;
    s.per_decade = static_cast<int>(per_decade);
    if (cyclic) {
        s.amplitude = *amplitude;
        s.cycles = static_cast<int>(cycles);
    } else {
        s.gamma_max = *to;
    }
    p.pressure = pressure;
    p.frame_every = static_cast<int>(frame_every);
    throw_if_problems(p.problems(), "shear");
    c.validate();
    auto work = std::make_shared<Configuration>(c);
    RunControl control;
    std::optional<CallbackSink> sink;
    if (!callback.is_none()) sink.emplace(callback, control);
    py::dict d;
    try {
        const ShearResult r = run_interruptible(control, [&] {
            // As the console's job: a fresh energy model and the session's default minimiser.
            ProtocolContext ctx;
            ctx.model = make_energy_model(ModelParams{});
            ctx.control = &control;
            if (sink) ctx.sinks.push_back(&*sink);
            return jam::shear(*work, p, ctx);
        });
        c = *work;
        if (sink) sink->raise_if_failed();
        d["records"] = records_dict(r.records, r.strain_origin);
        d["steps"] = r.records.empty() ? 0 : static_cast<long>(r.records.size()) - 1;
        d["stopped"] = r.stopped;
        d["failure"] = r.failure;
        d["strain_origin"] = r.strain_origin;
        const bool has_g = !cyclic && !dgamma && r.records.size() > 1;
        const double span =
            r.records.empty() ? 0 : r.records.back().gamma - r.records.front().gamma;
        d["g_slope"] = has_g ? py::cast(r.g_slope()) : py::none();
        d["yield_stress"] = !cyclic && span > 0.2 ? py::cast(r.yield_stress()) : py::none();
        d["mode"] = cyclic ? "cyclic" : (pressure ? "npshear" : "shear");
    } catch (py::error_already_set&) {
        c = *work;
        throw;
    }
    return d;
}

py::dict measure_dict(py::object conf) {
    const Configuration& c = configuration_of(conf);
    c.validate();
    Observables o;
    {
        py::gil_scoped_release release;
        EnergyModel model = make_energy_model(ModelParams{});
        o = measure(c, model);
    }
    // The fields of the console's `show --json` that belong to a state (kShow), the stress
    // tensor and the box; what only a session knows (step, protocol, strain origin) is not here.
    py::dict d = observables_dict(o, ObservableField::kShow);
    py::array_t<double> stress({2, 2});
    auto w = stress.mutable_unchecked<2>();
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) w(a, b) = o.stress(a, b);
    d["stress"] = stress;
    d["lx"] = c.box.lx();
    d["ly"] = c.box.ly();
    return d;
}

py::list field_table() {
    py::list out;
    for (const ObservableField& f : observable_fields()) {
        py::dict e;
        e["name"] = f.name;
        e["unit"] = f.unit;
        e["record"] = (f.views & ObservableField::kRecord) != 0;
        e["show"] = (f.views & ObservableField::kShow) != 0;
        e["run_file"] =
            (f.views & ObservableField::kRunFile) ? py::cast(f.run_file_name()) : py::none();
        out.append(e);
    }
    return out;
}

}  // namespace

void bind_protocols(py::module_& m) {
    using namespace pybind11::literals;
    m.def("packing", &packing, py::kw_only(), "n"_a = 1156, "phi"_a = 0.8395, "seed"_a = 1,
          "ratio"_a = 1.4, "large_fraction"_a = 0.5, "aspect"_a = 1.0,
          "A random binary packing (overlaps allowed; minimize next): the console's "
          "`packing random`.");
    m.def("_minimize", &minimize, "c"_a, py::kw_only(), "tolerance"_a = 1e-14,
          "algorithm"_a = "fire2", "stabilize"_a = "none", "pressure"_a = py::none(),
          "max_iterations"_a = 20000000, "minimizer"_a = "fire+newton");
    m.def("_shear", &shear, "c"_a, py::kw_only(), "to"_a = py::none(), "dgamma"_a = py::none(),
          "dgamma_first"_a = 1e-7, "gamma_switch"_a = 1e-3, "dgamma_max"_a = 1e-3,
          "per_decade"_a = 10, "cyclic"_a = false, "amplitude"_a = py::none(), "cycles"_a = 1,
          "pressure"_a = py::none(), "frame_every"_a = 1, "callback"_a = py::none());
    m.def("measure", &measure_dict, "c"_a,
          "The observables of c, keyed as the console's `show --json` (with stress, lx, ly).");
    m.def("observable_fields", &field_table,
          "The engine's observable field table: name, unit, and where each field appears.");
}

}  // namespace jam::python
