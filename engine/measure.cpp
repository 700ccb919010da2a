#include "engine/measure.hpp"

namespace jam {

Observables measure(const Configuration& c, EnergyModel& model, ContactList* contacts_out) {
    Observables o;
    Positions f(2, c.size());
    ContactList contacts;
    const ForceResult r = model.evaluate(c, f, contacts);  // one pass of the pair loop
    o.n = c.size();
    o.phi = c.packing_fraction();
    o.gamma = c.box.strain();
    o.energy = r.energy / c.size();
    o.stress = stress_from_virial(r.virial, c.box.area());
    o.pressure = pressure_from_stress(o.stress);
    o.sigma_xy = o.stress(0, 1);
    o.mean_force = mean_force(f);
    fill_contact_observables(c.size(), contacts, o);
    if (contacts_out) *contacts_out = std::move(contacts);
    return o;
}

FramePtr make_frame(const Configuration& c, EnergyModel& model, const std::string& protocol,
                    long index, long step, const MinimizeResult* fire) {
    return build_frame(c, model, protocol, index, step, fire);
}

std::shared_ptr<Frame> build_frame(const Configuration& c, EnergyModel& model,
                                   const std::string& protocol, long index, long step,
                                   const MinimizeResult* fire) {
    auto fr = std::make_shared<Frame>();
    fr->index = index;
    fr->step = step;
    fr->protocol = protocol;
    fr->obs = measure(c, model, &fr->contacts);
    if (fire) {
        fr->obs.iterations = fire->iterations;
        fr->obs.newton_solves = fire->newton_stats.solves;
        fr->obs.stop_reason = to_string(fire->reason);
    }
    fr->config = c.wrapped();
    // Not part of a shear run: applied strain 0. shear() sets its run's origin on its frames.
    fr->strain_origin = fr->obs.gamma;
    return fr;
}

}  // namespace jam
