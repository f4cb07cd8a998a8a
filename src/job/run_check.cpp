#include "job/run_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "config/config_parser.hpp"
#include "core/error.hpp"
#include "core/resources.hpp"
#include "core/step_limits.hpp"
#include "dfn/clip.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/segment_geometry.hpp"
#include "imaging/image_dfn_source.hpp"

namespace demdfn {

namespace {

double largest_radius(const PackingParams& p) {
  if (p.kind != PackingParams::Kind::polydisperse) return p.radius;
  return 2.0 * p.radius_ratio * p.radius / (1.0 + p.radius_ratio);
}

Domain sample_domain(const SampleParams& s) {
  if (s.shape == SampleParams::Shape::disc)
    return Domain::circle({0.5 * s.diameter, 0.5 * s.diameter}, 0.5 * s.diameter);
  return Domain::rectangle(0.0, 0.0, s.width, s.height);
}

std::string describe_sample(const SampleParams& s) {
  if (s.shape == SampleParams::Shape::disc)
    return fmt::format("the disc of diameter {} m centred at ({}, {})", s.diameter,
                       0.5 * s.diameter, 0.5 * s.diameter);
  return fmt::format("[0, {}] x [0, {}] m", s.width, s.height);
}

void check_walls(const Config& c, double r_max) {
  const Domain near = sample_domain(c.sample).grown(2.0 * r_max);
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const WallParams& w = c.walls[k];
    double t0 = 0.0, t1 = 0.0;
    if (clip_segment(w.p1, w.p2, near, t0, t1)) continue;
    throw Error(fmt::format(
        "{}: wall[{}] '{}': the wall from ({}, {}) to ({}, {}) does not reach the sample ({}); "
        "a wall must touch the sample or lie within one particle diameter ({} m) of it",
        c.source, k, w.name, w.p1.x, w.p1.y, w.p2.x, w.p2.y, describe_sample(c.sample),
        2.0 * r_max));
  }
}

void check_grips(const Config& c, double r_max) {
  const SampleParams& s = c.sample;
  const bool disc = s.shape == SampleParams::Shape::disc;
  // Disk centres lie at least r_max inside the edge: a box (rectangle) or its bounding box
  // (disc; the band is then also tested against the circle's extent in y).
  const double x0 = r_max, y0 = r_max;
  const double x1 = (disc ? s.diameter : s.width) - r_max;
  const double y1 = (disc ? s.diameter : s.height) - r_max;
  for (std::size_t k = 0; k < c.grips.size(); ++k) {
    const GripParams& g = c.grips[k];
    const bool overlaps = g.y_max >= y0 && g.y_min <= y1 && g.x_max >= x0 && g.x_min <= x1;
    if (overlaps) continue;
    throw Error(fmt::format(
        "{}: grip[{}] '{}': the band x in [{}, {}], y in [{}, {}] holds no disk centre: the "
        "centres lie in x in [{}, {}], y in [{}, {}] (the sample {} less r_max = {} m)",
        c.source, k, g.name, g.x_min, g.x_max, g.y_min, g.y_max, x0, x1, y0, y1, describe_sample(s),
        r_max));
  }
}

void check_test(const Config& c) {
  if (c.test.kind != TestParams::Kind::tension) return;
  const double height =
      c.sample.shape == SampleParams::Shape::disc ? c.sample.diameter : c.sample.height;
  const double band = c.test.grip_thickness * 2.0 * c.packing.radius;
  if (2.0 * band < height) return;
  throw Error(fmt::format(
      "{}: test.grip_thickness: two grip bands of {} mean particle diameters ({} m each) leave "
      "no free length in a sample {} m high; expected grip_thickness < {}",
      c.source, c.test.grip_thickness, band, height, height / (4.0 * c.packing.radius)));
}

std::size_t check_fractures(const Config& c) {
  const Domain sample = sample_domain(c.sample);
  const ImageFractureBuilder images = [](const DfnSpec& spec, const Domain& d) {
    return extract_image_entry(spec.image, d).result.dfn;
  };
  std::size_t total = 0;
  for (std::size_t k = 0; k < c.dfn.size(); ++k) {
    const DfnSpec& spec = c.dfn[k];
    const FractureSet set = clip_to_domain(build_fractures(spec, sample, 0, images), sample);
    if (set.fractures.empty())
      throw Error(fmt::format(
          "{}{}: {}: no fracture of it lies in the sample ({}); it would "
          "remove no link",
          spec.source.empty() ? c.source : spec.source,
          spec.line != 0 ? fmt::format(":{}", spec.line) : "",
          spec.key.empty() ? fmt::format("dfn[{}]", k) : spec.key, describe_sample(c.sample)));
    total += set.fractures.size();
  }
  return total;
}

void check_threads(const Config& c) {
  if (c.solver.threads <= max_threads()) return;
  throw Error(
      fmt::format("{}: solver.threads: expected an integer in [0, {}] (at most 4 x this "
                  "machine's cores), got {}",
                  c.source, max_threads(), c.solver.threads));
}

// The work a run may take: its disks (estimated) x solver.steps, the steps it runs to (a
// test may stop sooner), at most kMaxParticleSteps.
void check_run_length(const Config& c, const ModelEstimate& model) {
  const double steps = static_cast<double>(c.solver.steps);
  if (!(model.particles * steps > kMaxParticleSteps)) return;
  throw Error(fmt::format(
      "{}: solver.steps: {} steps of a model of {} particles are {:.3g} particle-steps, more "
      "than a run may take ({:.0e}: about a year on a large machine); expected at most {} "
      "steps for this model (or fewer particles: a larger packing.radius or a smaller sample)",
      c.source, c.solver.steps, format_count(model.particles), model.particles * steps,
      kMaxParticleSteps, format_count(std::floor(kMaxParticleSteps / model.particles))));
}

}  // namespace

RunCheck check_run(const Config& config, bool fractures) {
  set_config_memory_limit(config.solver.memory_limit.value_or(0.0));
  check_threads(config);
  RunCheck r;
  r.model = estimate_model(config);
  require_model_fits(r.model, config, config.source);
  check_run_length(config, r.model);
  const double r_max = largest_radius(config.packing);
  check_walls(config, r_max);
  check_grips(config, r_max);
  check_test(config);
  if (fractures) r.fractures = check_fractures(config);
  return r;
}

RunCheck validate_config_file(const std::string& path) {
  return check_run(load_config_file(path), true);
}

}  // namespace demdfn
