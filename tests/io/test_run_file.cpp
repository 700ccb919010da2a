// Run files: exact round trips, schedules, the H5MD structure, resume by truncation.
#include <hdf5.h>

#include <cmath>

#include "engine/errors.hpp"
#include "storage/run_reader.hpp"
#include "storage/run_writer.hpp"
#include "io/io_test_util.hpp"

namespace jam::io {
namespace {

using test::make_frame;
using test::TempDir;

double gamma_of(long k) { return 0.013 * k + 1e-9; }

RunMetadata sample_meta() {
    RunMetadata m;
    m.author = "tester";
    m.seed = 0xFEDCBA9876543210ull;
    m.script = "# demo\nset n 40\nshear to 0.2\n";
    m.numbers = {{"phi", 0.8425}, {"dgamma_max", 1e-3}, {"n", 40}};
    m.texts = {{"potential", "harmonic"}, {"protocol", "shear"}};
    return m;
}

std::vector<Frame> write_run(const std::string& path, long n, const Schedule& s, long first = 0) {
    RunWriterOptions opt;
    opt.schedule = s;
    opt.chunk_rows = 4;  // several chunks even for short runs
    RunWriter w(path, sample_meta(), opt);
    std::vector<Frame> frames;
    for (long k = first; k < first + n; ++k) {
        frames.push_back(make_frame(k, gamma_of(k)));
        w.consume(std::make_shared<const Frame>(frames.back()));
    }
    w.finish();
    return frames;
}

TEST(RunFile, EveryFrameRoundTripIsExact) {
    TempDir dir;
    const auto frames = write_run(dir.file("run.h5"), 6, Schedule::every_frame());
    RunReader r(dir.file("run.h5"));
    EXPECT_EQ(r.schema_version(), 1);
    ASSERT_EQ(r.frame_count(), 6);
    EXPECT_EQ(r.particle_rows(), (std::vector<long>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(r.particle_count(), 40);
    for (long k = 0; k < 6; ++k) {
        SCOPED_TRACE(k);
        ASSERT_FALSE(frames[k].contacts.empty());
        test::expect_same_frame(r.read_frame(k), frames[k]);
    }
    const auto energy = r.series("energy");
    const auto time = r.series("time");
    const auto stress = r.stress_series();
    ASSERT_EQ(energy.size(), 6u);
    for (long k = 0; k < 6; ++k) {
        EXPECT_EQ(energy[k], frames[k].obs.energy);
        EXPECT_EQ(time[k], frames[k].config.box.strain());
        EXPECT_EQ(stress[k], frames[k].obs.stress);
    }
    EXPECT_EQ(r.text_series("stop_reason")[0], "max iterations");
    EXPECT_EQ(r.text_series("protocol")[1], "shear");
    EXPECT_TRUE(r.last_configuration() == frames.back().config);
    EXPECT_THROW(r.series("no_such_thing"), InputError);
}

TEST(RunFile, MetadataRoundTrip) {
    TempDir dir;
    write_run(dir.file("run.h5"), 1, Schedule::every_frame());
    const RunMetadata m = RunReader(dir.file("run.h5")).metadata();
    const RunMetadata want = sample_meta();
    EXPECT_EQ(m.author, want.author);
    EXPECT_EQ(m.seed, want.seed);
    EXPECT_EQ(m.script, want.script);
    EXPECT_EQ(m.numbers, want.numbers);
    EXPECT_EQ(m.texts, want.texts);
    EXPECT_EQ(m.program_version, JAM_VERSION);
}

TEST(RunFile, BadParameterNamesAreRejected) {
    TempDir dir;
    RunMetadata m;
    m.numbers["a/b"] = 1;
    m.texts["seed"] = "x";
    try {
        RunWriter w(dir.file("run.h5"), m, {});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a/b"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("reserved"), std::string::npos) << e.what();
    }
}

TEST(RunFile, EveryKthFrameHasParticles) {
    TempDir dir;
    const auto frames = write_run(dir.file("run.h5"), 10, Schedule::every_kth(3));
    RunReader r(dir.file("run.h5"));
    EXPECT_EQ(r.frame_count(), 10);
    EXPECT_EQ(r.particle_rows(), (std::vector<long>{0, 3, 6, 9}));
    test::expect_same_frame(r.read_frame(6), frames[6]);
    test::expect_same_observables(r.read_observables(4), frames[4]);
    try {
        r.read_frame(4);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no particle data"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("3 6"), std::string::npos) << e.what();
    }
    EXPECT_THROW(r.read_observables(10), InputError);
    EXPECT_THROW(r.read_observables(-1), InputError);
}

TEST(RunFile, LogStrainScheduleBucketsByDecade) {
    const Schedule s = Schedule::log_strain(2, 1e-6);
    Frame f;
    auto due = [&](double g, std::optional<double> last) {
        f.config.box.set_strain(g);
        return s.due(f, last);
    };
    EXPECT_TRUE(due(0.0, std::nullopt));  // the first frame always
    EXPECT_FALSE(due(5e-7, 0.0));         // below gamma_min: same bucket as 0
    EXPECT_TRUE(due(1e-6, 5e-7));
    EXPECT_FALSE(due(3e-6, 1e-6));        // 10^0.5 = 3.16: still bucket 0
    EXPECT_TRUE(due(3.2e-6, 1e-6));
    EXPECT_TRUE(due(1e-5, 3.2e-6));
    EXPECT_TRUE(Schedule::log_strain(0).problems().size() == 1);
    EXPECT_TRUE(Schedule::every_kth(0).problems().size() == 1);

    TempDir dir;
    RunWriterOptions opt;
    opt.schedule = Schedule::log_strain(1, 1e-6);
    RunWriter w(dir.file("run.h5"), {}, opt);
    // 1e-7 ... 1e-2, 5 steps per decade: one particle frame per decade plus the first.
    for (int k = 0; k <= 25; ++k)
        w.write(make_frame(k, 1e-7 * std::pow(10.0, k / 5.0), 12));
    w.finish();
    RunReader r(dir.file("run.h5"));
    EXPECT_EQ(r.frame_count(), 26);
    EXPECT_EQ(r.particle_rows(), (std::vector<long>{0, 5, 10, 15, 20, 25}));
}

TEST(RunFile, NeverScheduleWritesObservablesOnly) {
    TempDir dir;
    write_run(dir.file("run.h5"), 3, Schedule::never());
    RunReader r(dir.file("run.h5"));
    EXPECT_EQ(r.frame_count(), 3);
    EXPECT_TRUE(r.particle_rows().empty());
    EXPECT_THROW(r.read_frame(0), InputError);
    EXPECT_THROW(r.last_configuration(), InputError);
}

TEST(RunFile, FrameIndexMustIncrease) {
    TempDir dir;
    RunWriter w(dir.file("run.h5"), {}, {});
    w.write(make_frame(3, 0.1));
    EXPECT_THROW(w.write(make_frame(3, 0.1)), InputError);
    EXPECT_THROW(w.write(make_frame(2, 0.1)), InputError);
    w.write(make_frame(7, 0.2));
    EXPECT_THROW(w.write(make_frame(8, 0.2, 41)), InputError);  // particle count changed
    w.finish();
    EXPECT_THROW(w.write(make_frame(9, 0.2)), InputError);     // closed
    RunReader r(dir.file("run.h5"));
    EXPECT_EQ(r.steps(), (std::vector<std::int64_t>{3, 7}));
}

// --- H5MD structure ---------------------------------------------------------------------------

TEST(RunFile, H5mdStructureAsH5lsShowsIt) {
    TempDir dir;
    write_run(dir.file("run.h5"), 2, Schedule::every_frame());
    const std::string ls = test::run_command("h5ls -r " + dir.file("run.h5") + " 2>&1");
    for (const char* p :
         {"/h5md/author", "/h5md/creator", "/particles/disks/box/edges/value",
          "/particles/disks/position/step", "/particles/disks/position/time",
          "/particles/disks/position/value", "/particles/disks/image/value",
          "/particles/disks/species/value", "/particles/disks/diameter/value",
          "/observables/energy/value", "/observables/sigma_xy/step", "/observables/stress/value",
          "/observables/stop_reason/value", "/connectivity/contacts/value",
          "/connectivity/contacts/force", "/connectivity/contacts/overlap",
          "/connectivity/contacts/offset", "/connectivity/contacts/count",
          "/parameters/seed", "/parameters/script", "/parameters/program_version"})
        EXPECT_NE(ls.find(std::string(p) + " "), std::string::npos) << p << "\n" << ls;
    EXPECT_NE(ls.find("/particles/disks/position/value Dataset {2/Inf, 40, 2}"),
              std::string::npos)
        << ls;
    const std::string hdr = test::run_command("h5dump -A " + dir.file("run.h5") + " 2>&1");
    EXPECT_NE(hdr.find("ATTRIBUTE \"schema_version\""), std::string::npos);
    EXPECT_NE(hdr.find("\"jamscope\""), std::string::npos);
    EXPECT_NE(hdr.find("\"periodic\", \"periodic\""), std::string::npos) << hdr;
    // Chunked + deflated (h5dump -p -H prints the filter pipeline).
    const std::string props = test::run_command(
        "h5dump -p -H -d /particles/disks/position/value " + dir.file("run.h5") + " 2>&1");
    EXPECT_NE(props.find("CHUNKED"), std::string::npos) << props;
    EXPECT_NE(props.find("DEFLATE"), std::string::npos) << props;
}

TEST(RunFile, H5mdAttributesAndBoxEdgesViaCApi) {
    TempDir dir;
    const auto frames = write_run(dir.file("run.h5"), 2, Schedule::every_frame());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = H5Fopen(dir.file("run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    int version[2] = {0, 0};
    const hid_t a = H5Aopen_by_name(f, "h5md", "version", H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(a, 0);
    H5Aread(a, H5T_NATIVE_INT, version);
    H5Aclose(a);
    EXPECT_EQ(version[0], 1);
    EXPECT_EQ(version[1], 1);
    int dim = 0;
    const hid_t b = H5Aopen_by_name(f, "particles/disks/box", "dimension", H5P_DEFAULT,
                                    H5P_DEFAULT);
    H5Aread(b, H5T_NATIVE_INT, &dim);
    H5Aclose(b);
    EXPECT_EQ(dim, 2);
    double e[2][2][2];
    const hid_t d = H5Dopen2(f, "particles/disks/box/edges/value", H5P_DEFAULT);
    ASSERT_GE(d, 0);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e);
    H5Dclose(d);
    H5Fclose(f);
    for (int k = 0; k < 2; ++k) {
        const Box& box = frames[k].config.box;
        EXPECT_EQ(e[k][0][0], box.lx());
        EXPECT_EQ(e[k][0][1], 0.0);
        EXPECT_EQ(e[k][1][0], box.strain() * box.ly());
        EXPECT_EQ(e[k][1][1], box.ly());
    }
}

// --- resume -----------------------------------------------------------------------------------

TEST(RunFile, AppendAfterTruncationEqualsUninterruptedRun) {
    TempDir dir;
    const std::string full = dir.file("full.h5"), resumed = dir.file("resumed.h5");
    const Schedule s = Schedule::every_kth(2);
    const auto frames = write_run(full, 12, s);
    write_run(resumed, 9, s);  // "crashed" after 9 frames; checkpoint was at 5
    {
        RunWriterOptions opt;
        opt.schedule = s;
        auto w = RunWriter::append(resumed, 5, opt);
        EXPECT_EQ(w->frames_written(), 5);
        EXPECT_EQ(w->particle_frames_written(), 3);  // rows 0, 2, 4
        for (long k = 5; k < 12; ++k) w->write(frames[k]);
        w->finish();
    }
    RunReader a(full), b(resumed);
    ASSERT_EQ(a.frame_count(), b.frame_count());
    EXPECT_EQ(a.particle_rows(), b.particle_rows());
    EXPECT_EQ(a.steps(), b.steps());
    for (const auto& name : a.observable_names()) EXPECT_EQ(a.series(name), b.series(name)) << name;
    for (long row : a.particle_rows()) test::expect_same_frame(b.read_frame(row), a.read_frame(row));
}

TEST(RunFile, TruncateDropsFramesAndContacts) {
    TempDir dir;
    const auto frames = write_run(dir.file("run.h5"), 6, Schedule::every_frame());
    truncate_run_file(dir.file("run.h5"), 4);
    {
        RunReader r(dir.file("run.h5"));
        EXPECT_EQ(r.frame_count(), 4);
        EXPECT_EQ(r.particle_rows().size(), 4u);
        test::expect_same_frame(r.read_frame(3), frames[3]);
        // HDF5 allows one open mode per file and process: the error says so.
        try {
            truncate_run_file(dir.file("run.h5"), 2);
            ADD_FAILURE() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("already open"), std::string::npos) << e.what();
        }
    }
    const std::string ls = test::run_command("h5ls -r " + dir.file("run.h5"));
    std::size_t m = 0;
    for (int k = 0; k < 4; ++k) m += frames[k].contacts.size();
    EXPECT_NE(ls.find("/connectivity/contacts/force Dataset {" + std::to_string(m) + "/Inf}"),
              std::string::npos)
        << ls;
    EXPECT_THROW(truncate_run_file(dir.file("run.h5"), 5), InputError);
    EXPECT_THROW(truncate_run_file(dir.file("run.h5"), -1), InputError);
    truncate_run_file(dir.file("run.h5"), 0);
    EXPECT_EQ(RunReader(dir.file("run.h5")).frame_count(), 0);
}

}  // namespace
}  // namespace jam::io
