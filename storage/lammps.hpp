// LAMMPS interchange (2D: z is written as 0 with zlo/zhi = -0.5/0.5 and ignored on reading).
//
// Box mapping: LAMMPS triclinic cell a = (L_x, 0), b = (xy, L_y) is the Lees-Edwards box with
// image shift xy, so gamma = xy / L_y. Files are written with xy = Box::shift() (|xy| <= L_x/2,
// as LAMMPS requires) and the exact accumulated strain in the title line
// ("... jamscope strain=<%.17g>"), which read_lammps_data prefers when it is consistent with xy.
// Atom IDs are 1-based (= particle index + 1); type = species + 1.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "engine/configuration.hpp"
#include "engine/frame.hpp"

namespace jam::io {

enum class LammpsStyle { Auto, Atomic, Sphere };

struct LammpsReadOptions {
    // Auto: from the "Atoms # style" comment, else from the column count (atomic 5 or 8,
    // sphere 7 or 10 with image flags).
    LammpsStyle style = LammpsStyle::Auto;
    // Diameter (sigma_S) per LAMMPS atom type. Required for atomic style; for sphere style it
    // overrides the diameter column when non-empty.
    std::map<int, double> type_diameters;
};

// Reads a LAMMPS data file. Errors name file:line. Positions are wrapped into the box (image
// flags, if present, are kept and updated).
Configuration read_lammps_data(const std::string& path, const LammpsReadOptions& options = {});

// Reads frame `frame` (0-based; -1: the last) of a LAMMPS text dump: the one LammpsDumpWriter
// writes (ITEM: ATOMS id type x y z radius diameter ix iy, triclinic bounds), or any dump with
// columns id, type, x y (or xu yu), diameter (or radius) and optional ix iy, with orthogonal or
// triclinic bounds. The box strain is xy / L_y (dumps keep only the reduced tilt). Contacts are
// not read: they follow from the positions. Errors name file:line. `frames` gets the number of
// frames in the file when non-null.
Configuration read_lammps_dump(const std::string& path, long frame = -1, long* frames = nullptr);

// Writes a LAMMPS data file (atom_style sphere: id type diameter density x y z ix iy iz,
// density 1). Refuses an existing file unless overwrite.
void write_lammps_data(const std::string& path, const Configuration& c, bool overwrite = false);

// Multi-frame LAMMPS dump ("ITEM: BOX BOUNDS xy xz yz pp pp pp"; columns id type x y z radius
// diameter ix iy) and, if contacts_path is non-empty, a `dump local` file of contacts
// ("ITEM: ENTRIES index i j force overlap", i and j are atom IDs) that OVITO's
// "Load trajectory" reads as bonds. TIMESTEP is Frame::index.
// The disks go to `path` and, when `contacts_path` is given, the contacts with their forces to
// a LAMMPS `dump local` file there; either path may be empty (not both).
class LammpsDumpWriter : public FrameSink {
public:
    LammpsDumpWriter(const std::string& path, const std::string& contacts_path = {},
                     bool overwrite = false);
    ~LammpsDumpWriter() override;
    void consume(const FramePtr& frame) override;
    void write(const Frame& frame);
    void finish() override;  // closes both files, throws InputError on a write failure

private:
    struct Files;
    std::unique_ptr<Files> files_;
};

}  // namespace jam::io
