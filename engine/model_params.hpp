// The pair model of a run, described once: which potential (its exponent and energy scale) and
// the neighbour-list skin. The console's session parameters and a sweep's parameters each hold
// one, and make_energy_model is the one place an EnergyModel is built from it.
#pragma once

#include <string>
#include <vector>

#include "engine/energy_model.hpp"
#include "engine/potentials.hpp"

namespace jam {

struct ModelParams {
    double alpha = 2.0;  // pair exponent: U = eps/alpha (1 - r/s)^alpha (2: harmonic, 2.5: Hertz)
    double eps = 1.0;    // pair energy scale
    double skin = 0.2;   // Verlet skin (sigma_S): a larger skin rebuilds the list less often
    int threads = 1;     // threads inside one replica (results do not depend on it)
    std::vector<std::string> problems() const {
        std::vector<std::string> out;
        if (!(alpha > 1)) out.push_back("alpha must be > 1");
        if (!(eps > 0)) out.push_back("eps must be > 0");
        if (!(skin > 0)) out.push_back("skin must be > 0");
        if (threads < 1) out.push_back("threads must be >= 1");
        return out;
    }
};

// alpha == 2 gives the exact Harmonic struct (make_potential's fast path).
inline EnergyModel make_energy_model(const ModelParams& m) {
    EnergyModel model(make_potential(m.alpha, m.eps), m.skin);
    model.set_threads(m.threads);
    return model;
}

}  // namespace jam
