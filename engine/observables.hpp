// Measured quantities of a configuration. Sign conventions: stress sigma_ab =
// (1/A) sum_{pairs} r^a r^b U'(r)/r (negative for repulsion; DESIGN.md corrects the paper's Eq. 3);
// pressure P = -(sigma_xx + sigma_yy)/2 > 0 for repulsion; energy per particle.
#pragma once

#include <string>
#include <variant>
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
    // Set by the shear protocols (zero elsewhere):
    double dgamma = 0;        // box strain increment of the step that led here
    int contacts_made = 0;    // contacts present now but not in the previous frame
    int contacts_broken = 0;  // contacts present in the previous frame but not now
    bool plastic = false;     // stress drop beyond the elastic expectation
};

// One scalar of Observables, declared once in observable_fields(). Every list of the scalars is
// that table, filtered by `views`, in its order: run files (/observables/NAME) and their CSV
// export (storage/run_layout.cpp); shear records, i.e. the sweep's shear.csv, the MPI replica
// records and the console history (engine/protocols/shear_record.cpp); the rows and JSON fields
// of `show` (tui/commands/observables.cpp); the words of `plot Y` (tui/session/history.hpp).
// A new scalar is a member above, computed in observables.cpp or measure.cpp, and one entry in
// the table.
struct ObservableField {
    using Member = std::variant<long Observables::*, int Observables::*, double Observables::*,
                                bool Observables::*, std::string Observables::*>;
    enum View : unsigned {
        kRunFile = 1,   // a dataset of run files and a column of their CSV export (numbers only)
        kRecord = 2,    // a field of ShearRecord: MPI replica records, the console history
        kShearCsv = 4,  // a column of the sweep's shear.csv (a record field too)
        kShow = 8,      // a row and a JSON field of `show`
        kEverywhere = 15,
    };
    const char* name;       // CSV column, record field, `show` row and JSON key, run-file dataset
    Member member;          // its type is its type on disk and on the MPI wire
    const char* unit = "";  // what `show` prints after the value
    const char* plot = nullptr;  // the `plot Y` word, if it is plotted against the applied strain
    unsigned views = kEverywhere;
    const char* run_name = nullptr;  // its dataset name in run files where that differs
    const char* run_file_name() const { return run_name ? run_name : name; }
};
const std::vector<ObservableField>& observable_fields();

// Calls fn(value) with a reference to the field's member of o (long&, int&, double&, bool& or
// std::string&; const for const o).
template <class Obs, class Fn>
void visit_observable(Obs& o, const ObservableField& f, Fn&& fn) {
    std::visit([&](auto m) { fn(o.*m); }, f.member);
}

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
