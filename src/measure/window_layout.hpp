// Window layouts (SPEC section 5): a grid of circular windows covering the sample.
//   square     centres spaced `spacing` apart in rows and columns (default
//              kDefaultSpacingFactor R_w = 2 R_w: tangent circles; below 2 R_w the windows
//              overlap), ceil(width / spacing) x
//              ceil(height / spacing) windows centred on the sample's bounding box;
//   hexagonal  rows spacing * sqrt(3) / 2 apart, every other row shifted by spacing / 2
//              (the densest covering of the plane by equal circles has spacing sqrt(3) R_w).
// A grid phase (fx, fy) in [0, 1)^2 shifts the whole grid by (fx spacing, fy row spacing) and
// adds a column (row) on the low side when the shift is not zero, so that every phase covers
// the sample; phase (0, 0) is the centred grid. grid_phases(K) gives K phases spread evenly over
// the unit square (Halton sequence in bases 2 and 3, the first being (0, 0)): a crack's ends
// then fall at every sub-spacing position relative to the grid, and the error of a window size
// becomes an average over those positions instead of one draw.
// A window is flagged `cut` when the closed disc of radius R_w + margin is not inside the
// sample domain (boundary particles have fewer contacts); cut windows are measured but
// excluded from crack detection by default.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "dfn/fracture.hpp"
#include "measure/window.hpp"

namespace demdfn {

inline constexpr std::uint8_t kWindowCut = 1;    // disc leaves the sample
inline constexpr std::uint8_t kWindowEmpty = 2;  // value undefined (no member)
// The default window spacing / R_w of every layout (a layout's, a sweep's and a run's
// [measure] spacing_factor): tangent circles.
inline constexpr double kDefaultSpacingFactor = 2.0;

enum class LayoutKind { square, hexagonal };
const char* to_string(LayoutKind kind);
std::optional<LayoutKind> layout_kind_from_name(std::string_view name);

struct WindowLayoutOptions {
  double radius = 0.0;   // R_w, m (> 0)
  double spacing = 0.0;  // centre spacing within a row, m; 0: kDefaultSpacingFactor R_w
  double margin = 0.0;   // extra distance a window must keep from the boundary, m
  LayoutKind kind = LayoutKind::square;
  Vec2 phase{0.0, 0.0};  // grid shift as fractions of (spacing, row spacing), each in [0, 1)
};

struct WindowLayout {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;  // centre of window (0, 0)
  double spacing = 0.0;       // between centres in a row
  double row_spacing = 0.0;   // between rows (= spacing for a square grid)
  double row_shift = 0.0;     // x shift of the shifted rows (hexagonal: spacing / 2)
  int shifted_parity = 1;     // rows j with j % 2 == shifted_parity are shifted
  double radius = 0.0;
  LayoutKind kind = LayoutKind::square;
  Vec2 phase{0.0, 0.0};
  Domain sample;                    // the windows' flags were set against this domain
  double margin = 0.0;              // and this margin
  std::vector<std::uint8_t> flags;  // per window, row-major j * nx + i
  // Whether a disc of this layout's radius centred at c keeps the margin inside the sample
  // (an unflagged window's condition).
  bool inside(Vec2 c) const { return sample.contains_disc(c, radius + margin); }
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  Vec2 centre(int i, int j) const {
    return {x0 + i * spacing + (j % 2 == shifted_parity ? row_shift : 0.0), y0 + j * row_spacing};
  }
  Vec2 centre(std::size_t k) const {
    return centre(static_cast<int>(k % nx), static_cast<int>(k / nx));
  }
  WindowCircle circle(std::size_t k) const { return {centre(k), radius}; }
};

// K grid phases in [0, 1)^2: the Halton points of bases 2 and 3 with indices 0 .. K-1.
std::vector<Vec2> grid_phases(std::size_t count);

// R_w from the dimensionless window size R_w / 2R.
inline double window_radius_from_ratio(double ratio, double mean_radius) {
  return ratio * 2.0 * mean_radius;
}

// The grid over `sample`. Throws demdfn::Error for a non-positive radius or spacing, or a
// phase outside [0, 1)^2.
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
