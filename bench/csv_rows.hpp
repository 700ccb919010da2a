// The benchmark programs' view of a CSV table: rows as column -> text. An unreadable or
// malformed file ends the program with a message (these are command-line tools).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "engine/csv_table.hpp"
#include "storage/table_files.hpp"

namespace jam::bench {

using CsvRow = std::map<std::string, std::string>;

// Rows of a CSV file (plain or gzipped), read with storage's reader (storage/table_files.hpp).
inline std::vector<CsvRow> read_csv(const std::string& path) {
    CsvTable t;
    try {
        t = io::read_csv_table(path);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        std::exit(2);
    }
    std::vector<CsvRow> rows(t.rows());
    for (const std::string& c : t.columns()) {
        const std::vector<std::string>& cells = t.text(c);
        for (size_t i = 0; i < rows.size(); ++i) rows[i][c] = cells[i];
    }
    return rows;
}

// A numeric column of a row; NaN if absent or empty.
inline double num(const CsvRow& r, const std::string& k) {
    const auto it = r.find(k);
    return it == r.end() || it->second.empty() ? NAN : std::stod(it->second);
}

}  // namespace jam::bench
