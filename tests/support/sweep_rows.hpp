// Synthetic sweep tables for the fit and table-reading tests: shear.csv rows with known power
// laws, and a CsvTable parsed from text.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "engine/csv_table.hpp"

namespace jam::test {

inline const char* const kShearHeader =
    "replica,phi_max,dphi,step,gamma,phi,pressure,sigma_xy,energy\n";

// shear.csv rows of one run: P = a_p gamma^1.5 (U = a_u gamma^3) on log-spaced strains from
// gamma0 (step 0 carries the start strain, as a shear-stabilised state does).
inline void add_run(std::ostringstream& os, int replica, double phi_max, double dphi, double phi,
                    double a_p, double a_u, double gamma0) {
    os.precision(17);
    for (int step = 0; step <= 40; ++step) {
        const double g = step == 0 ? 0.0 : 1e-4 * std::pow(10.0, step / 10.0);  // 1e-4 .. 1
        os << replica << ',' << phi_max << ',' << dphi << ',' << step << ',' << gamma0 + g << ','
           << phi << ',' << a_p * std::pow(g, 1.5) << ',' << 0.1 * a_p * std::pow(g, 1.5) << ','
           << a_u * std::pow(g, 3.0) << '\n';
    }
}

inline CsvTable table(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return CsvTable::parse(in, name);
}

}  // namespace jam::test
