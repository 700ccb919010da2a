// Seeded random numbers. No global RNG anywhere: an Rng is created from a seed and passed in.
// Replica seeds derive from (base seed, replica index) through SplitMix64, so a replica gives the
// same bits whether it runs alone, on a thread pool or under MPI.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>

namespace jam {

inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

inline std::uint64_t replica_seed(std::uint64_t base, std::uint64_t replica) {
    return splitmix64(splitmix64(base) ^ (replica * 0xD1B54A32D192ED03ull));
}

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    // Uniform in [0, 1), built from the raw 64-bit stream so it is identical on every platform
    // (std::uniform_real_distribution is not specified bit-for-bit).
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    std::uint64_t next() { return engine_(); }
    // The full state as text, for checkpoints.
    std::string state() const {
        std::ostringstream os;
        os << engine_;
        return os.str();
    }
    void set_state(const std::string& s) {
        std::istringstream is(s);
        is >> engine_;
    }

  private:
    std::mt19937_64 engine_;
};

}  // namespace jam
