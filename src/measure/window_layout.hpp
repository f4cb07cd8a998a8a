// Window layouts (SPEC section 5): a regular orthogonal grid of circular windows covering the
// sample. Centres are spaced `spacing` apart (default 2 R_w: tangent circles), the grid is
// centred on the sample's bounding box and has ceil(width / spacing) x ceil(height /
// spacing) windows. A window is flagged `cut` when the closed disc of radius R_w + margin is
// not inside the sample domain (boundary particles have fewer contacts); cut windows are
// measured but excluded from crack detection by default.
#pragma once
#include <cstdint>
#include <vector>

#include "dfn/fracture.hpp"
#include "measure/window.hpp"

namespace demdfn {

inline constexpr std::uint8_t kWindowCut = 1;    // disc leaves the sample
inline constexpr std::uint8_t kWindowEmpty = 2;  // value undefined (no member)

struct WindowLayoutOptions {
  double radius = 0.0;   // R_w, m (> 0)
  double spacing = 0.0;  // centre spacing, m; 0: 2 R_w
  double margin = 0.0;   // extra distance a window must keep from the boundary, m
};

struct WindowLayout {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;  // centre of window (0, 0)
  double spacing = 0.0;
  double radius = 0.0;
  std::vector<std::uint8_t> flags;  // per window, row-major j * nx + i
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  Vec2 centre(int i, int j) const { return {x0 + i * spacing, y0 + j * spacing}; }
  Vec2 centre(std::size_t k) const {
    return centre(static_cast<int>(k % nx), static_cast<int>(k / nx));
  }
  WindowCircle circle(std::size_t k) const { return {centre(k), radius}; }
};

// R_w from the dimensionless window size R_w / 2R.
inline double window_radius_from_ratio(double ratio, double mean_radius) {
  return ratio * 2.0 * mean_radius;
}

// The grid over `sample`. Throws demdfn::Error for a non-positive radius or spacing.
WindowLayout grid_layout(const Domain& sample, const WindowLayoutOptions& options);

// The bounding rectangle of the disks (centre +- radius): the sample of a model built from a
// rectangular config.
Domain model_extent(const StateView& model);

// The part of a nominal sample the disks fill: for a rectangle, model_extent; for a circle,
// the circle about the same centre through the farthest disk edge. Window margins are kept
// from this boundary, so that the outermost row of disks (fewer contacts) stays out of the
// windows even when the packing leaves a gap below the nominal edge.
Domain packed_domain(const StateView& model, const Domain& nominal);

}  // namespace demdfn
