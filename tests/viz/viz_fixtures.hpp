// Shared helpers for the viz tests: small realistic frames and pixel measurements.
#pragma once

#include "engine/frame.hpp"
#include "viz/image.hpp"
#include "viz/renderer.hpp"

namespace jam::viz::test {

// A packing of n disks relaxed by FIRE at packing fraction phi (below jamming: no overlaps;
// above: a contact network), sheared affinely by `gamma` first. Contacts and observables set.
Frame relaxed_frame(int n, double phi, double gamma = 0.0, std::uint64_t seed = 7);

// A frame from explicit positions/diameters in an L x L box (contacts as given).
Frame manual_frame(double l, const std::vector<Vec2>& pos, const std::vector<double>& diam,
                   double strain = 0.0);

// One Renderer per test executable (creating a GL context is slow).
Renderer& shared_renderer();

// Mean of channel c (0..3) over the pixel rectangle, in [0, 1].
double mean_channel(const Image& img, int c, int x0, int y0, int x1, int y1);

// Count of pixels in the rectangle whose colour differs from `bg` by more than `tol` in any
// channel.
long count_different(const Image& img, Rgba bg, int x0, int y0, int x1, int y1, int tol = 8);

}  // namespace jam::viz::test
