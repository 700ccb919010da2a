#include "engine/observables.hpp"

namespace jam {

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
