// packing, minimize, shear, train, jam, prepare, phi_j and measure: the console's `packing
// random`, `minimize`, `shear`, `train`, `jam`, `prepare`, `phij` and `show` as functions on a
// Configuration. Keyword names, defaults and ranges come from the engine's key tables, the
// console's (python/keys.hpp); records and observables come from the engine's field tables, so
// their names are the console's and the run files'.
#include <pybind11/stl.h>

#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/training.hpp"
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

// An instance of the dataclass `name` of jamscope._results made from the dict d.
py::object result(const char* name, const py::dict& d) {
    return py::module_::import("jamscope._results").attr(name)(**d);
}

// A long protocol on the Configuration held by `conf`, as the console runs it in a job: on a
// copy, off the GIL and stoppable by Ctrl-C, with a fresh energy model and the session's default
// minimiser settings (FireParams, NewtonParams), frames to `callback` if one is given. The copy
// is committed when the protocol returns and also when Ctrl-C stopped it (the state where it
// stopped, as the console's `stop` leaves it), not when the engine failed.
template <class Body>
auto run_protocol(const char* command, py::object conf, const py::object& callback, Body&& body) {
    Configuration& c = configuration_of(conf);
    if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
        throw py::type_error(std::string(command) +
                             ": callback must be callable (it is given each frame's record)");
    c.validate();
    auto work = std::make_shared<Configuration>(c);
    RunControl control;
    std::optional<CallbackSink> sink;
    if (!callback.is_none()) sink.emplace(callback, control);
    try {
        auto out = run_interruptible(control, [&] {
            ProtocolContext ctx;
            ctx.model = make_energy_model(ModelParams{});
            ctx.control = &control;
            if (sink) ctx.sinks.push_back(&*sink);
            return body(*work, ctx);
        });
        c = *work;
        if (sink) sink->raise_if_failed();
        return out;
    } catch (py::error_already_set&) {
        c = *work;  // stopped at a safe point: a consistent state
        throw;
    }
}

py::object packing(long long n, double phi, long long seed, double ratio, double large_fraction,
                   double aspect) {
    const KeyTable& t = packing_table();
    t.check("n", static_cast<double>(n));
    t.check("phi", phi);
    t.check("seed", static_cast<double>(seed));
    t.check("ratio", ratio);
    t.check("large_fraction", large_fraction);
    t.check("aspect", aspect);
    RandomPackingParams p;
    p.n = static_cast<int>(n);
    p.phi = phi;
    p.seed = static_cast<std::uint64_t>(seed);
    p.size_ratio = ratio;
    p.large_fraction = large_fraction;
    p.aspect = aspect;
    throw_if_problems(p.problems(), "packing");
    Configuration c;
    {
        py::gil_scoped_release release;
        c = random_packing(p);
    }
    py::object out = py::cast(std::move(c));
    // As the console's session reports a new packing: no frame yet, stop reason "random".
    set_state_info(out, {"state", 0, 0.0, 0, "random"});
    return out;
}

// The console's `minimize --json` fields of a relaxation that ended in `o`.
py::dict relaxation_dict(const MinimizeResult& r, const Observables& o,
                         const std::string& minimizer) {
    py::dict d;
    d["stop_reason"] = to_string(r.reason);
    d["iterations"] = r.iterations;
    d["newton_solves"] = r.newton_stats.solves;
    d["minimizer"] = minimizer;
    d["newton_finish"] = r.newton;
    d["mean_force"] = r.mean_force;
    d["energy"] = o.energy;
    d["pressure"] = o.pressure;
    d["sigma_xy"] = o.sigma_xy;
    d["phi"] = o.phi;
    d["gamma"] = o.gamma;
    return d;
}

