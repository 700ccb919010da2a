// contacts and rigidity: the contact network of a configuration and its rigid clusters (the
// console's `analyze rigidity`: engine/analysis/rigidity.hpp) as numpy arrays, per contact and
// per particle.
#include "engine/analysis/rigidity.hpp"
#include "engine/measure.hpp"
#include "engine/model_params.hpp"
#include "python/bindings.hpp"
#include "python/keys.hpp"

namespace jam::python {

namespace {

// The contact list's columns: i, j (i < j), force (-dU/dr > 0), overlap (1 - r/s), rij (M x 2,
// minimum image r_j - r_i).
py::dict contact_arrays(const ContactList& list) {
    const auto m = static_cast<py::ssize_t>(list.size());
    py::array_t<int> i(m), j(m);
    py::array_t<double> force(m), overlap(m), rij({m, py::ssize_t{2}});
    auto wi = i.mutable_unchecked<1>(), wj = j.mutable_unchecked<1>();
    auto wf = force.mutable_unchecked<1>(), wo = overlap.mutable_unchecked<1>();
    auto wr = rij.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < m; ++k) {
        const Contact& ct = list[k];
        wi(k) = ct.i, wj(k) = ct.j, wf(k) = ct.force, wo(k) = ct.overlap;
        wr(k, 0) = ct.rij.x(), wr(k, 1) = ct.rij.y();
    }
    py::dict d;
    d["i"] = i, d["j"] = j, d["force"] = force, d["overlap"] = overlap, d["rij"] = rij;
    return d;
}

ContactList contact_list(const Configuration& c) {
    c.validate();
    py::gil_scoped_release release;
    EnergyModel model = make_energy_model(ModelParams{});
    return model.contacts(c);
}

py::dict contacts(py::object conf) { return contact_arrays(contact_list(configuration_of(conf))); }

py::dict rigidity(py::object conf, double min_force) {
    const Configuration& c = configuration_of(conf);
    check_key("analyze", {"min_force", 0}, min_force);  // tui/commands/analyze.cpp
    RigidityParams p;
    p.min_force = min_force;
    const ContactList list = contact_list(c);
    RigidityResult r;
    {
        py::gil_scoped_release release;
        r = rigid_clusters(c, list, p);
    }
    // The console's `analyze rigidity --json` numbers, then the per-particle and per-contact
    // arrays.
    py::dict d;
    d["n"] = r.n, d["n_rattlers"] = r.n_rattlers, d["n_network"] = r.n_network;
    d["n_bonds"] = r.n_bonds, d["independent_bonds"] = r.independent_bonds;
    d["redundant_bonds"] = r.redundant_bonds, d["n_clusters"] = r.n_clusters;
    d["largest_cluster"] = r.largest_cluster;
    d["largest_cluster_fraction"] = r.largest_cluster_fraction;
    d["percolates"] = r.percolates, d["floppy_modes"] = r.floppy_modes;
    d["free_dof"] = r.free_dof;
    const auto n = static_cast<py::ssize_t>(r.cluster_of.size());
    py::array_t<int> cluster_of(n);
    py::array_t<bool> rattler(n);
    auto wc = cluster_of.mutable_unchecked<1>();
    auto wr = rattler.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < n; ++k) wc(k) = r.cluster_of[k], wr(k) = r.rattler[k];
    d["cluster_of"] = cluster_of;
    d["rattler"] = rattler;
    d["bond_cluster"] =
        py::array_t<int>(static_cast<py::ssize_t>(r.bond_cluster.size()), r.bond_cluster.data());
    py::list sizes;
    for (const RigidCluster& k : r.clusters) sizes.append(k.particles.size());
    d["cluster_sizes"] = py::array_t<std::int64_t>(sizes);
    d["contacts"] = contact_arrays(list);
    return d;
}

}  // namespace

void bind_analysis(py::module_& m) {
    using namespace pybind11::literals;
    m.def("contacts", &contacts, "c"_a,
          "The contacts of c as arrays: i, j (i < j), force (-dU/dr > 0), overlap (1 - r/s) "
          "and rij (M x 2, minimum-image r_j - r_i).");
    m.def("rigidity", &rigidity, "c"_a, py::kw_only(), "min_force"_a = 1e-10,
          "Rigid clusters by the pebble game (the console's `analyze rigidity`): its numbers, "
          "cluster_of (per particle: the index of its largest cluster of >= 3 disks, -1 if "
          "none), rattler (per particle), bond_cluster (per contact of `contacts`), "
          "cluster_sizes (largest first).");
}

}  // namespace jam::python
