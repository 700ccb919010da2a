// Exact linear-response shear modulus from the Hessian (rattlers removed):
//   G = (1/A) [ d2U/dgamma2 |_affine  -  Xi^T H^+ Xi ],   Xi_j = d2U / dr_j dgamma,
// the affine Born term minus the non-affine relaxation (Maloney & Lemaitre, PRE 74, 016118
// (2006)). H^+ acts on the space orthogonal to the two global translations; solved with Eigen's
// conjugate gradient on the sparse Hessian.
#pragma once

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"

namespace jam {

struct LinearResponse {
    double g = 0;         // shear modulus (eps / sigma_S^2)
    double g_affine = 0;  // Born (affine) part
    double bulk = 0;      // bulk modulus K = A d2U/dA2 (affine minus non-affine), same method
    int n_rattlers = 0;
    int cg_iterations = 0;
    double cg_error = 0;
};

LinearResponse linear_response(const Configuration& c, EnergyModel& model);

}  // namespace jam