py::object minimize(py::object conf, double tolerance, const std::string& algorithm,
                    const std::string& stabilize, OptDouble pressure, long long max_iterations,
                    const std::string& minimizer) {
    const KeyTable& t = minimize_table();
    t.check("tolerance", tolerance);
    t.check_choice("algorithm", algorithm);
    t.check_choice("stabilize", stabilize);
    if (pressure) t.check("pressure", *pressure);
    t.check("max_iterations", static_cast<double>(max_iterations));
    t.check_choice("minimizer", minimizer);
    FireParams fp;  // the console's session defaults are FireParams' (tui/commands/parameters.cpp)
    fp.ftol = tolerance;
    fp.set_algorithm(algorithm);
    fp.max_iterations = max_iterations;
    throw_if_problems(fp.problems(), "minimize");
    NewtonParams np;
    np.enabled = minimizer == "fire+newton";
    BoxDofs dofs;
    dofs.shear = stabilize == "shear";
    dofs.pressure = pressure;
    struct Out {
        MinimizeResult r;
        Observables o;
    };
    const StateInfo before = state_info(conf);
    const double start_gamma = configuration_of(conf).box.strain();
    const Out out = run_protocol("minimize", conf, py::none(),
                                 [&](Configuration& c, ProtocolContext& ctx) {
                                     MinimizeResult r = jam::minimize(c, ctx.model,
                                                                      {.fire = fp,
                                                                       .newton = np,
                                                                       .box = dofs,
                                                                       .control = ctx.control});
                                     if (r.reason == StopReason::NonFinite)
                                         throw InputError(
                                             "minimize: non-finite forces (is the packing "
                                             "valid?)");
                                     return Out{r, measure(c, ctx.model)};
                                 });
    // A relaxation that moved the box strain makes a new state: its applied strain is 0.
    const double gamma = configuration_of(conf).box.strain();
    set_state_info(conf, {"minimize", 0, gamma != start_gamma ? gamma : before.strain_origin,
                          out.r.iterations, to_string(out.r.reason)});
    return result("MinimizeResult", relaxation_dict(out.r, out.o, minimizer));
}

py::object shear(py::object conf, OptDouble to, OptDouble dgamma, double dgamma_first,
                 double gamma_switch, double dgamma_max, long long per_decade, bool cyclic,
                 OptDouble amplitude, long long cycles, OptDouble pressure, long long frame_every,
                 py::object callback) {
    // The console's checks: the keys' ranges and check_shear (tui/commands/shear.cpp).
    const KeyTable& t = shear_table();
    if (to) t.check("to", *to);
    if (dgamma) t.check("dgamma", *dgamma);
    t.check("dgamma_first", dgamma_first);
    t.check("gamma_switch", gamma_switch);
    t.check("dgamma_max", dgamma_max);
    t.check("per_decade", static_cast<double>(per_decade));
    if (amplitude) t.check("amplitude", *amplitude);
    t.check("cycles", static_cast<double>(cycles));
    if (pressure) t.check("pressure", *pressure);
    t.check("frame_every", static_cast<double>(frame_every));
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
    const ShearResult r = run_protocol(
        "shear", conf, callback,
        [&](Configuration& c, ProtocolContext& ctx) { return jam::shear(c, p, ctx); });
    py::dict d;
    d["records"] = records_dict(r.records, r.strain_origin);
    d["steps"] = r.records.empty() ? 0 : static_cast<long>(r.records.size()) - 1;
    d["stopped"] = r.stopped;
    d["failure"] = r.failure;
    d["strain_origin"] = r.strain_origin;
    const bool has_g = !cyclic && !dgamma && r.records.size() > 1;
    const double span = r.records.empty() ? 0 : r.records.back().gamma - r.records.front().gamma;
    d["g_slope"] = has_g ? py::cast(r.g_slope()) : py::none();
    d["yield_stress"] = !cyclic && span > 0.2 ? py::cast(r.yield_stress()) : py::none();
    d["mode"] = cyclic ? "cyclic" : (pressure ? "npshear" : "shear");
    if (!r.records.empty()) {
        const ShearRecord& last = r.records.back();
        set_state_info(conf, {d["mode"].cast<std::string>(), last.step, r.strain_origin,
                              last.iterations, last.stop_reason});
    }
    return result("ShearResult", d);
}

// U(phi) along a training cycle: one numpy array per TrainingPoint member.
py::dict curve_dict(const std::vector<TrainingPoint>& curve) {
    const auto n = static_cast<py::ssize_t>(curve.size());
    py::array_t<double> phi(n), energy(n), pressure(n), sigma_xy(n);
    py::array_t<std::int64_t> iterations(n);
    py::array_t<bool> compressing(n);
    auto wp = phi.mutable_unchecked<1>(), we = energy.mutable_unchecked<1>();
    auto wq = pressure.mutable_unchecked<1>(), ws = sigma_xy.mutable_unchecked<1>();
    auto wi = iterations.mutable_unchecked<1>();
    auto wc = compressing.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < n; ++k) {
        const TrainingPoint& q = curve[k];
        wp(k) = q.phi, we(k) = q.energy, wq(k) = q.pressure, ws(k) = q.sigma_xy;
        wi(k) = q.iterations, wc(k) = q.compressing;
    }
    py::dict d;
    d["phi"] = phi, d["energy"] = energy, d["pressure"] = pressure, d["sigma_xy"] = sigma_xy;
    d["iterations"] = iterations, d["compressing"] = compressing;
    return d;
}

