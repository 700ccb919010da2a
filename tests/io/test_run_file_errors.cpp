// Run files under bad conditions: existing targets, bad paths, missing / truncated / corrupt
// files, wrong schema, missing datasets, non-finite data, a killed writer, a full disk.
#include <hdf5.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/errors.hpp"
#include "storage/run_reader.hpp"
#include "storage/run_writer.hpp"
#include "io/io_test_util.hpp"

namespace jam::io {
namespace {

using test::make_frame;
using test::TempDir;

using test::expect_input_error;

void small_run(const std::string& path, int frames = 3) {
    RunWriter w(path, {}, {});
    for (int k = 0; k < frames; ++k) w.write(make_frame(k, 0.01 * k));
    w.finish();
}

TEST(RunFileErrors, RefusesToOverwriteUnlessAsked) {
    TempDir dir;
    const std::string p = dir.file("run.h5");
    test::write_text(p, "precious");
    expect_input_error([&] { RunWriter w(p, {}, {}); }, {p, "exists"});
    EXPECT_EQ(test::read_text(p), "precious");
    RunWriterOptions opt;
    opt.overwrite = true;
    { RunWriter w(p, {}, opt); }
    EXPECT_EQ(RunReader(p).frame_count(), 0);
}

TEST(RunFileErrors, UnwritablePath) {
    expect_input_error([] { RunWriter w("/nonexistent-dir/run.h5", {}, {}); },
                       {"/nonexistent-dir/run.h5", "does not exist"});
    TempDir dir;
    expect_input_error([&] { RunWriter w(dir.path(), {}, {}); }, {dir.path()});
}

TEST(RunFileErrors, MissingNotHdf5AndDirectory) {
    TempDir dir;
    expect_input_error([&] { RunReader r(dir.file("nope.h5")); }, {"nope.h5", "no such file"});
    test::write_text(dir.file("text.h5"), "this is not HDF5\n");
    expect_input_error([&] { RunReader r(dir.file("text.h5")); }, {"text.h5", "not an HDF5"});
    expect_input_error([&] { RunReader r(dir.path()); }, {"directory"});
}

TEST(RunFileErrors, TruncatedFile) {
    TempDir dir;
    small_run(dir.file("run.h5"));
    const std::string bytes = test::read_text(dir.file("run.h5"));
    for (double frac : {0.0, 0.01, 0.3, 0.7, 0.95}) {
        SCOPED_TRACE(frac);
        const std::string p = dir.file("cut.h5");
        std::filesystem::remove(p);
        test::write_text(p, bytes.substr(0, static_cast<size_t>(frac * bytes.size())));
        expect_input_error([&] { RunReader r(p); }, {p});
        // In the reader's words only: none of HDF5's stack text ("eof = ...").
        try {
            RunReader r(p);
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).find("HDF5:"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find("eof ="), std::string::npos) << e.what();
        }
    }
}

TEST(RunFileErrors, CorruptBytesNeverCrash) {
    TempDir dir;
    small_run(dir.file("run.h5"));
    const std::string bytes = test::read_text(dir.file("run.h5"));
    // Overwrite a window with garbage at several places: the reader either reads the file
    // (the damage hit raw data) or reports an InputError; never another exception or a crash.
    int errors = 0;
    for (size_t at : {size_t{0}, size_t{8}, size_t{200}, bytes.size() / 3, bytes.size() / 2}) {
        std::string bad = bytes;
        for (size_t k = at; k < std::min(bad.size(), at + 64); ++k) bad[k] = char(0xA5 ^ k);
        const std::string p = dir.file("bad" + std::to_string(at) + ".h5");
        test::write_text(p, bad);
        try {
            RunReader r(p);
            for (long row = 0; row < r.frame_count(); ++row) r.read_frame(row);
        } catch (const InputError& e) {
            ++errors;
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
        }
    }
    EXPECT_GE(errors, 2);  // at least the signature and superblock hits
}

TEST(RunFileErrors, WrongSchemaVersion) {
    TempDir dir;
    const std::string p = dir.file("run.h5");
    small_run(p);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t a = H5Aopen(f, "schema_version", H5P_DEFAULT);
    const int v = 99;
    H5Awrite(a, H5T_NATIVE_INT, &v);
    H5Aclose(a);
    H5Fclose(f);
    expect_input_error([&] { RunReader r(p); }, {p, "schema version 99"});
    expect_input_error([&] { RunWriter::append(p, 1, {}); }, {p, "schema version 99"});
}

TEST(RunFileErrors, MissingDatasets) {
    TempDir dir;
    for (const char* victim : {"observables/energy/value", "particles/disks/diameter/value", "h5md",
                               "connectivity/contacts/force"}) {
        SCOPED_TRACE(victim);
        const std::string p =
            dir.file(std::string("m") + std::to_string(std::hash<std::string>{}(victim)) + ".h5");
        small_run(p);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(H5Ldelete(f, victim, H5P_DEFAULT), 0);
        H5Fclose(f);
        expect_input_error(
            [&] {
                RunReader r(p);
                r.read_frame(0);
            },
            {p, "missing"});
    }
}

TEST(RunFileErrors, NonFiniteValuesInAFrame) {
    TempDir dir;
    const std::string p = dir.file("run.h5");
    {
        RunWriter w(p, {}, {});
        Frame f = make_frame(0, 0.0);
        w.write(f);
        f.index = 1;
        f.config.positions(0, 3) = std::numeric_limits<double>::quiet_NaN();
        w.write(f);
        f.index = 2;
        f.config.positions(0, 3) = 1.0;
        f.config.diameters[5] = -1.0;
        w.write(f);
    }
    RunReader r(p);
    EXPECT_NO_THROW(r.read_frame(0));
    expect_input_error([&] { r.read_frame(1); }, {p, "frame row 1", "non-finite"});
    expect_input_error([&] { r.read_frame(2); }, {p, "frame row 2", "diameter"});
}

// A writer killed with SIGKILL mid-run leaves every frame it had flushed readable.
TEST(RunFileErrors, SigkilledWriterLeavesReadableFile) {
    TempDir dir;
    const std::string p = dir.file("run.h5");
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(fds[0]);
        try {
            RunWriterOptions opt;
            opt.schedule = Schedule::every_kth(2);
            RunWriter w(p, {}, opt);
            for (long k = 0; k < 100000; ++k) {
                w.write(make_frame(k, 0.001 * k));
                const char c = 'f';
                if (::write(fds[1], &c, 1) != 1) ::_exit(3);
            }
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    char c;
    int got = 0;
    while (got < 7 && ::read(fds[0], &c, 1) == 1) ++got;
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::close(fds[0]);
    ASSERT_EQ(got, 7);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    {
        RunReader r(p);
        ASSERT_GE(r.frame_count(), 7);
        for (long row = 0; row < r.frame_count(); ++row) {
            SCOPED_TRACE(row);
            const Frame want = make_frame(row, 0.001 * row);
            if (row % 2 == 0)
                test::expect_same_frame(r.read_frame(row), want);
            else
                test::expect_same_observables(r.read_observables(row), want);
        }
    }
    // And the resumed writer can continue it.
    auto w = RunWriter::append(p, 7, RunWriterOptions{Schedule::every_kth(2)});
    w->write(make_frame(7, 0.007));
    w->finish();
    EXPECT_EQ(RunReader(p).frame_count(), 8);
}

// A full disk (simulated by a file-size limit in a child process) is an InputError naming the
// file, and the frames written before it stay readable.
TEST(RunFileErrors, FullDiskIsAnInputError) {
    TempDir dir;
    const std::string p = dir.file("run.h5");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);  // writes past the limit fail with EFBIG instead
        const rlimit lim{600'000, 600'000};
        ::setrlimit(RLIMIT_FSIZE, &lim);
        try {
            RunWriter w(p, {}, {});
            for (long k = 0; k < 100000; ++k) w.write(make_frame(k, 0.001 * k, 200));
        } catch (const InputError& e) {
            const std::string msg = e.what();
            ::_exit(msg.find(p) != std::string::npos ? 42 : 5);
        } catch (...) {
            ::_exit(6);
        }
        ::_exit(7);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 42);
    RunReader r(p);
    EXPECT_GE(r.frame_count(), 3);  // the limit leaves room for several frames
    for (long row = 0; row < r.frame_count(); ++row)
        test::expect_same_frame(r.read_frame(row), make_frame(row, 0.001 * row, 200));
    // The failed writer did not leave a longer, unreadable tail: the next frame is not there.
    EXPECT_THROW(r.read_observables(r.frame_count()), InputError);
}

