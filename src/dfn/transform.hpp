// Scaling and translation of imported fracture coordinates (pixels, map units) into model
// units. Applied in this order, to the fractures and to the set's domain:
//   1. flip_y: y -> (b.y0 + b.y1) - y, mirroring within the reference box b (for image-like
//      coordinates whose y axis points down); b is the domain's bounds if the set has a
//      domain, else the bounding box of the fractures;
//   2. fit = (W, H): uniform scale s = min(W / b.width, H / b.height) and shift that put b in
//      the W x H rectangle [0, W] x [0, H], centred along the direction with room to spare
//      (keeps the aspect ratio); a set without a domain gets [0, W] x [0, H] as its domain;
//      or scale: x -> s x (about the origin);
//   3. offset: x -> x + offset.
// The result has no CRS (its coordinates are no longer the map's) and its y axis points the
// other way when it was flipped.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "dfn/fracture.hpp"

namespace demdfn {

// `--flip-y auto|yes|no`: auto mirrors a set whose y axis points down (image pixels, FracPaQ
// files) and leaves a y-up set (GIS maps, models) as it is.
enum class FlipY : std::uint8_t { automatic, yes, no };
const char* to_string(FlipY flip);
// "auto" | "yes" | "no" (also "true" / "false"); throws demdfn::Error naming the rule.
FlipY parse_flip_y(const std::string& value);
// Whether `flip` mirrors `set`.
bool flips(FlipY flip, const FractureSet& set);

struct CoordinateTransform {
  bool flip_y = false;
  std::optional<double> scale;               // exclusive with fit
  std::optional<std::array<double, 2>> fit;  // W, H
  Vec2 offset;

  bool identity() const { return !flip_y && !scale && !fit && offset.x == 0.0 && offset.y == 0.0; }

  bool operator==(const CoordinateTransform&) const = default;
};

struct TransformReport {
  double scale = 1.0;  // overall factor applied to lengths
  Vec2 shift;          // x_new = scale * x_flipped + shift
  bool flipped = false;
};

// Throws demdfn::Error for a non-positive scale or fit size, scale together with fit, or a
// fit of a set with no extent.
FractureSet transform_fractures(const FractureSet& set, const CoordinateTransform& t,
                                TransformReport* report = nullptr);

}  // namespace demdfn
