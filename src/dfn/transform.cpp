// Coordinate transforms of imported fracture sets (flip, fit or scale, offset).
#include "dfn/transform.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn {

const char* to_string(FlipY flip) {
  switch (flip) {
    case FlipY::automatic:
      return "auto";
    case FlipY::yes:
      return "yes";
    case FlipY::no:
      return "no";
  }
  return "?";
}

FlipY parse_flip_y(const std::string& value) {
  if (value == "auto") return FlipY::automatic;
  if (value == "yes" || value == "true") return FlipY::yes;
  if (value == "no" || value == "false") return FlipY::no;
  throw Error(fmt::format(
      "flip-y '{}': expected auto (mirror y only for image-like maps whose y points down), yes "
      "or no",
      value));
}

bool flips(FlipY flip, const FractureSet& set) {
  return flip == FlipY::yes || (flip == FlipY::automatic && set.y_axis == YAxis::down);
}

FractureSet transform_fractures(const FractureSet& set, const CoordinateTransform& t,
                                TransformReport* report) {
  if (t.scale && t.fit)
    throw Error("coordinate transform: give either a scale factor or a fit size, not both");
  if (t.scale && (!(*t.scale > 0.0) || !std::isfinite(*t.scale)))
    throw Error(
        fmt::format("coordinate transform: scale {} must be positive and finite", *t.scale));
  if (t.fit && (!((*t.fit)[0] > 0.0) || !((*t.fit)[1] > 0.0) || !std::isfinite((*t.fit)[0]) ||
                !std::isfinite((*t.fit)[1])))
    throw Error(fmt::format("coordinate transform: fit size {} x {} must be positive and finite",
                            (*t.fit)[0], (*t.fit)[1]));
  if (!std::isfinite(t.offset.x) || !std::isfinite(t.offset.y))
    throw Error("coordinate transform: offset must be finite");

  const Box b = set.domain ? set.domain->bounds() : set.bounds();
  double s = t.scale.value_or(1.0);
  Vec2 shift = t.offset;
  if (t.fit) {
    if (b.empty() || (b.width() <= 0.0 && b.height() <= 0.0))
      throw Error(
          "coordinate transform: cannot fit a set with no extent (no fractures, or all on "
          "one point)");
    const double W = (*t.fit)[0], H = (*t.fit)[1];
    const double sx = b.width() > 0.0 ? W / b.width() : 1e300;
    const double sy = b.height() > 0.0 ? H / b.height() : 1e300;
    s = std::min(sx, sy);
    shift.x += -s * b.x0 + 0.5 * (W - s * b.width());
    shift.y += -s * b.y0 + 0.5 * (H - s * b.height());
  }
  const double mirror = b.empty() ? 0.0 : b.y0 + b.y1;
  auto map = [&](Vec2 p) {
    if (t.flip_y) p.y = mirror - p.y;
    return Vec2{s * p.x + shift.x, s * p.y + shift.y};
  };
  FractureSet out = set;
  if (!t.identity()) out.crs.reset();
  if (t.flip_y) out.y_axis = set.y_axis == YAxis::up ? YAxis::down : YAxis::up;
  for (auto& f : out.fractures)
    for (auto& p : f.points) p = map(p);
  if (set.domain) {
    const Domain& d = *set.domain;
    if (d.shape == Domain::Shape::rectangle) {
      const Vec2 a = map({d.x0, d.y0}), c = map({d.x1, d.y1});
      out.domain = Domain::rectangle(std::min(a.x, c.x), std::min(a.y, c.y), std::max(a.x, c.x),
                                     std::max(a.y, c.y));
    } else if (d.shape == Domain::Shape::circle) {
      out.domain = Domain::circle(map(d.centre), s * d.radius);
    } else {
      auto rings = d.rings;
      for (auto& ring : rings)
        for (auto& p : ring) p = map(p);
      out.domain = Domain::polygon(std::move(rings));
    }
  } else if (t.fit) {
    out.domain = Domain::rectangle(0.0, 0.0, (*t.fit)[0], (*t.fit)[1]);
  }
  if (report) {
    report->scale = s;
    report->shift = shift;
    report->flipped = t.flip_y;
  }
  return out;
}

}  // namespace demdfn