// train and jam (tui/commands/train.cpp, train_or_jam): their keys, then the protocol.
py::object train_or_jam(bool jam_only, py::object conf, double phimax, double dphi_up,
                        double dphi_down, double dphi_fine, double u_fine, double u_jam,
                        const std::string& stabilize, long long frame_every,
                        const py::object& callback) {
    const KeyTable& t = jam_only ? jam_table() : train_table();
    const char* command = t.label();
    if (!jam_only) {
        t.check("phimax", phimax);
        t.check("dphi_up", dphi_up);
    }
    t.check("dphi_down", dphi_down);
    t.check("dphi_fine", dphi_fine);
    t.check("u_fine", u_fine);
    t.check("u_jam", u_jam);
    t.check_choice("stabilize", stabilize);
    t.check("frame_every", static_cast<double>(frame_every));
    TrainingParams p;
    if (!jam_only) p.phi_max = phimax, p.dphi_up = dphi_up;
    p.dphi_down = dphi_down;
    p.dphi_fine = dphi_fine;
    p.u_fine = u_fine;
    p.u_jam = u_jam;
    p.stabilize = stabilize == "shear";
    p.frame_every = static_cast<int>(frame_every);
    throw_if_problems(p.problems(), command);
    if (!jam_only) {
        const double phi0 = configuration_of(conf).packing_fraction();
        if (p.phi_max <= phi0)
            throw InputError("train: phimax = " + bound_text(p.phi_max) +
                             " must be above the current phi = " + bound_text(phi0));
    }
    const TrainingResult r =
        run_protocol(command, conf, callback, [&](Configuration& c, ProtocolContext& ctx) {
            return jam_only ? find_phi_j(c, p, ctx) : train(c, p, ctx);
        });
    // The console's `train --json` fields, then the curve and the states at phi_J0.
    const bool jammed = !r.stopped && r.phi_j0 > 0;
    py::dict d;
    d["phi_j0"] = r.phi_j0;
    d["steps"] = r.steps;
    d["iterations"] = r.iterations;
    d["newton_solves"] = r.newton_solves;
    d["stopped"] = r.stopped;
    d["failure"] = r.failure;
    d["curve_points"] = static_cast<long>(r.curve.size());
    d["curve"] = curve_dict(r.curve);
    d["at_phi_j0"] = jammed ? py::cast(r.at_phi_j0) : py::none();
    d["last_jammed"] = jammed ? py::cast(r.last_jammed) : py::none();
    set_state_info(conf, {command, r.steps, configuration_of(conf).box.strain(), r.iterations,
                          command});
    return result("TrainResult", d);
}

py::object train_py(py::object conf, double phimax, double dphi_up, double dphi_down,
                    double dphi_fine, double u_fine, double u_jam, const std::string& stabilize,
                    long long frame_every, py::object callback) {
    return train_or_jam(false, std::move(conf), phimax, dphi_up, dphi_down, dphi_fine, u_fine,
                        u_jam, stabilize, frame_every, callback);
}

py::object jam_py(py::object conf, double dphi_down, double dphi_fine, double u_fine,
                  double u_jam, const std::string& stabilize, long long frame_every,
                  py::object callback) {
    return train_or_jam(true, std::move(conf), 0, 0, dphi_down, dphi_fine, u_fine, u_jam,
                        stabilize, frame_every, callback);
}

