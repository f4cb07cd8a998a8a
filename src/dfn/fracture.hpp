// Fractures, fracture sets and the domain they live in. A fracture is a polyline of at least
// one segment (a straight crack is a two-point polyline) with an id, a set id and optional
// attributes. Everything is in the model's length unit (m inside demdfn).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "dfn/map_crs.hpp"

namespace demdfn {

// Axis-aligned bounding box; empty() until a point is added.
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  bool empty() const { return x0 > x1 || y0 > y1; }
  void add(Vec2 p);
  void add(const Box& b);
  double width() const { return empty() ? 0.0 : x1 - x0; }
  double height() const { return empty() ? 0.0 : y1 - y0; }
};

// The region a fracture set is generated in, truncated to, or measured over. Samples are
// rectangles and circles; a polygon is a mapped target area (a GIS Polygon or MultiPolygon).
struct Domain {
  enum class Shape : std::uint8_t { rectangle, circle, polygon };
  Shape shape = Shape::rectangle;
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;  // rectangle; a polygon's bounding box
  Vec2 centre;                                    // circle
  double radius = 0.0;                            // circle
  // polygon: closed rings without the repeated first point, outer boundaries and holes
  // alike; a point is inside by the even-odd rule, so a ring inside another is a hole.
  std::vector<std::vector<Vec2>> rings;

  static Domain rectangle(double x0, double y0, double x1, double y1);
  static Domain circle(Vec2 centre, double radius);
  // Throws demdfn::Error for a ring of fewer than three distinct points, a non-finite
  // coordinate or no area. A closing point equal to the first is dropped.
  static Domain polygon(std::vector<std::vector<Vec2>> rings);

  double area() const;
  Box bounds() const;
  // Smaller side of the rectangle, or the diameter of the circle: the size deterministic
  // placements scale their defaults with.
  double size() const;
  Vec2 middle() const;
  bool contains(Vec2 p) const;  // closed region
  // Distance from p to the boundary (the rectangle's sides, the circle, the rings).
  double boundary_distance(Vec2 p) const;
  // True when the closed disc (c, r) lies inside the closed domain.
  bool contains_disc(Vec2 c, double r) const;
  // Region grown by `margin` on every side (rectangle stays a rectangle, circle a circle);
  // throws demdfn::Error for a polygon.
  Domain grown(double margin) const;
  std::string describe() const;
};

struct Fracture {
  std::int64_t id = 0;
  std::int32_t set = 0;
  std::vector<Vec2> points;  // >= 2 points: segment k joins points[k] and points[k+1]
  std::optional<double> aperture;
  std::string name;

  std::size_t segment_count() const { return points.size() < 2 ? 0 : points.size() - 1; }
  double length() const;
  Box bounds() const;
  // Axial orientation of the chord first -> last point, degrees in [0, 180), counter-clockwise
  // from the x axis.
  double orientation_deg() const;
  // Point halfway along the polyline (by length).
  Vec2 midpoint() const;
};

// Straight fracture of length `length` centred at `centre`, dip `dip_deg` counter-clockwise
// from the x axis.
Fracture make_segment_fracture(Vec2 centre, double length, double dip_deg, std::int64_t id = 0,
                               std::int32_t set = 0);

// Which way a set's y axis points: up in models and GIS maps, down in image pixel
// coordinates (FracPaQ node files). `--flip-y auto` mirrors exactly the sets whose y points
// down, so that every map ends up the right way up.
enum class YAxis : std::uint8_t { up, down };
const char* to_string(YAxis axis);

struct FractureSet {
  std::vector<Fracture> fractures;
  std::optional<Domain> domain;  // the mapped / generated region, used by statistics
  YAxis y_axis = YAxis::up;
  // The map's CRS when the file named one (coordinates are then in metres); none for model
  // sets and formats without a CRS.
  std::optional<MapCrs> crs;

  std::size_t size() const { return fractures.size(); }
  std::size_t segment_count() const;
  double total_length() const;
  Box bounds() const;
  // Throws demdfn::Error naming the first fracture with fewer than two points or a
  // non-finite coordinate.
  void validate(const std::string& context) const;
  // Appends another set's fractures (their ids are kept).
  void append(const FractureSet& other);
};

// Axial angle reduced to [0, 180) degrees.
double axial_deg(double angle_deg);

}  // namespace demdfn
