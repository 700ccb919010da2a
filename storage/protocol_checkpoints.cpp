#include "storage/protocol_checkpoints.hpp"

#include "engine/errors.hpp"

namespace jam::io {

namespace {

// Typed reads of a checkpoint's fields; a missing one is an InputError naming the file.
struct Fields {
    const Checkpoint& ck;
    std::string where;  // "shear continue: checkpoint FILE"
    double number(const char* k) const { return get(ck.numbers, k); }
    std::int64_t integer(const char* k) const { return get(ck.integers, k); }
    const std::vector<double>& array(const char* k) const { return get(ck.arrays, k); }

  private:
    template <class Map>
    const typename Map::mapped_type& get(const Map& m, const char* k) const {
        const auto it = m.find(k);
        if (it == m.end()) throw InputError(where + " lacks '" + k + "'");
        return it->second;
    }
};

}  // namespace

// The shear parameters a checkpoint needs to continue the same run (the schedule fixes every
// increment, so the step number says where the run is).
void put_shear(const ShearParams& p, long step, Checkpoint& ck) {
    ck.protocol = "shear";
    const ShearSchedule& s = p.schedule;
    ck.numbers["gamma_max"] = s.gamma_max;
    ck.numbers["dgamma_first"] = s.dgamma_first;
    ck.numbers["gamma_switch"] = s.gamma_switch;
    ck.numbers["dgamma_max"] = s.dgamma_max;
    ck.integers["per_decade"] = s.per_decade;
    if (s.fixed_dgamma) ck.numbers["fixed_dgamma"] = *s.fixed_dgamma;
    ck.numbers["amplitude"] = s.amplitude;
    ck.integers["cycles"] = s.cycles;
    if (p.pressure) ck.numbers["pressure"] = *p.pressure;
    ck.integers["frame_every"] = p.frame_every;
    ck.integers["step"] = step;
}

ShearParams get_shear(const Checkpoint& ck, const std::string& where) {
    const Fields f{ck, where};
    ShearParams p;
    ShearSchedule& s = p.schedule;
    s.gamma_max = f.number("gamma_max");
    s.dgamma_first = f.number("dgamma_first");
    s.gamma_switch = f.number("gamma_switch");
    s.dgamma_max = f.number("dgamma_max");
    s.per_decade = static_cast<int>(f.integer("per_decade"));
    if (ck.numbers.count("fixed_dgamma")) s.fixed_dgamma = f.number("fixed_dgamma");
    s.amplitude = f.number("amplitude");
    s.cycles = static_cast<int>(f.integer("cycles"));
    if (ck.numbers.count("pressure")) p.pressure = f.number("pressure");
    p.frame_every = static_cast<int>(f.integer("frame_every"));
    p.start_step = f.integer("step");
    return p;
}

// Training checkpoints: the parameters, the protocol's TrainingState (with its U(phi) curve as
// arrays) and the configuration, so `train continue=` ends bit for bit where the uninterrupted
// run ends.
void put_training(const TrainingParams& p, const TrainingState& st, Checkpoint& ck) {
    ck.protocol = "train";
    ck.numbers["phi_max"] = p.phi_max;
    ck.numbers["dphi_up"] = p.dphi_up;
    ck.numbers["dphi_down"] = p.dphi_down;
    ck.numbers["dphi_fine"] = p.dphi_fine;
    ck.numbers["u_fine"] = p.u_fine;
    ck.numbers["u_jam"] = p.u_jam;
    ck.integers["stabilize"] = p.stabilize;
    ck.integers["frame_every"] = p.frame_every;
    ck.integers["step"] = st.step;
    ck.integers["compressing"] = st.compressing;
    ck.integers["k"] = st.k;
    ck.numbers["phi0"] = st.phi0;
    ck.numbers["phi"] = st.phi;
    ck.numbers["phi_top"] = st.phi_top;
    ck.integers["iterations"] = st.iterations;
    ck.integers["newton_solves"] = st.newton_solves;
    auto& a = ck.arrays;
    for (const char* k : {"curve_phi", "curve_energy", "curve_pressure", "curve_sigma_xy",
                          "curve_iterations", "curve_compressing"})
        a[k].clear();
    for (const TrainingPoint& q : st.curve) {
        a["curve_phi"].push_back(q.phi);
        a["curve_energy"].push_back(q.energy);
        a["curve_pressure"].push_back(q.pressure);
        a["curve_sigma_xy"].push_back(q.sigma_xy);
        a["curve_iterations"].push_back(static_cast<double>(q.iterations));
        a["curve_compressing"].push_back(q.compressing ? 1.0 : 0.0);
    }
}

TrainingParams get_training(const Checkpoint& ck, const std::string& where) {
    const Fields f{ck, where};
    TrainingParams p;
    p.phi_max = f.number("phi_max");
    p.dphi_up = f.number("dphi_up");
    p.dphi_down = f.number("dphi_down");
    p.dphi_fine = f.number("dphi_fine");
    p.u_fine = f.number("u_fine");
    p.u_jam = f.number("u_jam");
    p.stabilize = f.integer("stabilize") != 0;
    p.frame_every = static_cast<int>(f.integer("frame_every"));
    TrainingState st;
    st.step = f.integer("step");
    st.compressing = f.integer("compressing") != 0;
    st.k = f.integer("k");
    st.phi0 = f.number("phi0");
    st.phi = f.number("phi");
    st.phi_top = f.number("phi_top");
    st.iterations = f.integer("iterations");
    // Checkpoints written before the count was kept lack it: the continued run counts from 0.
    if (const auto it = ck.integers.find("newton_solves"); it != ck.integers.end())
        st.newton_solves = it->second;
    const auto& phi = f.array("curve_phi");
    const auto& e = f.array("curve_energy");
    const auto& pr = f.array("curve_pressure");
    const auto& sxy = f.array("curve_sigma_xy");
    const auto& its = f.array("curve_iterations");
    const auto& comp = f.array("curve_compressing");
    const std::size_t n = phi.size();
    if (e.size() != n || pr.size() != n || sxy.size() != n || its.size() != n || comp.size() != n)
        throw InputError(where + ": the curve arrays differ in length");
    if (n == 0 || static_cast<long>(n) != st.step)
        throw InputError(where + ": the curve has " + std::to_string(n) + " points for " +
                         std::to_string(st.step) + " steps");
    for (std::size_t i = 0; i < n; ++i)
        st.curve.push_back(
            {phi[i], e[i], pr[i], sxy[i], static_cast<long>(its[i]), comp[i] != 0.0});
    p.resume = std::move(st);
    return p;
}

}  // namespace jam::io
