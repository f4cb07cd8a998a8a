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
#pragma once
#include <array>
#include <optional>

#include "dfn/fracture.hpp"

namespace demdfn {

struct CoordinateTransform {
  bool flip_y = false;
  std::optional<double> scale;               // exclusive with fit
  std::optional<std::array<double, 2>> fit;  // W, H
  Vec2 offset;

  bool identity() const { return !flip_y && !scale && !fit && offset.x == 0.0 && offset.y == 0.0; }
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
