// Helpers for the io tests: a scratch directory, deterministic frames with contacts, and
// field-by-field frame comparison.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "engine/errors.hpp"
#include "engine/frame.hpp"

namespace jam::test {

// A fresh directory under /tmp, removed (recursively) on destruction.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    std::string file(const std::string& name) const { return path_ + "/" + name; }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

// Frame `index` of a deterministic synthetic run: n overlapping disks (seeded), box strain
// `gamma`, real contacts from the harmonic model, and observables with distinct values.
Frame make_frame(long index, double gamma, int n = 40, std::uint64_t seed = 7);

// Exact (bitwise for doubles) comparison of everything the run file stores.
void expect_same_observables(const Frame& a, const Frame& b);
void expect_same_frame(const Frame& a, const Frame& b);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);
// Runs a shell command, returns its stdout ("" and a test failure if it cannot run).
std::string run_command(const std::string& cmd);

// Asserts that f throws InputError whose message contains every fragment.
template <class F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
    try {
        f();
        ADD_FAILURE() << "expected InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        for (const auto& s : fragments)
            EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
    }
}

}  // namespace jam::test
