// CSV tables on disk: one table file, plain or gzipped, and the tables of a sweep directory
// (sweep/records.cpp writes them to streams; mpi/ and tui/ put them in files). The
// engine parses a table from a stream (engine/csv_table.hpp) and never opens one.
//   const jam::io::SweepTables t = jam::io::load_sweep_tables("docs/data/n1156_shear");
//   const jam::CsvTable r = jam::io::read_csv_table("docs/data/n1156_shear/replicas.csv");
#pragma once

#include <optional>
#include <string>

#include "engine/csv_table.hpp"

namespace jam::io {

// The tables of one sweep directory (load_sweep_tables); a table the directory lacks stays
// empty. While a sweep runs (or after it was cut short) its partial tables stand in for the
// final ones. The sweep pipeline (sweep/) writes and reduces them.
struct SweepTables {
    std::string dir;
    std::optional<CsvTable> replicas, aggregate, training, shear, phij, np_shear;
};

// Throws InputError naming the path when the file cannot be read or is malformed. A path ending
// in ".gz" is read through zlib (the kept tables in docs/data are gzipped); a truncated or
// corrupt gzip file is an error, not a shorter table.
CsvTable read_csv_table(const std::string& path);

// The file of a sweep table in dir (name: "replicas", "shear", "phij", "np_shear", ...): NAME.csv,
// or NAME.csv.gz (how docs/data keeps the large ones), or else, while a sweep runs or after it
// was cut short, its partial table (partial.csv for the replicas, partial_NAME.csv for the
// others) unless it is empty (no replica finished yet); "" when there is none.
std::string sweep_table_file(const std::string& dir, const std::string& name);

// The tables of one sweep directory (sweep_table_file for each); absent files stay empty.
// Throws InputError when dir is not a directory or a table cannot be read.
SweepTables load_sweep_tables(const std::string& dir);

}  // namespace jam::io
