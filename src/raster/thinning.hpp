// Thinning a binary raster to a one-pixel-wide skeleton (step 5 of the image pipeline, and the
// skeleton extraction of the crack inversion).
//   zhang_suen  Zhang & Suen (1984), "A fast parallel algorithm for thinning digital
//               patterns", CACM 27(3): two sub-iterations removing south-east then north-west
//               boundary pixels that are not end points and whose removal keeps connectivity;
//   guo_hall    Guo & Hall (1989), "Parallel thinning with two-subiteration algorithms",
//               CACM 32(3): the same scheme with a different deletion test; it keeps
//               diagonal lines slightly better and leaves fewer 2-pixel-thick spots.
// Both leave places where the skeleton is 4-connected (staircases, corners). A final pass
// removes every corner pixel (two 4-neighbours at right angles) that is a simple point
// (Yokoi 8-connectivity number 1), so the skeleton is minimal in 8-connectivity: a line
// pixel has exactly two neighbours, and pixels with three or more are junctions. The pass
// never changes the topology (components, holes) and never shortens a line.
// Input: any non-zero pixel is foreground. Output: 0/1. Pixels beyond the border are
// background.
#pragma once
#include <cstdint>
#include <string>

#include "raster/image.hpp"

namespace demdfn {

enum class ThinningMethod : std::uint8_t { zhang_suen, guo_hall };
const char* to_string(ThinningMethod method);
ThinningMethod parse_thinning_method(const std::string& name);  // "zhang-suen" | "guo-hall"

Image8 thin(const Image8& mask, ThinningMethod method = ThinningMethod::zhang_suen);

// The sub-iterations only, without the final pass (the crack inversion's skeleton, whose
// junction test counts a staircase corner as a neighbour).
Image8 thin_subiterations(const Image8& mask, ThinningMethod method = ThinningMethod::zhang_suen);

// Only the final pass: removes simple staircase corners until none is left.
void make_minimal_8_connected(Image8& skeleton);

// Number of foreground 8-neighbours of pixel (c, r).
int neighbour_count(const Image8& image, int c, int r);

}  // namespace demdfn
