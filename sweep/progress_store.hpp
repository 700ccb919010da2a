// Saved progress of a sweep's replicas, so a sweep cut short continues where it stopped
// (repro_sweep --resume, the console's `sweep ... resume=on`). Each replica keeps, in DIR:
//   phimax-<phi_MAX>_seed-<index>.ckpt    its phi_J0 state (a checkpoint, written once),
//   phimax-<phi_MAX>_seed-<index>.result  its result after its last finished stage (magic line,
//                                         the sweep's signature, the stage, the replica codec's
//                                         bytes), replaced atomically after each stage.
// A resumed replica continues after that stage with the uninterrupted run's bits (ensemble.hpp,
// SweepParams::save_progress). Needs the storage library (HDF5) for the state.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/ensemble.hpp"

namespace jam::sweep {

// Whether this build can save progress (it has the storage library).
bool sweep_progress_available();

// What decides a replica's results beyond its seed and phi_MAX (N, the dphi list, the shear
// strain, the phi_J(gamma) strains, the minimiser, ...): a progress file records it.
std::string sweep_signature(const SweepParams& p);

// Sets p's save_progress (into dir, created if needed) and, with resume, load_progress. With
// resume, every progress file of `replicas` is checked first: InputError naming the file if one
// is not a progress file or was written with another signature, before anything is written.
void attach_sweep_progress(SweepParams& p, const std::filesystem::path& dir, bool resume,
                           const std::vector<ReplicaSpec>& replicas);

// Makes every replica start from a phi_J0 state trained earlier instead of training: DIR holds
// phimax-<phi_MAX>_seed-<index>.ckpt per replica, as a sweep's OUT/states (states=on) or
// OUT/progress writes them. Every replica's file is read and checked first (it exists, holds a
// phi_J0 state, has N particles, and its phi_MAX, seed index and seed, where it records them,
// are the replica's): InputError naming the file and what is wrong, before anything is written.
// Sets p.load_trained and p.trained_from (DIR's absolute path, part of the signature).
void attach_trained_states(SweepParams& p, const std::filesystem::path& dir,
                           const std::vector<ReplicaSpec>& replicas);

}  // namespace jam::sweep
