// Rigid clusters of a contact network by the 2D pebble game (Jacobs & Thorpe, PRL 75, 4051
// (1995); Jacobs & Hendrickson, J. Comput. Phys. 137, 346 (1997)), adapted to a periodic box
// whose shape is held fixed (Lees-Edwards cell, any strain).
//
// The network: the non-rattler disks (rattlers removed iteratively, observables.hpp) joined by
// their contacts, each a central-force bond (frictionless disks: no bond bending). A contact
// that crosses the cell boundary carries its image offset n = (n_x, n_y) (the gain), found from
// r_ij = r_j - r_i + box.image_offset(n_x, n_y).
//
// Counting on the torus. On a fixed periodic cell the trivial motions are the 2 uniform
// translations; a rotation is not a motion of a network that wraps the box. The generic
// rigidity matroid is then the one of Ross (Discrete Comput. Geom. 54, 78 (2015), frameworks
// on the fixed torus): an edge set is independent iff every subset E' spanning V' has
// |E'| <= 2|V'| - 2, and |E'| <= 2|V'| - 3 when E' is balanced (every cycle of E' has zero net
// winding, i.e. it does not wrap the box). It is played as the (2,2) pebble game plus a balance
// test on the set a failed fourth-pebble search reaches (Berardi, Heeringa, Malestein & Theran,
// CCCG 2011); on networks that do not wrap it is exactly the (2,3) game of Jacobs & Hendrickson.
// So:
//   free_dof     = 2 N' - independent_bonds   (N' = non-rattlers; zero modes of the network)
//   floppy_modes = free_dof - 2               (minus the 2 global translations)
//   redundant_bonds = contacts - independent_bonds (states of self-stress)
// A jammed packing with a fixed box needs at least 2N' - 1 contacts (Goodrich, Liu & Nagel,
// PRL 109, 095704 (2012)); it is then rigid with floppy_modes = 0 and at least 1 redundant
// bond (the one carrying the pressure). A shear-stabilised state (box strain relaxed,
// Dagois-Bohy et al. 2012) needs one contact more; the count here still holds the box fixed,
// so it shows as one more redundant bond. A finite cluster that does not wrap the box can still
// rotate: that rotation is one of its floppy modes (an isolated triangle has floppy_modes = 1).
//
// Clusters: every bond belongs to exactly one rigid cluster (a maximal mutually rigid set of
// disks); disks may belong to several (pivots). A single bond is a trivial cluster of 2 disks;
// n_clusters counts clusters of at least 3 disks. A cluster percolates when it wraps the box:
// following its bonds with their image offsets comes back to a disk displaced by a non-zero
// lattice vector (the winding).
#pragma once

#include <string>
#include <vector>

#include "engine/frame.hpp"

namespace jam {

struct RigidityParams {
    // Contacts with force <= min_force (eps/sigma_S) are left out of the network. The default
    // drops the residue FIRE leaves in unjammed states (overlaps ~1e-14 at mean |f| < 1e-14),
    // which is not load-bearing and would show as spurious small clusters; it is the threshold
    // below which the renderer draws no force chain (viz/style.hpp). 0 keeps every overlapping
    // pair, as z and n_rattlers do.
    double min_force = 1e-10;
    int min_contacts = 3;  // rattler threshold (d + 1 in 2D)
    std::vector<std::string> problems() const;
};

struct RigidCluster {
    std::vector<int> particles;  // particle indices, increasing
    int n_bonds = 0;             // bonds (contacts) of the cluster, redundant ones included
    bool percolates = false;     // wraps the periodic box
    int wrap_x = 0, wrap_y = 0;  // one non-zero winding found (lattice cells), if it wraps
};

struct RigidityResult {
    int n = 0;  // disks
    int n_rattlers = 0;
    int n_network = 0;  // non-rattlers N'
    int n_bonds = 0;    // contacts between non-rattlers (above min_force)
    int independent_bonds = 0;
    int redundant_bonds = 0;
    int free_dof = 0;      // 2 N' - independent_bonds
    int floppy_modes = 0;  // free_dof - 2 (0 for an empty network)
    // Clusters sorted by size, largest first; trivial ones (2 disks) included at the end.
    std::vector<RigidCluster> clusters;
    int n_clusters = 0;                   // clusters with >= 3 disks
    int largest_cluster = 0;              // disks in the largest cluster (0 if none has >= 3)
    double largest_cluster_fraction = 0;  // largest_cluster / n
    bool percolates = false;              // some cluster (>= 3 disks) wraps the box
    // Per particle: index into `clusters` of the largest non-trivial cluster it belongs to,
    // -1 if none (floppy or rattler).
    std::vector<int> cluster_of;
    std::vector<bool> rattler;
    // Per contact of the frame (same order): cluster index, -1 if not in the network.
    std::vector<int> bond_cluster;
};

// Runs the pebble game on the frame's contact network (config.box gives the image offsets).
RigidityResult rigid_clusters(const Frame& frame, const RigidityParams& p = {});

// The same on an explicit network: n disks, contacts with r_ij (the minimum-image or any
// periodic-image separation), the box for the image offsets. Rattlers are removed first.
RigidityResult rigid_clusters(const Configuration& config, const ContactList& contacts,
                              const RigidityParams& p = {});

}  // namespace jam
