// LAMMPS data/dump, extended XYZ and CSV: hand-written imports, export-then-import identity,
// and bad input (malformed lines, existing targets, a full device).
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "engine/errors.hpp"
#include "storage/csv.hpp"
#include "storage/lammps.hpp"
#include "storage/run_reader.hpp"
#include "storage/text_io.hpp"
#include "storage/xyz.hpp"
#include "engine/observables.hpp"
#include "io/io_test_util.hpp"
#include "support/fixtures.hpp"

namespace jam::io {
namespace {

using test::TempDir;

const std::string kData = JAM_IO_DATA_DIR;

using test::expect_input_error;

// A sheared packing with a large accumulated strain (beyond one box length of shift).
Configuration sheared(double gamma = 1.37) {
    Configuration c = test::random_config(30, 0.85, 11, gamma);
    for (int j = 0; j < c.size(); ++j) c.images(1, j) = (j % 3) - 1;
    return c;
}

TEST(Lammps, ReadsSphereStyleWithTiltAndImages) {
    const Configuration c = read_lammps_data(kData + "/sphere_triclinic.data");
    ASSERT_EQ(c.size(), 4);
    EXPECT_EQ(c.box.lx(), 10.0);
    EXPECT_EQ(c.box.ly(), 8.0);
    EXPECT_EQ(c.box.strain(), 0.25);  // xy / L_y = 2 / 8
    EXPECT_EQ(c.diameters, (VecX(4) << 1.0, 1.0, 1.4, 1.4).finished());
    EXPECT_EQ(c.species, (Eigen::VectorXi(4) << 0, 0, 1, 1).finished());
    EXPECT_EQ(c.positions.col(0), Vec2(1.0, 0.5));  // shifted by (xlo, ylo) = (-1, 2)
    EXPECT_EQ(c.positions.col(1), Vec2(9.5, 7.5));
    EXPECT_EQ(c.positions.col(2), Vec2(5.5, 4.0));
    EXPECT_EQ(c.images.col(2), Eigen::Vector2i(1, -1));
    EXPECT_EQ(c.positions.col(3), Vec2(3.0, 0.0));  // x = 13 wrapped by one L_x
    EXPECT_EQ(c.images.col(3), Eigen::Vector2i(1, 0));
}

TEST(Lammps, AtomicStyleNeedsATypeDiameterMap) {
    const std::string p = kData + "/atomic.data";
    expect_input_error([&] { read_lammps_data(p); }, {p + ":12:", "type -> diameter"});
    LammpsReadOptions opt;
    opt.type_diameters = {{1, 1.0}, {2, 1.4}};
    const Configuration c = read_lammps_data(p, opt);
    ASSERT_EQ(c.size(), 3);
    EXPECT_EQ(c.diameters, (VecX(3) << 1.4, 1.0, 1.4).finished());
    EXPECT_EQ(c.species, (Eigen::VectorXi(3) << 1, 0, 1).finished());
    EXPECT_EQ(c.box.strain(), 0.0);
    opt.type_diameters = {{1, 1.0}};
    expect_input_error([&] { read_lammps_data(p, opt); }, {p + ":12:", "atom type 2"});
}

TEST(Lammps, MalformedInputNamesFileAndLine) {
    const std::string p = kData + "/bad_line.data";
    expect_input_error([&] { read_lammps_data(p); }, {p + ":12:", "oops"});
    TempDir dir;
    const std::string good = test::read_text(kData + "/sphere_triclinic.data");
    struct Case {
        std::string text, fragment;
    } cases[] = {
        {good.substr(0, good.find("3 2 1.4")), "Atoms section has 1 lines"},  // truncated
        {"title\n\n2 atoms\n3 foo bar\n", ":4: unrecognized header"},
        {"title\n\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n\nAtoms # sphere\n\n1 1 1 1 nan 0 0\n",
         ":9: non-finite x"},
        {"title\n\n2 atoms\n0 9 xlo xhi\n0 9 ylo yhi\n\nAtoms # sphere\n\n1 1 1 1 1 1 0\n"
         "1 1 1 1 2 2 0\n",
         ":10: duplicate atom id"},
        {"title\n\n2 atoms\n0 9 xlo xhi\n0 9 ylo yhi\n\nAtoms # sphere\n\n1 1 1 1 1 1\n",
         ":9: Atoms line has 6 columns"},
        {"title\n\n2 atoms\n0 9 xlo xhi\n\nAtoms\n", "lacks 'xlo xhi' or 'ylo yhi'"},
        {"", "empty file"},
    };
    int k = 0;
    for (const auto& cs : cases) {
        const std::string f = dir.file("case" + std::to_string(k++) + ".data");
        test::write_text(f, cs.text);
        SCOPED_TRACE(cs.fragment);
        expect_input_error([&] { read_lammps_data(f); }, {f, cs.fragment});
    }
    expect_input_error([&] { read_lammps_data(dir.file("missing.data")); }, {"no such file"});
}

TEST(Lammps, ExportThenImportIsIdentity) {
    TempDir dir;
    for (double gamma : {0.0, 0.3, 1.37, -2.9}) {
        SCOPED_TRACE(gamma);
        const Configuration c = sheared(gamma);
        const std::string p = dir.file(std::to_string(int(gamma * 100)).append(".data"));
        write_lammps_data(p, c);
        const Configuration back = read_lammps_data(p);
        EXPECT_TRUE(back == c);
        EXPECT_EQ(back.box.strain(), c.box.strain());
        // The tilt written is the reduced shift, which LAMMPS accepts (|xy| <= L_x / 2).
        EXPECT_NE(test::read_text(p).find(text::fmt17(c.box.shift()) + " 0 0 xy xz yz"),
                  std::string::npos);
    }
}

TEST(Lammps, DumpAndDumpLocalContacts) {
    TempDir dir;
    const Frame f = test::make_frame(5, 0.7);
    ASSERT_FALSE(f.contacts.empty());
    {
        LammpsDumpWriter w(dir.file("traj.dump"), dir.file("bonds.dump"));
        w.write(f);
        Frame g = f;
        g.index = 6;
        w.write(g);
        w.finish();
    }
    const std::string dump = test::read_text(dir.file("traj.dump"));
    EXPECT_NE(dump.find("ITEM: BOX BOUNDS xy xz yz pp pp pp\n"), std::string::npos);
    // A box strain past 0.5 reads back as itself, not as the reduced shift's -0.3.
    {
        Frame g = f;
        g.config.box.set_strain(0.7);
        LammpsDumpWriter w(dir.file("tilted.dump"));
        w.write(g);
        w.finish();
        const Configuration back = read_lammps_dump(dir.file("tilted.dump"));
        EXPECT_NEAR(back.box.strain(), 0.7, 1e-14);
        EXPECT_EQ(back.positions, g.config.positions);
    }
    EXPECT_NE(dump.find("ITEM: TIMESTEP\n6\n"), std::string::npos);
    EXPECT_NE(dump.find("ITEM: NUMBER OF ATOMS\n40\n"), std::string::npos);
    EXPECT_NE(dump.find("ITEM: ATOMS id type x y z radius diameter ix iy\n"), std::string::npos);
    const std::string local = test::read_text(dir.file("bonds.dump"));
    EXPECT_NE(local.find("ITEM: NUMBER OF ENTRIES\n" + std::to_string(f.contacts.size())),
              std::string::npos);
    // First entry: index 1, 1-based atom ids, exact force and overlap.
    const auto at = local.find("ITEM: ENTRIES index i j force overlap\n");
    ASSERT_NE(at, std::string::npos);
    std::istringstream in(local.substr(at + 38));
    long idx;
    int i, j;
    double force, overlap;
    in >> idx >> i >> j >> force >> overlap;
    EXPECT_EQ(idx, 1);
    EXPECT_EQ(i, f.contacts[0].i + 1);
    EXPECT_EQ(j, f.contacts[0].j + 1);
    EXPECT_EQ(force, f.contacts[0].force);
    EXPECT_EQ(overlap, f.contacts[0].overlap);
}

TEST(Xyz, ReadsHandWrittenExtendedXyz) {
    const Configuration c = read_xyz(kData + "/packing.xyz");
    ASSERT_EQ(c.size(), 3);
    EXPECT_EQ(c.box.lx(), 8.0);
    EXPECT_EQ(c.box.strain(), 0.25);  // b_x / L_y = 2 / 8
    EXPECT_EQ(c.diameters, (VecX(3) << 1.0, 1.4, 1.0).finished());
    EXPECT_EQ(c.species, (Eigen::VectorXi(3) << 0, 1, 0).finished());
    EXPECT_EQ(c.positions.col(2), Vec2(1.0, 7.0));
    EXPECT_EQ(c.images.col(2), Eigen::Vector2i(1, 0));
}

TEST(Xyz, ForeignSpeciesNamesNeedADiameterMap) {
    const std::string p = kData + "/ase_names.xyz";
    expect_input_error([&] { read_xyz(p); }, {p + ":2:", "no radius or diameter"});
    XyzReadOptions opt;
    opt.species_diameters = {{"Ar", 1.0}, {"Kr", 1.4}};
    const Configuration c = read_xyz(p, opt);
    EXPECT_EQ(c.species, (Eigen::VectorXi(2) << 0, 1).finished());
    EXPECT_EQ(c.diameters, (VecX(2) << 1.0, 1.4).finished());
}

TEST(Xyz, ExportThenImportIsIdentity) {
    TempDir dir;
    for (double gamma : {0.0, 0.45, 1.37, -2.9}) {
        SCOPED_TRACE(gamma);
        const Configuration c = sheared(gamma);
        const std::string p = dir.file(std::to_string(int(gamma * 100)).append(".xyz"));
        write_xyz(p, c);
        const Configuration back = read_xyz(p);
        EXPECT_TRUE(back == c);
    }
}

TEST(Xyz, MalformedInput) {
    TempDir dir;
    struct Case {
        std::string text, fragment;
    } cases[] = {
        {"2\nProperties=species:S:1:pos:R:3:radius:R:1\nS 1 1 0 0.5\nS 2 2 0 0.5\n",
         ":2: no Lattice"},
        {"2\nLattice=\"8 0 0 0 8 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1\nS 1 1 0 "
         "0.5\n",
         "truncated"},
        {"x\n", ":1: bad integer"},
        {"1\nLattice=\"8 1 0 0 8 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1\n",
         ":2: Lattice must have"},
        {"2\nLattice=\"8 0 0 0 8 0 0 0 1\" Properties=species:S:1:pos:R:3:radius:R:1\n"
         "S 1 1 0 0.5\nS 2 inf 0 0.5\n",
         ":4: non-finite y"},
    };
    int k = 0;
    for (const auto& cs : cases) {
        const std::string f = dir.file("case" + std::to_string(k++) + ".xyz");
        test::write_text(f, cs.text);
        SCOPED_TRACE(cs.fragment);
        expect_input_error([&] { read_xyz(f); }, {f, cs.fragment});
    }
}

TEST(TextExport, RefusesExistingFileUnlessAsked) {
    TempDir dir;
    const std::string p = dir.file("out.xyz");
    test::write_text(p, "keep me");
    const Configuration c = sheared();
    expect_input_error([&] { write_xyz(p, c); }, {p, "exists"});
    expect_input_error([&] { write_lammps_data(p, c); }, {p, "exists"});
    expect_input_error([&] { write_observables_csv(p, std::vector<Frame>{}); }, {p, "exists"});
    EXPECT_EQ(test::read_text(p), "keep me");
    write_xyz(p, c, /*overwrite=*/true);
    EXPECT_TRUE(read_xyz(p) == c);
    // No temporary left beside it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);
}

TEST(TextExport, FullDeviceAndBadPathAreInputErrors) {
    const Configuration c = sheared();
    expect_input_error([&] { write_xyz("/dev/full", c, true); }, {"/dev/full", "No space"});
    expect_input_error([&] { write_lammps_data("/dev/full", c, true); }, {"/dev/full"});
    expect_input_error([&] { write_xyz("/nonexistent-dir/x.xyz", c); },
                       {"/nonexistent-dir/x.xyz", "cannot create"});
    TempDir dir;
    Configuration bad = c;
    bad.positions(1, 2) = std::nan("");
    expect_input_error([&] { write_xyz(dir.file("bad.xyz"), bad); }, {"non-finite"});
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.xyz")));
}

TEST(Csv, ObservablesFromFramesAndFromARunFile) {
    TempDir dir;
    std::vector<Frame> frames;
    for (long k = 0; k < 4; ++k) frames.push_back(test::make_frame(k, 0.1 * k, 12));
    write_observables_csv(dir.file("a.csv"), frames);
    {
        RunWriter w(dir.file("run.h5"), {}, {});
        for (const auto& f : frames) w.write(f);
    }
    write_observables_csv(dir.file("b.csv"), RunReader(dir.file("run.h5")));
    const std::string a = test::read_text(dir.file("a.csv"));
    EXPECT_EQ(a, test::read_text(dir.file("b.csv")));
    std::istringstream in(a);
    std::string header, line;
    std::getline(in, header);
    const auto cols = observables_csv_columns();
    std::string joined;
    for (size_t k = 0; k < cols.size(); ++k) joined += (k ? "," : "") + cols[k];
    EXPECT_EQ(header, joined);
    // Every run-file observable of the one table is a column, under its run-file name.
    for (const ObservableField& o : observable_fields()) {
        if (o.views & ObservableField::kRunFile) {
            EXPECT_NE(std::find(cols.begin(), cols.end(), o.run_file_name()), cols.end()) << o.name;
        }
    }
    int rows = 0;
    std::string last_line;
    while (std::getline(in, line)) {
        ++rows;
        last_line = line;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), long(cols.size()) - 1) << line;
    }
    EXPECT_EQ(rows, 4);
    // Energy of the last frame reads back exactly (column index of "energy").
    const auto e = std::find(cols.begin(), cols.end(), "energy") - cols.begin();
    std::istringstream last(last_line);
    std::string cell;
    for (long k = 0; k <= e; ++k) std::getline(last, cell, ',');
    EXPECT_EQ(std::stod(cell), frames[3].obs.energy);
}

}  // namespace
}  // namespace jam::io
