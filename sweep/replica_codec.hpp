// A compact binary form of ReplicaResult, so MPI ranks can send their results to rank 0 (and a
// merged sweep equals the serial one bit for bit: doubles travel as their 8 bytes).
#pragma once

#include <string>
#include <vector>

#include "sweep/ensemble.hpp"

namespace jam::sweep {

std::string encode(const ReplicaResult& r);
// Throws InputError on a malformed buffer.
ReplicaResult decode(const std::string& bytes);

}  // namespace jam::sweep
