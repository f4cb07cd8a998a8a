// Internal to src/plot: drawing plot::Overlays in a frame, their legend entries, and the data
// pixels they cover (for legend placement). Also text labels placed to avoid the data.
#pragma once
#include <string>
#include <vector>

#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"
#include "plot/detail/legend.hpp"
#include "plot/overlay.hpp"

namespace demdfn::plot::detail {

// Order: segments, polylines, circles, markers, labels; clipped to the plot area.
void draw_overlays(Canvas& canvas, const Frame& frame, const Overlays& overlays);

void overlay_legend(const Overlays& overlays, const Style& st, std::vector<LegendEntry>& out);

void overlay_samples(const Frame& frame, const Overlays& overlays, std::vector<Pixel>& out);

enum class LabelSide { right, left, centre };

struct PlacedLabel {
  double x0 = 0, ym = 0;  // text start and middle of its capitals
  Rect box;               // the text with a small margin
};

// A label at `at`: starting a little right of it, ending a little left of it, or centred on
// it; a right label that would leave `keep_inside` flips to the left, and the result is moved
// to stay inside.
PlacedLabel place_label(const Style& st, const std::string& text, Pixel at, LabelSide side,
                        const Rect& keep_inside);

// Draws it; `boxed` puts a translucent white box behind it.
void draw_label(Canvas& canvas, const Style& st, const std::string& text, Pixel at, LabelSide side,
                bool boxed, Rgb color, const Rect& keep_inside);

struct LabelSpot {
  Pixel at;
  LabelSide side;
};

// The candidate whose label covers the fewest of `samples` (the first one on ties).
LabelSpot least_covered(const Style& st, const std::string& text,
                        const std::vector<LabelSpot>& candidates, const Rect& keep_inside,
                        const std::vector<Pixel>& samples);

}  // namespace demdfn::plot::detail
