// Rose diagrams of axial orientations (fracture traces): one sector per orientation bin, drawn
// at its angle and at the opposite one (an axial angle a is also a + 180), as the map shows
// them: 0 degrees along +x, counter-clockwise, so the rose lies like the traces on the map.
// Sectors have an area proportional to the value (radius ~ sqrt), so that a bin with twice
// the count looks twice as big; rings mark values.
#pragma once
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/palette.hpp"

namespace demdfn::plot {

struct RoseDiagram {
  std::string title{};
  std::string subtitle{};           // one line under the title, e.g. "240 traces, 10 deg bins"
  std::vector<double> edges_deg{};  // bin edges, ascending, within [0, 180]
  std::vector<double> values{};     // one per bin (counts or summed lengths), >= 0
  std::string value_label{};        // the quantity, for the ring labels, e.g. "length (m)"
  double value_scale = 1.0;         // printed ring value = value * scale
  Rgb color = colors::blue;

  // Where the point at `value` along direction `angle_deg` lands in a width x height picture.
  Pixel pixel_of(double angle_deg, double value, int width, int height) const;

  // Writes the figure; throws demdfn::Error naming the path when it cannot be written, or for
  // edges and values of inconsistent sizes, edges outside [0, 180] or a negative value.
  void save_png(const std::string& path, int width = 1000, int height = 1000) const;
};

}  // namespace demdfn::plot
