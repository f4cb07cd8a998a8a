// Axes shared by every figure type: what the caller says about an axis (label, unit scale,
// fixed or automatic limits), "nice" tick values (1-2-5 steps) and how numbers are printed.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace demdfn::plot {

// Continuous image coordinates: pixel (column c, row r) covers [c, c+1) x [r, r+1), so its
// centre is (c + 0.5, r + 0.5); rows grow downwards.
struct Pixel {
  double x = 0.0, y = 0.0;
};

// One axis of a figure. Data, limits and overlays are always given in physical units; `scale`
// only changes the printed numbers (tick = value * scale), e.g. scale 1000 with "x (mm)".
struct Axis {
  std::string label{};                 // with its unit, e.g. "axial strain (%)"
  double scale = 1.0;                  // printed value = physical value * scale; must be > 0
  std::optional<double> min{}, max{};  // fixed limits (physical units); unset: from the data
  double padding = 0.05;               // auto limits: fraction of the data span added per side
  bool log = false;       // logarithmic (line plots): ticks at decades; values <= 0 not drawn
  bool reversed = false;  // y axis growing downwards (scenes of image-like maps)
};

// Where the legend goes. Inside positions are corners/edges of the plot area; `best` picks the
// inside position that covers the fewest data; `outside_right` and `below` take space next to
// the plot so that nothing is covered.
enum class LegendPlace {
  best,
  upper_right,
  upper_left,
  lower_left,
  lower_right,
  outside_right,
  below,
  none,
};

struct Ticks {
  std::vector<double> values{};  // ascending, all inside [lo, hi] (up to rounding)
  double step = 1.0;             // 1, 2 or 5 times a power of ten
};

// The widest set of at most max_count ticks on multiples of a 1-2-5 step inside [lo, hi]
// (Heckbert's "nice numbers", keeping only the ticks inside the range). lo > hi is swapped;
// lo == hi gives the single tick lo. Throws demdfn::Error on a non-finite range.
Ticks nice_ticks(double lo, double hi, int max_count = 6);

// Tick labels sharing one format: fixed notation with just enough decimals for the step
// ("0", "0.2", "0.25"), or "2.5e7"-style when the magnitudes are very large or the step very
// small. Never prints "-0" or binary noise such as "0.30000000000000004".
std::vector<std::string> tick_labels(const Ticks& ticks);

// A single number with at most `significant` significant digits, trailing zeros dropped
// ("0.3", "1250", "1.5e-05").
std::string format_number(double value, int significant = 4);

// The limits (physical units) an axis shows for data spanning [data_lo, data_hi]: fixed limits
// where set, otherwise the data range widened by `padding`; a zero-width range is widened by
// 10 % of its magnitude (or 1 when it is 0) on each side. Non-finite data (no data at all)
// gives [0, 1]. Throws demdfn::Error if the result is empty or the scale is not positive.
std::pair<double, double> axis_limits(const Axis& axis, double data_lo, double data_hi);

// A logarithmic axis: ticks at the powers of ten inside [lo, hi] (given as log10 of the
// printed values), with 2 and 5 times them when fewer than three decades show.
Ticks log_ticks(double log_lo, double log_hi);
// Limits of a logarithmic axis for positive data in [data_lo, data_hi]: fixed limits where set,
// otherwise the range widened by `padding` of its span in decades (a single value: by half a
// decade). Throws demdfn::Error when the data or a fixed limit is not positive.
std::pair<double, double> log_axis_limits(const Axis& axis, double data_lo, double data_hi);

}  // namespace demdfn::plot
