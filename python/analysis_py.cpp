// contacts, rigidity, d2min and force_stats: the contact network of a configuration and the
// console's analyses of it (`analyze rigidity|d2min|forces`, engine/analysis/) as the numbers of
// their --json reports and numpy arrays per particle and per contact. Keys, defaults and ranges
// are the console's (python/keys.hpp).
#include <algorithm>
#include <numeric>

#include <pybind11/stl.h>

#include "engine/analysis/d2min.hpp"
#include "engine/analysis/force_stats.hpp"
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
    rigidity_table().check("min_force", min_force);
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

// The frame of c the console's analyses work on: contacts and observables measured with the
// default energy model (the console's session model).
FramePtr frame_of(const Configuration& c) {
    c.validate();
    py::gil_scoped_release release;
    EnergyModel model = make_energy_model(ModelParams{});
    return make_frame(c, model, "state", 0, 0);
}

py::array_t<double> mat2(const Mat2& m) {
    py::array_t<double> a({2, 2});
    auto w = a.mutable_unchecked<2>();
    for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 2; ++k) w(r, k) = m(r, k);
    return a;
}

py::array_t<int> pairs(const std::vector<std::pair<int, int>>& v) {
    py::array_t<int> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
    auto w = a.mutable_unchecked<2>();
    for (size_t k = 0; k < v.size(); ++k) w(k, 0) = v[k].first, w(k, 1) = v[k].second;
    return a;
}

py::dict d2min(py::object from_conf, py::object to_conf, double radius, long long top) {
    const KeyTable& t = d2min_table();
    t.check("radius", radius);
    t.check("top", static_cast<double>(top));
    const Configuration& a = configuration_of(from_conf);
    const Configuration& b = configuration_of(to_conf);
    if (a.size() != b.size())
        throw py::value_error("analyze d2min: the configurations have " +
                              std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                              " particles (D2_min compares one packing at two strains)");
    D2minParams p;
    p.radius = radius;
    throw_if_problems(p.problems(), "analyze d2min");
    const FramePtr fa = frame_of(a), fb = frame_of(b);
    D2minResult r;
    {
        py::gil_scoped_release release;
        r = jam::d2min(*fa, *fb, p);
    }
    // The console's `analyze d2min --json` numbers (tui/commands/analyze.cpp), then the arrays.
    const int n = static_cast<int>(r.d2min.size());
    const std::vector<int> order = largest_d2min(r, static_cast<int>(top));
    const int ntop = static_cast<int>(order.size());
    const double umean = r.nonaffine_mean, umax = r.nonaffine_max;
    py::dict d;
    d["gamma_from"] = fa->obs.gamma, d["gamma_to"] = fb->obs.gamma;
    d["radius"] = radius, d["n"] = n, d["d2min_mean"] = r.mean, d["d2min_max"] = r.max;
    d["d2min_argmax"] = r.argmax, d["nonaffine_mean"] = umean, d["nonaffine_max"] = umax;
    d["contacts_made"] = static_cast<int>(r.made.size());
    d["contacts_broken"] = static_cast<int>(r.broken.size());
    d["top"] = py::array_t<int>(ntop, order.data());
    d["made"] = pairs(r.made), d["broken"] = pairs(r.broken);
    py::array_t<double> values(n), nonaffine({static_cast<py::ssize_t>(n), py::ssize_t{2}});
    py::array_t<int> neighbours(n);
    py::array_t<bool> defined(n);
    auto wv = values.mutable_unchecked<1>();
    auto wn = nonaffine.mutable_unchecked<2>();
    auto wk = neighbours.mutable_unchecked<1>();
    auto wd = defined.mutable_unchecked<1>();
    for (int i = 0; i < n; ++i) {
        wv(i) = r.d2min[i], wk(i) = r.neighbours[i], wd(i) = r.defined[i];
        wn(i, 0) = r.nonaffine(0, i), wn(i, 1) = r.nonaffine(1, i);
    }
    d["d2min"] = values, d["nonaffine"] = nonaffine, d["neighbours"] = neighbours;
    d["defined"] = defined, d["affine"] = mat2(r.affine);
    return d;
}

py::dict fabric_dict(const Fabric& f) {
    py::dict d;
    d["contacts"] = f.contacts, d["tensor"] = mat2(f.tensor);
    d["anisotropy"] = f.anisotropy, d["angle_deg"] = f.angle_deg;
    return d;
}