// prepare (tui/commands/relax.cpp, run_prepare): the phi_J0 state of a train or jam result,
// brought to phi_J0 + dphi and relaxed; a new Configuration, the trained one is not changed.
py::object prepare(py::object trained, double dphi, const std::string& stabilize) {
    const KeyTable& t = prepare_table();
    t.check("dphi", dphi);
    t.check_choice("stabilize", stabilize);
    if (!py::hasattr(trained, "at_phi_j0") || !py::hasattr(trained, "phi_j0"))
        throw py::type_error("prepare: expected the result of jamscope.train() or jam(), got " +
                             std::string(py::str(py::type::of(trained))));
    const py::object start = trained.attr("at_phi_j0");
    if (start.is_none())
        throw InputError("prepare: phi_J0 unknown (the train or jam run stopped or never reached "
                         "phi_J0)");
    const double phi_j0 = trained.attr("phi_j0").cast<double>();
    py::object conf = py::cast(Configuration(configuration_of(start)));
    const bool stab = stabilize == "shear";
    struct Out {
        MinimizeResult r;
        Observables o;
    };
    const Out out =
        run_protocol("prepare", conf, py::none(), [&](Configuration& c, ProtocolContext& ctx) {
            MinimizeResult r = prepare_at_phi(c, phi_j0 + dphi, stab, ctx);
            return Out{r, measure(c, ctx.model)};
        });
    py::dict d = relaxation_dict(out.r, out.o, minimizer_name(NewtonParams{}));
    set_state_info(conf, {"prepare", 0, configuration_of(conf).box.strain(), out.r.iterations,
                          to_string(out.r.reason)});
    d["configuration"] = conf;
    d["phi_j0"] = phi_j0;
    d["dphi"] = dphi;
    return result("PrepareResult", d);
}

