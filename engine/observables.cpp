#include "engine/observables.hpp"

namespace jam {

const std::vector<ObservableField>& observable_fields() {
    using O = Observables;
    using F = ObservableField;
    constexpr unsigned kRecordCsv = F::kRecord | F::kShearCsv;
    // The record fields come in the order of the sweep's shear.csv columns and the MPI wire
    // (both fixed before this table; scripts read them). newton_solves came after the shear.csv
    // columns were fixed: it travels over MPI only. stop_reason is text: run files keep it in a
    // string dataset of its own (run_layout.hpp, kStopReason).
    static const std::vector<ObservableField> table = {
        {"n", &O::n, "", nullptr, F::kRunFile | F::kShow},
        {"gamma", &O::gamma, "box strain (Lees-Edwards offset / L_y)"},
        {"dgamma", &O::dgamma, "", nullptr, F::kRunFile | kRecordCsv},
        {"sigma_xy", &O::sigma_xy, "eps/sigma_S^2", "sigma_xy"},
        {"pressure", &O::pressure, "eps/sigma_S^2", "pressure"},
        {"energy", &O::energy, "eps per particle", "energy"},
        {"phi", &O::phi, "", "phi"},
        {"z", &O::z, "contacts per non-rattler", "z"},
        {"n_contacts", &O::n_contacts, "", "contacts"},
        {"n_rattlers", &O::n_rattlers},
        {"n_contacts_nr", &O::n_contacts_nr, "between non-rattlers", nullptr,
         F::kRunFile | F::kShow},
        {"contacts_made", &O::contacts_made, "", nullptr, F::kRunFile | kRecordCsv},
        {"contacts_broken", &O::contacts_broken, "", nullptr, F::kRunFile | kRecordCsv},
        {"plastic", &O::plastic, "", nullptr, F::kRunFile | kRecordCsv, "plastic_event"},
        {"mean_force", &O::mean_force, "eps/sigma_S", nullptr, F::kRunFile | F::kShow},
        {"iterations", &O::iterations},
        {"stop_reason", &O::stop_reason, "", nullptr, kRecordCsv | F::kShow},
        {"newton_solves", &O::newton_solves, "", nullptr, F::kRecord},
    };
    return table;
}

std::vector<int> contact_numbers(int n, const ContactList& contacts) {
    std::vector<int> z(n, 0);
    for (const Contact& k : contacts) {
        ++z[k.i];
        ++z[k.j];
    }
    return z;
}

std::vector<bool> find_rattlers(int n, const ContactList& contacts, int min_contacts) {
    std::vector<bool> rattler(n, false);
    std::vector<int> z = contact_numbers(n, contacts);
    // Adjacency for the iterative removal.
    std::vector<std::vector<int>> adj(n);
    for (const Contact& k : contacts) {
        adj[k.i].push_back(k.j);
        adj[k.j].push_back(k.i);
    }
    std::vector<int> queue;
    for (int j = 0; j < n; ++j)
        if (z[j] < min_contacts) {
            rattler[j] = true;
            queue.push_back(j);
        }
    while (!queue.empty()) {
        const int j = queue.back();
        queue.pop_back();
        for (int k : adj[j]) {
            if (rattler[k]) continue;
            if (--z[k] < min_contacts) {
                rattler[k] = true;
                queue.push_back(k);
            }
        }
    }
    return rattler;
}

std::vector<double> particle_pressure(const Configuration& c, const ContactList& contacts) {
    std::vector<double> p(c.size(), 0.0);
    for (const Contact& k : contacts) {
        const double rf = k.rij.norm() * k.force;
        p[k.i] += rf;
        p[k.j] += rf;
    }
    for (int j = 0; j < c.size(); ++j) {
        const double a = kPi / 4.0 * c.diameters[j] * c.diameters[j];
        p[j] /= 4.0 * a;
    }
    return p;
}

void fill_contact_observables(int n, const ContactList& contacts, Observables& obs) {
    const std::vector<bool> rattler = find_rattlers(n, contacts);
    int nr = 0;
    for (bool r : rattler) nr += r;
    int nc_nr = 0;
    for (const Contact& k : contacts) nc_nr += !rattler[k.i] && !rattler[k.j];
    obs.n_rattlers = nr;
    obs.n_contacts = static_cast<int>(contacts.size());
    obs.n_contacts_nr = nc_nr;
    obs.z = (n - nr) > 0 ? 2.0 * nc_nr / (n - nr) : 0.0;
}

}  // namespace jam
