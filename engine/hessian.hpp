// The Hessian of the energy on the current contact network, shared by the Newton finish of the
// minimiser (engine/newton.hpp) and the linear-response moduli (protocols/linear_response.hpp).
//
// Coordinates. Particle displacements dr_j (lab frame) of the non-rattlers, then optional box
// coordinates, applied in this order (as FIRE's box dofs are, engine/fire.cpp):
//   r  <-  s * S(g) (r + dr),   S(g) = [[1, g], [0, 1]],
// where g is a box strain increment (Box::shear_affine, x += g y) and s an isotropic scale factor
// of the box (Box::scale_affine, dL = (s - 1) L). A pair separation d_jk then becomes
// s S(g) (d_jk + dr_k - dr_j), and with K = U'' n n^T + (U'/r)(1 - n n^T) the pair block,
// e = (d_y, 0) and n = d/r:
//   d2U/dr dr   = +-K                          (the usual pair blocks)
//   d2U/dg2     = e.K.e                        d2U/dr_k dg = K e + U' n_x y_hat   (- on j)
//   d2U/ds2     = d.K.d = U'' r^2              d2U/dr_k ds = K d + U' n           (- on j)
//   d2U/dg ds   = e.K.d + U' n.e
// The U' terms ("stress terms") vanish from the mixed columns only at force balance; the
// affine form (K e, K d) is what the linear-response formulas use. At constant pressure P0 the
// minimised function is the enthalpy U + P0 A s^2, which adds 2 P0 A to d2/ds2.
// FIRE's box coordinates are u = gamma L_y (du = L_y dg) and L_x (dL_x = L_x ds).
//
// Rattlers (fewer than 3 contacts, removed iteratively; observables.hpp) and their contacts are
// left out. Global translations, the two zero modes of the particle block, are removed by
// pinning the lowest-index non-rattler (no dofs) when `pin` is set; otherwise the block is
// singular and the caller projects (linear_response's conjugate gradient).
#pragma once

#include <Eigen/Sparse>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/contact.hpp"
#include "engine/potentials.hpp"

namespace jam {

struct HessianOptions {
    bool shear = false;        // a box-strain coordinate g
    bool dilation = false;     // a box-scale coordinate s
    double pressure = 0;       // P0 of the enthalpy U + P0 A (with dilation; 0: the energy)
    bool pin = true;           // pin one non-rattler (removes translations)
    bool stress_terms = true;  // the exact mixed columns (false: affine K e, K d)
    // Rattlers in contact get dofs too, their contacts only the normal (Gauss-Newton) block
    // U'' n n^T (the tangential U'/r < 0 makes a rattler's exact block indefinite), and their
    // diagonal a shift of rattler_shift * U'': a Newton model that moves a one-contact harmonic
    // rattler exactly to touching in one step, together with the backbone. Not the Hessian.
    bool rattler_model = false;
    double rattler_shift = 1e-6;
    bool lower_only = false;  // store the lower triangle only (what a Cholesky solver reads)
    // Dof numbering: particles in increasing rank[j] (a fill-reducing order, e.g.
    // contact_graph_order); empty: by index. The pinned disk is the lowest-index non-rattler.
    std::vector<int> rank;
};

// A fill-reducing order of the particles (approximate minimum degree on the contact graph,
// Eigen's AMD): rank[j] for every particle. Numbering the dofs in it keeps the Cholesky factor
// of the Hessian sparse while the symbolic analysis runs in natural order.
std::vector<int> contact_graph_order(int n, const ContactList& contacts);

struct Hessian {
    // Particle block over the free particle dofs (symmetric, both triangles stored).
    Eigen::SparseMatrix<double> particles;
    // Mixed columns d2U/dr dq and box block d2U/dq dq' of the box coordinates q (shear first,
    // then dilation); k = 0, 1 or 2 columns.
    Eigen::MatrixXd mixed;  // (particle dofs) x k
    Eigen::MatrixXd box;    // k x k
    std::vector<int> dof;   // first dof of particle j (2 consecutive), -1: no dofs (a rattler
                            // (in contact, with rattler_model: dofs), or the pinned disk)
    std::vector<bool> rattler;
    int pinned = -1;  // the pinned particle (-1: none)
    int n_rattlers = 0;
    int shear_col = -1, dilation_col = -1;  // columns of `mixed` (-1: absent)
    long n_contacts = 0;                    // contacts between non-rattlers (the network assembled)
    int particle_dofs() const { return static_cast<int>(particles.rows()); }
    int box_dofs() const { return static_cast<int>(box.rows()); }
};

// d2U/dr2 and U'(r)/r of the potential at distance r, contact distance s.
struct PairCurvature {
    double k;  // U''(r)
    double t;  // U'(r) / r
    double dudr;
};
PairCurvature pair_curvature(const Potential& pot, double r, double s);

// The Hessian of c on `contacts` (the list EnergyModel::contacts gives for c).
Hessian assemble_hessian(const Configuration& c, const ContactList& contacts, const Potential& pot,
                         const HessianOptions& opt);

}  // namespace jam
