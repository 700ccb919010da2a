// The CSV tables an ensemble sweep writes (sweep/ensemble.cpp, write_*_csv), read by
// column name, and the reductions the paper's figures need: seed averages with standard errors
// per (phi_MAX, dphi) state point, and seed-averaged shear curves at equal step index (every
// replica of a sweep runs the same strain schedule).
//   SweepTables t = io::load_sweep_tables("/tmp/runs/small");  // storage/table_files.hpp
//   if (t.shear) for (const ShearCurve& c : shear_curves(*t.shear, 1.2)) ...
#pragma once

#include <cmath>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/csv_table.hpp"
#include "storage/table_files.hpp"
#include "sweep/fits.hpp"
#include "sweep/mean_error.hpp"
#include "sweep/records.hpp"

namespace jam::sweep {

// The CSV tables are parsed by the engine's one CSV parser (engine/csv_table.hpp).
using Table = CsvTable;

// The tables of one sweep directory, as storage reads them (storage/table_files.hpp).
using io::SweepTables;

// Sorted distinct values of a column (values within a relative 1e-9 count as equal).
std::vector<double> distinct_values(const Table& t, const std::string& column);

// One state point (phi_MAX, dphi) averaged over seeds: the sweep's Aggregate (its mean and
// error over seeds of each quantity; err NaN for one seed, drawn without an error bar).
using StateStats = Aggregate;
// From replicas.csv / partial.csv, read with the sweep's reader and averaged by jam::aggregate
// (replicas that found no phi_J0 are skipped), so it reproduces aggregate.csv; a missing
// gamma_s column gives NaN.
std::vector<StateStats> state_stats_from_replicas(const Table& replicas);
// From aggregate.csv (phi = phi_j0 + dphi there; gamma_s when the file has it).
std::vector<StateStats> state_stats_from_aggregate(const Table& aggregate);
// Replicas when present (they carry phi), else the aggregate; empty when neither is.
std::vector<StateStats> state_stats(const SweepTables& t);

// A seed-averaged curve against the applied strain. gamma is gamma - gamma(step 0) (the start
// strain of a shear-stabilised state is not zero), averaged over replicas at equal step index;
// only steps every contributing replica reached are kept.
struct ShearCurve {
    double phi_max = 0, dphi = 0;
    int replicas = 0;
    std::vector<double> gamma;
    std::map<std::string, std::vector<Estimate>> values;  // column -> one per step
    const std::vector<Estimate>& at(const std::string& column) const;
};
// shear.csv, grouped by dphi at one phi_MAX, in increasing dphi. `columns` are averaged
// (a column named "mu" is sigma_xy / pressure per replica and step, one named "jammed" 1 where
// the pressure is above kJammedFloor and 0 elsewhere: its mean is the fraction jammed).
std::vector<ShearCurve> shear_curves(const Table& shear, double phi_max,
                                     const std::vector<std::string>& columns = {
                                         "sigma_xy", "pressure", "energy"});
// np_shear.csv: one curve per phi_MAX (dphi = NaN), averaging phi and pressure.
std::vector<ShearCurve> np_shear_curves(const Table& np_shear);

// phi_J(gamma) per phi_MAX averaged over replicas at each gamma of phij.csv.
struct PhiJCurve {
    double phi_max = 0;
    std::vector<double> gamma;
    std::vector<Estimate> phi_j;
};
std::vector<PhiJCurve> phi_j_curves(const Table& phij);

}  // namespace jam::sweep
