#include "engine/io/run_layout.hpp"

namespace jam::io::layout {

const std::vector<Scalar>& scalars() {
    // Order is the CSV column order. "gamma" is the observable; time is the box strain.
    static const std::vector<Scalar> table = {
        {"gamma", Scalar::F64, [](const Frame& f) { return f.obs.gamma; },
         [](Frame& f, double v) { f.obs.gamma = v; }},
        {"dgamma", Scalar::F64, [](const Frame& f) { return f.dgamma; },
         [](Frame& f, double v) { f.dgamma = v; }},
        {"phi", Scalar::F64, [](const Frame& f) { return f.obs.phi; },
         [](Frame& f, double v) { f.obs.phi = v; }},
        {"energy", Scalar::F64, [](const Frame& f) { return f.obs.energy; },
         [](Frame& f, double v) { f.obs.energy = v; }},
        {"pressure", Scalar::F64, [](const Frame& f) { return f.obs.pressure; },
         [](Frame& f, double v) { f.obs.pressure = v; }},
        {"sigma_xy", Scalar::F64, [](const Frame& f) { return f.obs.sigma_xy; },
         [](Frame& f, double v) { f.obs.sigma_xy = v; }},
        {"z", Scalar::F64, [](const Frame& f) { return f.obs.z; },
         [](Frame& f, double v) { f.obs.z = v; }},
        {"n", Scalar::I32, [](const Frame& f) { return double(f.obs.n); },
         [](Frame& f, double v) { f.obs.n = int(v); }},
        {"n_rattlers", Scalar::I32, [](const Frame& f) { return double(f.obs.n_rattlers); },
         [](Frame& f, double v) { f.obs.n_rattlers = int(v); }},
        {"n_contacts", Scalar::I32, [](const Frame& f) { return double(f.obs.n_contacts); },
         [](Frame& f, double v) { f.obs.n_contacts = int(v); }},
        {"n_contacts_nr", Scalar::I32, [](const Frame& f) { return double(f.obs.n_contacts_nr); },
         [](Frame& f, double v) { f.obs.n_contacts_nr = int(v); }},
        {"mean_force", Scalar::F64, [](const Frame& f) { return f.obs.mean_force; },
         [](Frame& f, double v) { f.obs.mean_force = v; }},
        {"iterations", Scalar::I64, [](const Frame& f) { return double(f.obs.iterations); },
         [](Frame& f, double v) { f.obs.iterations = long(v); }},
        {"contacts_made", Scalar::I32, [](const Frame& f) { return double(f.contacts_made); },
         [](Frame& f, double v) { f.contacts_made = int(v); }},
        {"contacts_broken", Scalar::I32, [](const Frame& f) { return double(f.contacts_broken); },
         [](Frame& f, double v) { f.contacts_broken = int(v); }},
        {"plastic_event", Scalar::I32, [](const Frame& f) { return f.plastic_event ? 1.0 : 0.0; },
         [](Frame& f, double v) { f.plastic_event = v != 0; }},
        {"protocol_step", Scalar::I64, [](const Frame& f) { return double(f.step); },
         [](Frame& f, double v) { f.step = long(v); }},
        // Box strain where the frame's protocol started: applied strain = gamma - this.
        {"strain_origin", Scalar::F64, [](const Frame& f) { return f.strain_origin; },
         [](Frame& f, double v) { f.strain_origin = v; }},
    };
    return table;
}

const std::vector<RigidityScalar>& rigidity_scalars() {
    using R = RigidityResult;
    static const std::vector<RigidityScalar> table = {
        {"rigid_largest_cluster_fraction", Scalar::F64,
         [](const R& r) { return r.largest_cluster_fraction; }},
        {"rigid_largest_cluster", Scalar::I32,
         [](const R& r) { return double(r.largest_cluster); }},
        {"rigid_clusters", Scalar::I32, [](const R& r) { return double(r.n_clusters); }},
        {"rigid_percolates", Scalar::I32, [](const R& r) { return r.percolates ? 1.0 : 0.0; }},
        {"floppy_modes", Scalar::I32, [](const R& r) { return double(r.floppy_modes); }},
        {"redundant_bonds", Scalar::I32, [](const R& r) { return double(r.redundant_bonds); }},
    };
    return table;
}

}  // namespace jam::io::layout
