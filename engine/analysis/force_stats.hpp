// Statistics of the contact forces of one frame: the distribution of f/<f> (Radjai, Jean,
// Moreau & Roux, PRL 77, 274 (1996)), the strong and weak subnetworks f > <f> and f <= <f>
// (Radjai, Wolf, Jean & Moreau, PRL 80, 61 (1998)) and the fabric tensor of each.
//
// Fabric tensor R_ab = <n_a n_b> over contacts, n = r_ij / |r_ij| (trace 1). In 2D
// R = (1/2) [[1 + a cos 2t, a sin 2t], [a sin 2t, 1 - a cos 2t]], so the anisotropy
// a = lambda_max - lambda_min (0: isotropic, 1: all contacts along one axis) and t is the
// direction of the major eigenvector (degrees in (-90, 90], from the x axis). Under simple shear
// x += gamma y with gamma > 0 the compressive axis is at -45 degrees, where contacts form and the
// strong network lines up.
#pragma once

#include <string>
#include <vector>

#include "engine/frame.hpp"

namespace jam {

struct ForceStatsParams {
    int bins = 20;         // histogram bins
    double max_ratio = 0;  // upper edge of the histogram in f/<f>; 0: the largest f/<f>
    double min_force = 0;  // contacts with force <= this (eps/sigma_S) are left out
    std::vector<double> tail_thresholds{2.0, 3.0, 5.0};  // reported P(f/<f> > x)
    std::vector<std::string> problems() const;
};

struct Fabric {
    int contacts = 0;
    Mat2 tensor = Mat2::Zero();  // <n n^T>
    double anisotropy = 0;       // lambda_max - lambda_min, in [0, 1]
    double angle_deg = 0;        // major axis direction
};

struct ForceStats {
    int n_contacts = 0;
    double mean = 0, max = 0;  // force, eps/sigma_S
    double max_ratio = 0;      // max / mean
    // Histogram of x = f/<f>: bins of width edges[k+1] - edges[k] over [0, hi]; density is
    // the probability density P(x) (sums to 1 with the widths); count per bin.
    std::vector<double> edges, density;
    std::vector<int> count;
    // Tail: P(x > threshold) for each of params.tail_thresholds, and the rate beta of an
    // exponential tail P(x) ~ exp(-beta x) fitted above x = 1 (maximum likelihood:
    // 1 / beta = mean of x - 1 over x > 1; 0 if no contact is above <f>).
    std::vector<double> tail_thresholds, tail_fraction;
    double tail_beta = 0;
    // Strong (f > <f>) and weak subnetworks.
    int n_strong = 0, n_weak = 0;
    double strong_force_share = 0;     // sum of f over strong / sum over all
    double strong_pressure_share = 0;  // sum of |r| f over strong / over all (its share of P)
    Fabric all, strong, weak;
};

Fabric fabric_tensor(const ContactList& contacts, double min_force = 0);
ForceStats force_stats(const Frame& frame, const ForceStatsParams& p = {});

}  // namespace jam
