#include "storage/table_files.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include <zlib.h>

#include "engine/errors.hpp"

namespace jam::io {

namespace {

// The whole of a gzip file, decompressed.
std::string read_gzip(const std::string& path) {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) throw InputError(path + ": cannot open the table");
    std::string out;
    char buf[1 << 16];
    int n = 0;
    while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
    int err = Z_OK;
    const std::string why = n < 0 ? gzerror(f, &err) : "";
    const int closed = gzclose(f);
    if (n < 0 || closed != Z_OK)
        throw InputError(path + ": not a readable gzip table" +
                         (why.empty() ? "" : " (" + why + ")"));
    return out;
}

}  // namespace

CsvTable read_csv_table(const std::string& path) {
    if (path.ends_with(".gz")) {
        std::istringstream in(read_gzip(path));
        return CsvTable::parse(in, path);
    }
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the table");
    return CsvTable::parse(in, path);
}

std::string sweep_table_file(const std::string& dir, const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path final_table = fs::path(dir) / (name + ".csv");
    if (fs::exists(final_table)) return final_table.string();
    const fs::path kept = fs::path(dir) / (name + ".csv.gz");  // as docs/data keeps large tables
    if (fs::exists(kept)) return kept.string();
    const fs::path partial =
        fs::path(dir) / (name == "replicas" ? std::string("partial.csv") : "partial_" + name + ".csv");
    std::error_code ec;
    if (fs::exists(partial) && fs::file_size(partial, ec) > 0) return partial.string();
    return "";
}

SweepTables load_sweep_tables(const std::string& dir) {
    if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": not a directory");
    SweepTables t;
    t.dir = dir;
    auto load = [&](std::optional<CsvTable>& slot, const char* name) {
        const std::string f = sweep_table_file(dir, name);
        if (!f.empty()) slot = read_csv_table(f);
    };
    load(t.replicas, "replicas");
    load(t.aggregate, "aggregate");
    load(t.training, "training");
    load(t.shear, "shear");
    load(t.phij, "phij");
    load(t.np_shear, "np_shear");
    return t;
}

}  // namespace jam::io
