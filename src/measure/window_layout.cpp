// Square and hexagonal grids of measurement windows, shifted by grid phases.
#include "measure/window_layout.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/resources.hpp"

namespace demdfn {

const char* to_string(LayoutKind kind) {
  return kind == LayoutKind::hexagonal ? "hexagonal" : "square";
}

std::optional<LayoutKind> layout_kind_from_name(std::string_view name) {
  if (name == "square") return LayoutKind::square;
  if (name == "hexagonal") return LayoutKind::hexagonal;
  return std::nullopt;
}

namespace {

double radical_inverse(std::size_t index, std::size_t base) {
  double value = 0.0, scale = 1.0 / static_cast<double>(base);
  for (; index > 0; index /= base, scale /= static_cast<double>(base))
    value += static_cast<double>(index % base) * scale;
  return value;
}

bool is_fraction(double f) {
  return f >= 0.0 && f < 1.0;
}

}  // namespace

std::vector<Vec2> grid_phases(std::size_t count) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < count; ++k)
    out.push_back({radical_inverse(k, 2), radical_inverse(k, 3)});
  return out;
}

namespace {

// Bytes per window at a map's peak: the layout's flags, the map's values and tallies, the
// inversion's raster cell and the output rows, with headroom.
constexpr double kBytesPerWindow = 512.0;

// The grid's size before it is allocated: beyond the memory limit (core/resources.hpp), or
// beyond what an int counts, it is refused with the estimate.
void require_window_grid(const Box& box, double spacing, double row_spacing) {
  const double nx = std::ceil(box.width() / spacing) + 1.0;
  const double ny = std::ceil(box.height() / row_spacing) + 1.0;
  const double windows = nx * ny;
  const std::string detail =
      fmt::format("{} x {} windows of spacing {} m", format_count(nx), format_count(ny), spacing);
  const std::string advice = "use a larger window spacing (or window)";
  if (!(nx < 1e9 && ny < 1e9 && windows < 2e9))
    throw ResourceError(fmt::format("the window grid would hold {} ({} windows), more than a "
                                    "map can index; {}",
                                    detail, format_count(windows), advice),
                        windows * kBytesPerWindow, memory_limit());
  require_memory("the window grid", windows * kBytesPerWindow, detail, advice);
}

}  // namespace

WindowLayout grid_layout(const Domain& sample, const WindowLayoutOptions& options) {
  if (!(options.radius > 0.0)) throw Error("window layout: radius must be positive");
  const double spacing =
      options.spacing > 0.0 ? options.spacing : kDefaultSpacingFactor * options.radius;
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error("window layout: spacing must be positive");
  if (!is_fraction(options.phase.x) || !is_fraction(options.phase.y))
    throw Error(fmt::format("window layout: grid phase ({}, {}) is outside [0, 1)^2",
                            options.phase.x, options.phase.y));
  const bool hex = options.kind == LayoutKind::hexagonal;
  const Box box = sample.bounds();
  if (!(2.0 * options.radius <= std::max(box.width(), box.height())))
    throw Error(
        fmt::format("window layout: the window radius R_w = {} m is too large for the "
                    "{} x {} m sample: a window must fit in it (2 R_w <= its longer "
                    "side)",
                    options.radius, box.width(), box.height()));
  require_window_grid(box, spacing, hex ? 0.5 * std::sqrt(3.0) * spacing : spacing);
  WindowLayout l;
  l.kind = options.kind;
  l.phase = options.phase;
  l.spacing = spacing;
  l.row_spacing = hex ? 0.5 * std::sqrt(3.0) * spacing : spacing;
  l.row_shift = hex ? 0.5 * spacing : 0.0;
  l.radius = options.radius;
  l.nx = std::max(1, static_cast<int>(std::ceil(box.width() / spacing - 1e-9)));
  l.ny = std::max(1, static_cast<int>(std::ceil(box.height() / l.row_spacing - 1e-9)));
  l.x0 = 0.5 * (box.x0 + box.x1) - 0.5 * (l.nx - 1) * spacing;
  l.y0 = 0.5 * (box.y0 + box.y1) - 0.5 * (l.ny - 1) * l.row_spacing;
  // A shifted grid gains a column (row) on the low side; the added row keeps the rows of the
  // centred grid shifted as they were.
  if (options.phase.x > 0.0) {
    l.x0 += (options.phase.x - 1.0) * spacing;
    ++l.nx;
  }
  if (options.phase.y > 0.0) {
    l.y0 += (options.phase.y - 1.0) * l.row_spacing;
    ++l.ny;
    l.shifted_parity = 0;
  }
  l.sample = sample;
  l.margin = options.margin;
  l.flags.assign(l.size(), 0);
  for (std::size_t k = 0; k < l.size(); ++k)
    if (!l.inside(l.centre(k))) l.flags[k] |= kWindowCut;
  return l;
}

Domain model_extent(const StateView& model) {
  const ParticleStore& p = model.particles;
  if (p.size() == 0) throw Error("model extent: the model has no particles");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    x0 = std::min(x0, p.x[k] - p.radius[k]);
    y0 = std::min(y0, p.y[k] - p.radius[k]);
    x1 = std::max(x1, p.x[k] + p.radius[k]);
    y1 = std::max(y1, p.y[k] + p.radius[k]);
  }
  return Domain::rectangle(x0, y0, x1, y1);
}

Domain packed_domain(const StateView& model, const Domain& nominal) {
  if (nominal.shape == Domain::Shape::rectangle) return model_extent(model);
  const ParticleStore& p = model.particles;
  if (p.size() == 0) throw Error("model extent: the model has no particles");
  double reach = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    reach = std::max(
        reach, std::hypot(p.x[k] - nominal.centre.x, p.y[k] - nominal.centre.y) + p.radius[k]);
  return Domain::circle(nominal.centre, reach);
}

}  // namespace demdfn
