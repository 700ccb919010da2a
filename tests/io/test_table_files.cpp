// CSV tables on disk (storage/table_files.hpp): a table file read by column name, a gzipped
// one as the plain one, and which file of a sweep directory stands for each table.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/errors.hpp"
#include "storage/table_files.hpp"
#include "support/sweep_rows.hpp"

namespace jam::io {
namespace {

const std::string kData = JAM_FIGURE_DATA_DIR;  // tests/data/figures
const std::string kSweep = kData + "/sweep";    // a small sweep with every table
const std::string kOld = kData + "/old";        // an older sweep: no gamma_s, no shear

using test::add_run;
using test::kShearHeader;
using test::table;

TEST(TableFiles, ReadsColumnsByName) {
    const CsvTable t = read_csv_table(kSweep + "/replicas.csv");
    EXPECT_GT(t.rows(), 3u);
    EXPECT_TRUE(t.has("gamma_s"));
    EXPECT_EQ(t.col("phi_max").size(), t.rows());
    EXPECT_EQ(t.columns().front(), "replica");
    // Quoted text cells: the failure column ("" for replicas that finished).
    ASSERT_EQ(t.text("failure").size(), t.rows());
    EXPECT_EQ(t.text("failure").front(), "");
    const CsvTable old = read_csv_table(kOld + "/replicas.csv");
    EXPECT_FALSE(old.has("gamma_s"));
    for (double v : old.col_or("gamma_s", NAN)) EXPECT_TRUE(std::isnan(v));
}

// A sweep still running has only partial tables: they stand in for the final ones (an empty
// one, before any replica finished, counts as absent), and the final ones win once written.
TEST(TableFiles, PartialTablesStandInWhileASweepRuns) {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / "jam_partial_tables";
    fs::remove_all(d);
    fs::create_directories(d);
    fs::copy_file(kSweep + "/replicas.csv", d / "partial.csv");
    fs::copy_file(kSweep + "/shear.csv", d / "partial_shear.csv");
    fs::copy_file(kSweep + "/phij.csv", d / "partial_phij.csv");
    std::ofstream(d / "partial_np_shear.csv").close();  // empty: nothing finished yet
    SweepTables t = load_sweep_tables(d.string());
    ASSERT_TRUE(t.replicas && t.shear && t.phij);
    EXPECT_FALSE(t.np_shear);
    EXPECT_EQ(t.shear->rows(), read_csv_table(kSweep + "/shear.csv").rows());
    {
        std::ofstream f(d / "shear.csv");  // the final table, one run of one step
        f << "replica,phi_max,dphi,step,gamma,phi,pressure,sigma_xy,energy\n0,1.2,0.001,0,0,0.85,1,0,1\n";
    }
    t = load_sweep_tables(d.string());
    EXPECT_EQ(t.shear->rows(), 1u);
    fs::remove_all(d);
}

// docs/data keeps the large tables gzipped: a directory with shear.csv.gz and no shear.csv has
// that table, read to the same cells as the plain file; a plain NAME.csv still wins; a cut-short
// gzip file is an error naming it, not a shorter table.
TEST(TableFiles, KeptGzipTableIsFoundAndReadAsThePlainOne) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "jamscope_sweep_fits_gzip";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ostringstream os;
    os << kShearHeader;
    for (int r = 0; r < 30; ++r) add_run(os, r, 1.2, 1e-3, 0.847, 2.0, 5.0, 0.0);
    const std::string text = os.str();
    const fs::path gz = dir / "shear.csv.gz";
    gzFile f = gzopen(gz.c_str(), "wb9");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(gzwrite(f, text.data(), static_cast<unsigned>(text.size())),
              static_cast<int>(text.size()));
    ASSERT_EQ(gzclose(f), Z_OK);
    ASSERT_EQ(sweep_table_file(dir.string(), "shear"), gz.string());
    const CsvTable plain = table(text, "shear.csv");
    const CsvTable packed = read_csv_table(gz.string());
    ASSERT_EQ(packed.rows(), plain.rows());
    EXPECT_EQ(packed.rows(), 30u * 41u);
    for (const std::string& c : plain.columns()) EXPECT_EQ(packed.text(c), plain.text(c)) << c;

    const auto size = fs::file_size(gz);
    {
        std::string bytes(size, '\0');
        std::ifstream(gz, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
        std::ofstream(dir / "cut.csv.gz", std::ios::binary).write(bytes.data(), size / 2);
    }
    try {
        read_csv_table((dir / "cut.csv.gz").string());
        ADD_FAILURE() << "a truncated gzip table was read";
    } catch (const InputError& e) {
        // Named as a gzip fault, not as whatever the cut left of the last line.
        EXPECT_NE(std::string(e.what()).find("cut.csv.gz: not a readable gzip table"),
                  std::string::npos)
            << e.what();
    }

    std::ofstream(dir / "shear.csv") << kShearHeader;
    EXPECT_EQ(sweep_table_file(dir.string(), "shear"), (dir / "shear.csv").string());
    fs::remove_all(dir);
}

}  // namespace
}  // namespace jam::io