// phi_j (tui/commands/shear.cpp, run_phij): phi_J(gamma) of c at its strain, c decompressed
// in place.
py::object phi_j(py::object conf, double dphi, double dphi_fine, double u_fine, double u_jam) {
    const KeyTable& t = phij_table();
    t.check("dphi", dphi);
    t.check("dphi_fine", dphi_fine);
    t.check("u_fine", u_fine);
    t.check("u_jam", u_jam);
    PhiJParams p;
    p.dphi = dphi;
    p.dphi_fine = dphi_fine;
    p.u_fine = u_fine;
    p.u_jam = u_jam;
    throw_if_problems(p.problems(), "phij");
    const StateInfo before = state_info(conf);
    const PhiJResult r =
        run_protocol("phij", conf, py::none(), [&](Configuration& c, ProtocolContext& ctx) {
            return find_phi_j_fixed_strain(c, p, ctx);
        });
    py::dict d;
    d["found"] = r.found;
    d["phi_j"] = r.phi_j;
    d["gamma"] = configuration_of(conf).box.strain();
    d["steps"] = r.steps;
    d["stopped"] = r.stopped;
    set_state_info(conf, {"phij", r.steps, before.strain_origin, 0, "phij"});
    return result("PhiJResult", d);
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
    // The console's `show --json` (tui/commands/observables.cpp, add_observables): the kShow
    // fields, with the iteration count and stop reason of the protocol that made the state,
    // then the applied strain, its origin, the step and protocol, the stress tensor, the box.
    const StateInfo info = state_info(conf);
    o.iterations = info.iterations;
    o.stop_reason = info.stop_reason;
    py::dict d = observables_dict(o, ObservableField::kShow);
    d["strain"] = o.gamma - info.strain_origin;
    d["strain_origin"] = info.strain_origin;
    d["step"] = info.step;
    d["protocol"] = info.protocol;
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
    const KeyTable &pk = packing_table(), &mk = minimize_table(), &sk = shear_table();
    const KeyTable &tk = train_table(), &jk = jam_table(), &prk = prepare_table();
    const KeyTable& phk = phij_table();
    const py::arg c("c");
    const py::arg_v callback = py::arg("callback") = py::none();
    // The keys whose table has no default: the session's, whose defaults are the engine's.
    const py::str algorithm(FireParams{}.algorithm()), minimizer(minimizer_name(NewtonParams{}));
    m.def("packing", &packing, py::kw_only(), pk.arg("n"), pk.arg("phi"), pk.arg("seed"),
          pk.arg("ratio"), pk.arg("large_fraction"), pk.arg("aspect"),
          ("A random binary packing (overlaps allowed; minimize or train next): the console's "
           "`packing random`.\n\n" +
           pk.doc({"n", "phi", "seed", "ratio", "large_fraction", "aspect"}))
              .c_str());
    m.def("minimize", &minimize, c, py::kw_only(), mk.arg("tolerance"),
          mk.arg("algorithm", algorithm), mk.arg("stabilize"), mk.arg("pressure"),
          mk.arg("max_iterations"), mk.arg("minimizer", minimizer),
          ("Relaxes c in place (the console's `minimize`): FIRE, with a Newton finish once FIRE "
           "has chosen the basin, until the mean |f_j| < tolerance. Returns a MinimizeResult "
           "(the fields of `minimize --json`).\n\n" +
           mk.doc({"tolerance", "algorithm", "stabilize", "pressure", "max_iterations",
                   "minimizer"},
                  {{"algorithm", algorithm}, {"minimizer", minimizer}}))
              .c_str());
    m.def("shear", &shear, c, py::kw_only(), sk.arg("to"), sk.arg("dgamma"),
          sk.arg("dgamma_first"), sk.arg("gamma_switch"), sk.arg("dgamma_max"),
          sk.arg("per_decade"), py::arg("cyclic") = false, sk.arg("amplitude"), sk.arg("cycles"),
          sk.arg("pressure"), sk.arg("frame_every"), callback,
          ("Athermal quasi-static simple shear of c in place (the console's `shear`). Returns a "
           "ShearResult: records (one numpy array per record field, entry 0 the relaxed start), "
           "steps, g_slope, yield_stress, ... cyclic=True (the console's MODE word cyclic) with "
           "amplitude= and cycles=. callback(record), if given, is called with a dict of the "
           "record fields (step, strain, gamma, sigma_xy, ...) of the start state, every "
           "frame_every-th step and the last; returning False stops the run (result.stopped), "
           "an exception stops it and is raised.\n\n" +
           sk.doc({"to", "dgamma", "dgamma_first", "gamma_switch", "dgamma_max", "per_decade",
                   "amplitude", "cycles", "pressure", "frame_every"}))
              .c_str());
    m.def("train", &train_py, c, py::kw_only(), tk.arg("phimax"), tk.arg("dphi_up"),
          tk.arg("dphi_down"), tk.arg("dphi_fine"), tk.arg("u_fine"), tk.arg("u_jam"),
          tk.arg("stabilize"), tk.arg("frame_every"), callback,
          ("Mechanical training of c in place (the console's `train`): compress to phimax, "
           "decompress to phi_J0, the first phi with U < u_jam. Returns a TrainResult: phi_j0, "
           "steps, iterations, the U(phi) curve as numpy arrays, and at_phi_j0 (the state "
           "prepare() starts from). callback as for shear(), at every frame_every-th step "
           "and the end points.\n\n" +
           tk.doc({"phimax", "dphi_up", "dphi_down", "dphi_fine", "u_fine", "u_jam", "stabilize",
                   "frame_every"}))
              .c_str());
    m.def("jam", &jam_py, c, py::kw_only(), jk.arg("dphi_down"), jk.arg("dphi_fine"),
          jk.arg("u_fine"), jk.arg("u_jam"), jk.arg("stabilize"), jk.arg("frame_every"),
          callback,
          ("phi_J0 of a jammed c by decompression alone (the console's `jam`), c in place. "
           "Returns a TrainResult as train() does.\n\n" +
           jk.doc({"dphi_down", "dphi_fine", "u_fine", "u_jam", "stabilize", "frame_every"}))
              .c_str());
    m.def("prepare", &prepare, py::arg("trained"), py::kw_only(), prk.required("dphi"),
          prk.arg("stabilize"),
          ("The state at phi_J0 + dphi (the console's `prepare`): the at_phi_j0 state of a "
           "train() or jam() result, rescaled and relaxed, as a new Configuration (the result "
           "is not changed, so several prepares start from the same state). Returns a "
           "PrepareResult: configuration, phi_j0, dphi and the relaxation's fields.\n\n" +
           prk.doc({"dphi", "stabilize"}))
              .c_str());
    m.def("phi_j", &phi_j, c, py::kw_only(), phk.arg("dphi"), phk.arg("dphi_fine"),
          phk.arg("u_fine"), phk.arg("u_jam"),
          ("phi_J(gamma) of c at its strain (the console's `phij`): decompresses c in place "
           "until U < u_jam. Returns a PhiJResult: found, phi_j, gamma, steps, stopped.\n\n" +
           phk.doc({"dphi", "dphi_fine", "u_fine", "u_jam"}))
              .c_str());
    m.def("measure", &measure_dict, c,
          "The observables of c, keyed and ordered as the console's `show --json`: the "
          "observables (observable_fields() marked show), strain (applied: gamma - "
          "strain_origin), strain_origin, step and protocol of the last protocol run on c "
          "(iterations and stop_reason are that protocol's too; a Configuration none has run "
          "on is protocol 'state', step 0, strain 0), stress (2 x 2, a new array), lx, ly.");
    m.def("observable_fields", &field_table,
          "The engine's observable field table: name, unit, and where each field appears.");
}

}  // namespace jam::python