// A run file written before an observable existed (here: dgamma and contacts_made removed, as
// a file from before they were recorded lacks them) still reads: the series it lacks are not
// listed, read as NaN in frames, and asking for one says why. Appending to it or cutting it back
// for a resume is refused before anything in it changes.
TEST(RunFileErrors, OlderFileWithoutALaterSeriesReadsButIsNotAppendedTo) {
    TempDir dir;
    const std::string p = dir.file("old.h5");
    small_run(p);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    {
        const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(H5Ldelete(f, "observables/dgamma", H5P_DEFAULT), 0);
        ASSERT_GE(H5Ldelete(f, "observables/contacts_made", H5P_DEFAULT), 0);
        H5Fclose(f);
    }
    const std::string bytes = test::read_text(p);
    {
        RunReader r(p);
        EXPECT_EQ(r.frame_count(), 3);
        const auto names = r.observable_names();
        EXPECT_EQ(std::count(names.begin(), names.end(), "dgamma"), 0);
        EXPECT_EQ(std::count(names.begin(), names.end(), "energy"), 1);
        const Frame f = r.read_frame(2);
        EXPECT_TRUE(std::isnan(f.obs.dgamma));
        EXPECT_EQ(f.obs.energy, make_frame(2, 0.02).obs.energy);
        EXPECT_EQ(r.series("energy").size(), 3u);
        expect_input_error([&] { r.series("dgamma"); }, {p, "'dgamma'", "did not record"});
    }
    expect_input_error([&] { RunWriter::append(p, 1, {}); },
                       {p, "older jamscope", "dgamma, contacts_made", "appended"});
    expect_input_error([&] { truncate_run_file(p, 1); }, {p, "older jamscope", "resumed"});
    EXPECT_EQ(test::read_text(p), bytes);
}

}  // namespace
}  // namespace jam::io
