// Crack ends below the window spacing, from the coordination deficit profile along a crack's
// axis (LengthEstimator::deficit_profile; docs/coordination.md, "Crack length estimators").
//
// A window's deficit is what its members lack against the intact matrix: d = N (m - v), N its
// members, v its value, m the matrix value; for the Itasca form, the number of ends of removed
// links among its members. Windows of the map's radius R_w are placed along the crack's axis
// (the principal axis of its cracked windows, weighted by their deficits) every `step`; their
// deficits D(t) form the profile. A straight crack occupying [a, b] on the axis removes links
// at a uniform rate along its length, so D is the crack's indicator convolved with the
// response of one window to one unit of crack, a kernel symmetric about the window's centre:
//   - inside the crack, away from its ends, D is a plateau P (the calibration: what a window of
//     radius R_w sees of this crack);
//   - at a tip b, the ramp of D is antisymmetric about b, so that
//       b = t + (1 / P) * integral of D from t to beyond the tip,
//     for any t at which a window is still wholly inside the crack. This is a window of radius
//     R_w at a straight crack tip: it sees exactly half the plateau.
// Both ends follow from the profile's two tails, linear in the deficits (the scatter of single
// windows moves an end both ways alike), P being the mean of the profile inside the crack. A
// tail ends where the profile, averaged over a window diameter, first reaches zero, or at its
// lowest point when it never does (another crack within a window's reach). A crack whose profile
// has no window wholly inside it (shorter than about 2 (R_w + sqrt(3) R)) uses the profile's
// largest value as P and underestimates.
//
// Only the ends, the length and the orientation of a crack change; its cells, and therefore
// the matching and the merged / split / missed counts, stay those of the component.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "inversion/crack_extraction.hpp"

namespace demdfn {

// The deficit of a window of the map's radius centred at a point.
using DeficitProbe = std::function<double(Vec2)>;

// The map's windows as the estimator sees them (for the axes of the cracks).
struct DeficitField {
  RasterGeometry raster;
  double radius = 0.0;           // R_w, m
  double band_half_width = 0.0;  // m: removed links' ends lie within this of the crack line
  std::vector<double> deficit;   // per window: N (m - v); 0 where unusable
};

struct DeficitProfileOptions {
  double step = 0.0;  // between profile windows, m; 0: min(R_w / 4, band_half_width / 3)
};

// Re-estimates the ends and length (and orientation) of each crack in place.
void estimate_ends_from_deficits(std::vector<ExtractedCrack>& cracks, const DeficitField& field,
                                 const DeficitProbe& probe,
                                 const DeficitProfileOptions& options = {});

}  // namespace demdfn
