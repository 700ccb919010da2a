// CPU-time clock for the benchmarks: the machine is shared, so the per-thread CPU time is the
// number to compare (wall time is printed beside it).
#pragma once

#include <ctime>

namespace jam::bench {

inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace jam::bench
