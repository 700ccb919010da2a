#include "engine/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "engine/errors.hpp"

namespace jam {

namespace {

// Splits one CSV line; double quotes protect commas and "" is a literal quote.
std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char c = line[k];
        if (quoted) {
            if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
                out.back() += '"';
                ++k;
            } else if (c == '"') {
                quoted = false;
            } else {
                out.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else if (c != '\r') {
            out.back() += c;
        }
    }
    return out;
}

double to_number(const std::string& s) {
    if (s.empty()) return NAN;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);  // accepts "nan", "inf", "-0"
    if (end == s.c_str() || *end != '\0') return NAN;
    return v;
}

}  // namespace

CsvTable CsvTable::parse(std::istream& in, const std::string& source) {
    CsvTable t;
    t.source_ = source;
    std::string line;
    if (!std::getline(in, line) || line.empty())
        throw InputError(source + ": empty table (no header line)");
    t.names_ = split_csv(line);
    for (std::size_t c = 0; c < t.names_.size(); ++c) {
        if (t.names_[c].empty())
            throw InputError(source + ":1: column " + std::to_string(c + 1) + " has no name");
        if (!t.index_.emplace(t.names_[c], c).second)
            throw InputError(source + ":1: column '" + t.names_[c] + "' appears twice");
    }
    t.values_.resize(t.names_.size());
    t.texts_.resize(t.names_.size());
    long line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line == "\r") continue;
        std::vector<std::string> cells = split_csv(line);
        // A repeated header (a partial table appended to by a resumed run) is skipped.
        if (cells == t.names_) continue;
        if (cells.size() != t.names_.size())
            throw InputError(source + ":" + std::to_string(line_no) + ": " +
                             std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(t.names_.size()));
        for (std::size_t c = 0; c < cells.size(); ++c) {
            t.values_[c].push_back(to_number(cells[c]));
            t.texts_[c].push_back(std::move(cells[c]));
        }
        ++t.rows_;
    }
    return t;
}

std::size_t CsvTable::column_index(const std::string& column) const {
    const auto it = index_.find(column);
    if (it == index_.end()) {
        std::string have;
        for (const std::string& n : names_) have += (have.empty() ? "" : ", ") + n;
        throw InputError(source_ + ": no column '" + column + "' (columns: " + have + ")");
    }
    return it->second;
}

const std::vector<double>& CsvTable::col(const std::string& column) const {
    return values_[column_index(column)];
}

const std::vector<std::string>& CsvTable::text(const std::string& column) const {
    return texts_[column_index(column)];
}

std::vector<double> CsvTable::col_or(const std::string& column, double fill) const {
    return has(column) ? col(column) : std::vector<double>(rows_, fill);
}

void CsvTable::require(const std::vector<std::string>& columns) const {
    std::string missing;
    for (const std::string& c : columns)
        if (!has(c)) missing += (missing.empty() ? "'" : ", '") + c + "'";
    if (!missing.empty()) throw InputError(source_ + ": missing column(s) " + missing);
}

}  // namespace jam
