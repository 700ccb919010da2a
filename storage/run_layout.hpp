// Names and per-frame extractors shared by RunWriter, RunReader and the CSV export. Internal.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <hdf5.h>

#include "engine/analysis/rigidity.hpp"
#include "engine/frame.hpp"

namespace jam::io::layout {

inline constexpr const char* kParticles = "particles/disks";
inline constexpr const char* kObservables = "observables";
inline constexpr const char* kContacts = "connectivity/contacts";
inline constexpr const char* kParameters = "parameters";
inline constexpr const char* kCommitted = "committed_frames";
inline constexpr size_t kStringWidth = 32;  // fixed width of stop_reason / protocol rows

// A scalar observable: stored as integer (I32 / I64) or double; read back through doubles
// (exact for the integers involved, |n| < 2^53).
struct Scalar {
    const char* name;
    enum Kind { F64, I32, I64 } kind;
    std::function<double(const Frame&)> get;
    std::function<void(Frame&, double)> set;
};

// The kRunFile entries of observable_fields() (engine/observables.hpp), then the frame's
// protocol step and strain origin. Their order is the CSV export's column order.
const std::vector<Scalar>& scalars();

// Optional per-frame series of the rigidity analysis (RunWriterOptions::rigidity), beside the
// scalars in /observables with the same step/time. The writer computes them from each frame's
// contacts (engine/analysis/rigidity.hpp); a file has all of them or none.
struct RigidityScalar {
    const char* name;
    Scalar::Kind kind;
    double (*get)(const RigidityResult&);
};
const std::vector<RigidityScalar>& rigidity_scalars();
// The two text observables.
inline constexpr const char* kStopReason = "stop_reason";
inline constexpr const char* kProtocol = "protocol";
inline constexpr const char* kStress = "stress";

// The scalars() series a run file lacks (no group /observables/NAME; a group without its value
// is a damaged file, not an older one): observables added to jamscope after the file was
// written (the first scalar, whose step and time every series links to, is never among them).
// RunReader reads such a file, and its missing series read as NaN (integers keep the
// Observables default); RunWriter::append and truncate_run_file refuse it (require_scalars),
// since rows appended to it would have no earlier rows in the new series.
std::vector<std::string> absent_scalars(hid_t root);
// Throws InputError naming `path` and the absent series (what `action` cannot do) if any are.
void require_scalars(hid_t root, const std::string& path, const std::string& action);

}  // namespace jam::io::layout
