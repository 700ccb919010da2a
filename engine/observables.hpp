// Measured quantities of a configuration. Sign conventions: stress sigma_ab =
// (1/A) sum_{pairs} r^a r^b U'(r)/r (negative for repulsion; DESIGN.md corrects the paper's Eq. 3);
// pressure P = -(sigma_xx + sigma_yy)/2 > 0 for repulsion; energy per particle.
#pragma once

#include <string>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/contact.hpp"
#include "engine/math.hpp"

namespace jam {

struct Observables {
    int n = 0;
    double phi = 0;
    double gamma = 0;
    double energy = 0;  // U_tot / N
    Mat2 stress = Mat2::Zero();
    double pressure = 0;
    double sigma_xy = 0;  // stress(0, 1)
    double z = 0;         // mean contacts per non-rattler
    int n_rattlers = 0;
    int n_contacts = 0;       // all contacts
    int n_contacts_nr = 0;    // contacts between non-rattlers
    double mean_force = 0;    // mean |f_j| over all particles (FIRE convergence measure)
    long iterations = 0;      // minimiser (FIRE) iterations that produced this state
    long newton_solves = 0;   // Newton solves of the same relaxation (0: FIRE alone)
    std::string stop_reason;  // minimiser stop reason
};

// Rattlers: particles with fewer than `min_contacts` (default 3, d+1 in 2D) contacts, removed
// iteratively (removing one can make its neighbours rattlers). Returns a mask (true = rattler).
std::vector<bool> find_rattlers(int n, const ContactList& contacts, int min_contacts = 3);

// Number of contacts per particle.
std::vector<int> contact_numbers(int n, const ContactList& contacts);

// Per-particle pressure p_i = (1/(4 a_i)) sum_j r_ij f_ij, so that sum_i a_i p_i = A P.
std::vector<double> particle_pressure(const Configuration& c, const ContactList& contacts);

// Fills the contact-derived fields (z, n_rattlers, n_contacts, n_contacts_nr) of `obs`.
void fill_contact_observables(int n, const ContactList& contacts, Observables& obs);

}  // namespace jam
