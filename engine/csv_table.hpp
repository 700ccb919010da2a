// The one CSV reader: a table with a header line of column names, read by column name. The
// sweep tables (sweep/ensemble.cpp writes them) are read with it by the figures
// (sweep/curves.hpp) and the benchmark reports (bench/csv_rows.hpp). It parses a stream;
// opening a file (and gunzipping it) is storage's: io::read_csv_table, storage/table_files.hpp.
#pragma once

#include <cstddef>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace jam {

// A CSV table: a header line of column names, then rows. Cells are kept as numbers (NaN for
// "nan", empty or non-numeric cells) and as text. Quoted cells may hold commas.
class CsvTable {
  public:
    // Throws InputError naming `source` (the file, in error messages) when the text is
    // malformed.
    static CsvTable parse(std::istream& in, const std::string& source);

    const std::string& source() const { return source_; }
    const std::vector<std::string>& columns() const { return names_; }
    std::size_t rows() const { return rows_; }
    bool has(const std::string& column) const { return index_.count(column) != 0; }
    // The column's values; throws InputError naming the file and the column when it is absent.
    const std::vector<double>& col(const std::string& column) const;
    const std::vector<std::string>& text(const std::string& column) const;
    // The column, or `fill` in every row when the file lacks it (older sweeps lack gamma_s).
    std::vector<double> col_or(const std::string& column, double fill) const;
    // Throws one InputError naming the file and every absent column.
    void require(const std::vector<std::string>& columns) const;

  private:
    std::size_t column_index(const std::string& column) const;
    std::string source_;
    std::vector<std::string> names_;
    std::map<std::string, std::size_t> index_;
    std::vector<std::vector<double>> values_;
    std::vector<std::vector<std::string>> texts_;
    std::size_t rows_ = 0;
};

}  // namespace jam