py::dict force_stats(py::object conf, long long bins, double max_ratio) {
    const KeyTable& t = forces_table();
    t.check("bins", static_cast<double>(bins));
    t.check("max_ratio", max_ratio);
    ForceStatsParams p;
    p.bins = static_cast<int>(bins);
    p.max_ratio = max_ratio;
    throw_if_problems(p.problems(), "analyze forces");
    const FramePtr f = frame_of(configuration_of(conf));
    ForceStats s;
    {
        py::gil_scoped_release release;
        s = jam::force_stats(*f, p);
    }
    // The console's `analyze forces --json` keys (tui/commands/analyze.cpp), then the contacts.
    py::dict d;
    d["gamma"] = f->obs.gamma;
    d["n_contacts"] = s.n_contacts, d["mean_force"] = s.mean, d["max_force"] = s.max;
    d["max_ratio"] = s.max_ratio;
    d["edges"] = py::array_t<double>(static_cast<py::ssize_t>(s.edges.size()), s.edges.data());
    d["density"] =
        py::array_t<double>(static_cast<py::ssize_t>(s.density.size()), s.density.data());
    d["count"] = py::array_t<int>(static_cast<py::ssize_t>(s.count.size()), s.count.data());
    py::list tail;
    for (size_t k = 0; k < s.tail_thresholds.size(); ++k) {
        py::dict q;
        q["above"] = s.tail_thresholds[k], q["fraction"] = s.tail_fraction[k];
        tail.append(q);
    }
    d["tail"] = tail, d["tail_beta"] = s.tail_beta;
    d["n_strong"] = s.n_strong, d["n_weak"] = s.n_weak;
    d["strong_force_share"] = s.strong_force_share;
    d["strong_pressure_share"] = s.strong_pressure_share;
    d["fabric"] = fabric_dict(s.all), d["fabric_strong"] = fabric_dict(s.strong);
    d["fabric_weak"] = fabric_dict(s.weak);
    py::dict per = contact_arrays(f->contacts);
    const auto m = static_cast<py::ssize_t>(f->contacts.size());
    py::array_t<double> ratio(m);
    auto wr = ratio.mutable_unchecked<1>();
    for (py::ssize_t k = 0; k < m; ++k) wr(k) = s.mean > 0 ? f->contacts[k].force / s.mean : 0.0;
    per["ratio"] = ratio;
    d["contacts"] = per;
    return d;
}

}  // namespace

void bind_analysis(py::module_& m) {
    using namespace pybind11::literals;
    m.def("contacts", &contacts, "c"_a,
          "The contacts of c as arrays: i, j (i < j), force (-dU/dr > 0), overlap (1 - r/s) "
          "and rij (M x 2, minimum-image r_j - r_i).");
    const KeyTable &rk = rigidity_table(), &dk = d2min_table(), &fk = forces_table();
    m.def("rigidity", &rigidity, "c"_a, py::kw_only(), rk.arg("min_force"),
          "Rigid clusters by the pebble game (the console's `analyze rigidity`): its numbers, "
          "cluster_of (per particle: the index of its largest cluster of >= 3 disks, -1 if "
          "none), rattler (per particle), bond_cluster (per contact of `contacts`), "
          "cluster_sizes (largest first).");
    m.def("d2min", &d2min, py::arg("reference"), py::arg("deformed"), py::kw_only(),
          dk.arg("radius"), dk.arg("top"),
          ("D2_min (Falk & Langer) and the non-affine displacements from reference to deformed "
           "(the console's `analyze d2min`, whose from= and to= frames these are): its numbers "
           "(d2min_mean, d2min_max, d2min_argmax, nonaffine_mean, ..., top: the disks with the "
           "largest D2_min), per particle d2min, nonaffine (N x 2), neighbours, defined, and "
           "the affine map F (2 x 2), made and broken contacts (K x 2 pairs i < j).\n\n" +
           dk.doc({"radius", "top"}))
              .c_str());
    m.def("force_stats", &force_stats, "c"_a, py::kw_only(), fk.arg("bins"), fk.arg("max_ratio"),
          ("Contact force statistics (the console's `analyze forces`): its numbers (n_contacts, "
           "mean_force, edges, density, count, tail, tail_beta, strong/weak shares, fabric "
           "tensors) and per contact (contacts: i, j, force, ratio f/<f>, overlap, rij).\n\n" +
           fk.doc({"bins", "max_ratio"}))
              .c_str());
}

}  // namespace jam::python
