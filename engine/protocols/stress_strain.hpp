// Analyses of AQS stress-strain records (paper, Figs. 2, 3, 4, 9): the friction coefficient, the
// elastic-to-softening crossover, and whether a state is jammed. (The yield stress is
// ShearResult::yield_stress, aqs_shear.hpp.) The contact-network analyses of a frame are
// engine/analysis/.
#pragma once

#include <vector>

#include "engine/protocols/aqs_shear.hpp"

namespace jam {

// Friction coefficient mu = sigma_xy / P along the records (0 where P <= 0).
std::vector<double> friction_coefficient(const std::vector<ShearRecord>& records);

// Elastic-to-softening crossover strain gamma_s (Fig. 9b): in the elastic regime mu ~ gamma,
// in the softening regime mu ~ gamma^(1/2). gamma_s is where the local log-log slope of mu(gamma)
// (a centred difference over the log-spaced points, relative to the start strain) first falls
// below `slope` (default 3/4, midway), interpolated in log gamma. Returns NaN when the slope never
// falls below it (no softening in the recorded range) or P vanishes (unjammed).
double crossover_strain(const std::vector<ShearRecord>& records, double slope = 0.75);

// The one rule for "jammed": pressure above kJammedFloor, a stress at round-off level, far below
// the P ~ 2e-7 of a jammed state at the paper's smallest dphi (1e-6). The sweep reductions
// (sweep_fits.hpp), the figures and the reproduction report use it.
inline constexpr double kJammedFloor = 1e-9;
inline bool is_jammed(double pressure) { return pressure > kJammedFloor; }

// Shear jamming / melting classification of a stress-strain curve: the fraction of records with
// P above p_jammed (default: is_jammed) in the first and in the last `window` (fraction) of the
// strain range.
struct JammingChange {
    double jammed_fraction_start = 0, jammed_fraction_end = 0;
    bool shear_jamming() const { return jammed_fraction_start < 0.5 && jammed_fraction_end >= 0.5; }
    bool shear_melting() const { return jammed_fraction_start >= 0.5 && jammed_fraction_end < 0.5; }
};
JammingChange jamming_change(const std::vector<ShearRecord>& records,
                             double p_jammed = kJammedFloor, double window = 0.1);

}  // namespace jam
