// CPU-time clock for the benchmarks: the machine is shared, so the per-thread CPU time is the
// number to compare (wall time is printed beside it).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace jam::bench {

inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// The arguments of a benchmark that takes only [--n N] [--seed S]: false (after printing
// `usage`) on anything else.
inline bool parse_n_seed(int argc, char** argv, const char* usage, int& n, std::uint64_t& seed) {
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--n") && i + 1 < argc) {
            n = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
            seed = std::strtoull(argv[++i], nullptr, 10);
        } else {
            std::fprintf(stderr, "usage: %s\n", usage);
            return false;
        }
    }
    return true;
}

}  // namespace jam::bench
