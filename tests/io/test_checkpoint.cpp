// Checkpoints: bit-exact round trip, atomic replacement, bad input.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "engine/errors.hpp"
#include "storage/checkpoint.hpp"
#include "storage/run_writer.hpp"
#include "engine/rng.hpp"
#include "io/io_test_util.hpp"
#include "support/fixtures.hpp"

namespace jam::io {
namespace {

using test::TempDir;

Checkpoint sample(int n = 50) {
    Checkpoint c;
    c.config = test::random_config(n, 0.88, 3, 2.75);
    c.config.images(0, 1) = -7;
    c.protocol = "shear";
    c.run_frames = 1234;
    c.numbers = {{"gamma", 0.1 + 0.2},
                 {"dgamma", 1e-7},
                 {"tiny", 4.9406564584124654e-324},  // smallest subnormal
                 {"negzero", -0.0},
                 {"huge", 1.7976931348623157e308},
                 {"nan", std::numeric_limits<double>::quiet_NaN()}};
    c.integers = {{"step", 9007199254740993LL}, {"neg", -5}};  // 2^53 + 1: not a double
    Rng rng(99);
    for (int k = 0; k < 1000; ++k) rng.next();
    c.texts = {{"rng", rng.state()}, {"key/with/slashes", "ok"}, {"empty", ""}};
    std::vector<double> v(2 * n);
    for (auto& x : v) x = rng.uniform() - 0.5;
    c.arrays = {{"fire_velocity", v}, {"empty", {}}, {"curve", {1.0 / 3.0, -2.5e-300}}};
    return c;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Checkpoint, RoundTripIsBitExact) {
    TempDir dir;
    const Checkpoint c = sample();
    write_checkpoint(dir.file("c.ckpt"), c);
    const Checkpoint r = read_checkpoint(dir.file("c.ckpt"));
    EXPECT_TRUE(r.config == c.config);
    EXPECT_EQ(r.config.box.strain(), 2.75);
    EXPECT_EQ(r.protocol, c.protocol);
    EXPECT_EQ(r.run_frames, c.run_frames);
    ASSERT_EQ(r.numbers.size(), c.numbers.size());
    for (const auto& [k, v] : c.numbers) EXPECT_TRUE(same_bits(r.numbers.at(k), v)) << k;
    EXPECT_EQ(r.integers, c.integers);
    EXPECT_EQ(r.texts, c.texts);
    EXPECT_EQ(r.arrays, c.arrays);
    // The RNG continues exactly where it left off.
    Rng a(1), b(1);
    a.set_state(c.texts.at("rng"));
    b.set_state(r.texts.at("rng"));
    for (int k = 0; k < 10; ++k) EXPECT_EQ(a.next(), b.next());
}

TEST(Checkpoint, ReplacesAtomicallyAndLeavesNoTemporary) {
    TempDir dir;
    const std::string p = dir.file("c.ckpt");
    Checkpoint c = sample();
    write_checkpoint(p, c);
    c.protocol = "second";
    write_checkpoint(p, c);
    EXPECT_EQ(read_checkpoint(p).protocol, "second");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);
}

// A write that fails half-way (file-size limit in a child = full disk) keeps the old checkpoint
// intact and removes its temporary.
TEST(Checkpoint, FailedWriteKeepsThePreviousCheckpoint) {
    TempDir dir;
    const std::string p = dir.file("c.ckpt");
    write_checkpoint(p, sample());
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit lim{100'000, 100'000};
        ::setrlimit(RLIMIT_FSIZE, &lim);
        Checkpoint big = sample(20000);  // ~1 MB of positions
        big.protocol = "big";
        try {
            write_checkpoint(p, big);
        } catch (const InputError& e) {
            ::_exit(std::string(e.what()).find(p) != std::string::npos ? 42 : 5);
        }
        ::_exit(7);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 42);
    const Checkpoint r = read_checkpoint(p);
    EXPECT_EQ(r.protocol, "shear");
    EXPECT_TRUE(r.config == sample().config);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);
}

TEST(Checkpoint, BadInput) {
    TempDir dir;
    auto expect = [](auto&& f, const std::string& a, const std::string& b) {
        try {
            f();
            ADD_FAILURE() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(a), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(b), std::string::npos) << e.what();
        }
    };
    expect([&] { read_checkpoint(dir.file("none.ckpt")); }, "none.ckpt", "no such file");
    test::write_text(dir.file("junk.ckpt"), "junk");
    expect([&] { read_checkpoint(dir.file("junk.ckpt")); }, "junk.ckpt", "not an HDF5");
    { RunWriter w(dir.file("run.h5"), {}, {}); }
    expect([&] { read_checkpoint(dir.file("run.h5")); }, "run.h5", "not a jamscope checkpoint");
    expect([&] { write_checkpoint("/nonexistent-dir/c.ckpt", sample()); }, "/nonexistent-dir/c.ckpt",
           "does not exist");
    expect([&] { write_checkpoint(dir.path(), sample()); }, dir.path(), "directory");
    const std::string bytes = [&] {
        write_checkpoint(dir.file("ok.ckpt"), sample());
        return test::read_text(dir.file("ok.ckpt"));
    }();
    test::write_text(dir.file("cut.ckpt"), bytes.substr(0, bytes.size() / 2));
    expect([&] { read_checkpoint(dir.file("cut.ckpt")); }, "cut.ckpt", "");
}

}  // namespace
}  // namespace jam::io
