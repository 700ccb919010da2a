// CSV of the observable time series: one header line, one row per frame, numbers as %.17g.
// Columns: step, time (= box strain), then every scalar observable of the run file in
// /observables order (gamma, dgamma, phi, energy, pressure, sigma_xy, z, ...), then
// stress_xx, stress_xy, stress_yx, stress_yy, stop_reason, protocol.
#pragma once

#include <string>
#include <vector>

#include "engine/frame.hpp"

namespace jam::io {

class RunReader;

// The header line's column names, in order.
std::vector<std::string> observables_csv_columns();

void write_observables_csv(const std::string& path, const RunReader& run, bool overwrite = false);
void write_observables_csv(const std::string& path, const std::vector<Frame>& frames,
                           bool overwrite = false);

}  // namespace jam::io
