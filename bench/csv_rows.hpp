// The benchmark programs' CSV reader: a table with a header line, rows as column -> text.
// An unreadable file ends the program with a message (these are command-line tools).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace jam::bench {

using CsvRow = std::map<std::string, std::string>;

// Rows of a CSV file; a row shorter than the header lacks the missing columns.
inline std::vector<CsvRow> read_csv(const std::string& path) {
    std::ifstream f(path);
    std::string line;
    if (!f || !std::getline(f, line)) {
        std::fprintf(stderr, "cannot read a header line from %s\n", path.c_str());
        std::exit(2);
    }
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) head.push_back(h);
    std::vector<CsvRow> rows;
    while (std::getline(f, line)) {
        if (line.empty()) continue;
        CsvRow row;
        std::stringstream ls(line);
        size_t k = 0;
        for (std::string v; k < head.size() && std::getline(ls, v, ','); ++k) row[head[k]] = v;
        rows.push_back(row);
    }
    return rows;
}

// A numeric column of a row; NaN if absent or empty.
inline double num(const CsvRow& r, const std::string& k) {
    const auto it = r.find(k);
    return it == r.end() || it->second.empty() ? NAN : std::stod(it->second);
}

}  // namespace jam::bench
