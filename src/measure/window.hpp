// Circular measurement windows (SPEC section 5), as PFC's measurement circle.
//
// Members: the particles whose centre lies inside the closed circle, |x_p - c| <= R_w; a
//   centre exactly on the circle is a member.
// Coordination value: over the members, sum M_i / N (Itasca form, default) or the Thornton
//   form, where M_i counts every counted interaction of member i under the CountRule,
//   including those with particles outside the window. No member: undefined (NaN, defined =
//   false).
// Porosity: 1 - A_s / (pi R_w^2), where A_s sums the exact intersection area of every disk
//   with the circle (closed-form lens area), members or not; overlaps between disks are
//   counted twice (they are small in a bonded packing).
// Average stress: sigma = 1 / (pi R_w^2 t) sum of w F ⊗ l over interactions, with F the
//   force on the lower-index particle i and l = x_j - x_i the branch vector of each bond
//   (intact) and each listed disk contact (i, j); w is 1/2 for each of i and j that is a
//   member (1 when both are inside, 1/2 when one is). A wall contact of a member adds
//   -F ⊗ (q - x_p), F the force on the particle, q the wall's closest point. Components are
//   stored (xx, xy, yx, yy) with (F ⊗ l)_ab = F_a l_b; tension is positive. Forces are those
//   of the last force evaluation and count whatever the counting rule.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/vec2.hpp"
#include "measure/contact_counting.hpp"
#include "measure/coordination.hpp"

namespace demdfn {

struct WindowCircle {
  Vec2 centre;
  double radius = 0.0;
};

struct WindowOptions {
  CountRule rule = CountRule::paper();
  CoordinationForm form = CoordinationForm::itasca;
};

struct WindowMeasurement {
  WindowCircle circle;
  CoordinationTally tally;  // members and their counts
  double value = 0.0;       // coordination value, NaN when undefined
  bool defined = false;
  double solid_area = 0.0;  // m^2, sum of disk-circle intersection areas
  double porosity = 1.0;
  std::array<double, 4> stress{0.0, 0.0, 0.0, 0.0};  // sxx, sxy, syx, syy, Pa
  std::size_t members() const { return tally.particles; }
};

// Area of the intersection of a disk of radius r and a circle of radius R whose centres are
// d apart (lens area; 0 when apart, pi min(r, R)^2 when one contains the other).
double disk_circle_intersection_area(double r, double big_r, double d);

// Measures many windows of one model state: counts, the particle grid and per-particle
// stress contributions are computed once. Keeps a reference to the model, which must
// outlive the measurer and not move its particles while it is used.
class WindowMeasurer {
 public:
  WindowMeasurer(const StateView& model, const WindowOptions& options = {});
  WindowMeasurement measure(const WindowCircle& circle) const;
  // The members' tally and the value only (porosity and solid area NaN, stress zero): what
  // crack detection reads, at a fraction of the cost.
  WindowMeasurement measure_value(const WindowCircle& circle) const;
  // Indices of the member particles, increasing.
  std::vector<std::uint32_t> members(const WindowCircle& circle) const;
  const std::vector<std::int32_t>& counts() const { return counts_; }

 private:
  StateView model_;  // a copy of the view (the stores it refers to must outlive the measurer)
  WindowOptions options_;
  std::vector<std::int32_t> counts_;
  std::vector<std::array<double, 4>> stress_;  // per particle: sum of f ⊗ branch shares, N m
  CellGrid grid_;
  // Centres and counts in the grid's cell order, so that a value-only window scans memory in
  // order rather than through the index.
  std::vector<double> cell_x_, cell_y_;
  std::vector<std::int32_t> cell_counts_;
  double max_radius_ = 0.0;
};

}  // namespace demdfn
