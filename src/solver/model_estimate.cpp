#include "solver/model_estimate.hpp"

#include <fmt/format.h>

#include <limits>

#include "core/resources.hpp"
#include "particles/packing_estimate.hpp"

namespace demdfn {

namespace {

// Bytes at a run's peak per disk and per link (a bond, or a contact of an unbonded pair):
// the model's arrays, the contact lists with their history, the checkpoint's copy of the
// state and the text of the largest output file (particles in VTK XML), measured on built
// models with some headroom.
constexpr double kBytesPerParticle = 900.0;
constexpr double kBytesPerLink = 450.0;

// "0.02 x 0.02 m (sample.width x sample.height)", "0.1 m disc (sample.diameter)"
std::string describe_sample(const SampleParams& s) {
  if (s.shape == SampleParams::Shape::disc)
    return fmt::format("{} m disc (sample.diameter)", s.diameter);
  return fmt::format("{} x {} m (sample.width x sample.height)", s.width, s.height);
}

}  // namespace

std::string ModelEstimate::describe() const {
  return fmt::format("about {} particles, {} bonds, {}", format_count(particles),
                     format_count(bonds), format_bytes(bytes));
}

ModelEstimate estimate_model(const ModelParams& params) {
  const PackingEstimate p = estimate_packing(params.sample, params.packing);
  ModelEstimate e;
  e.particles = p.particles;
  const double links = p.particles * p.links_per_particle;
  e.bonds = params.material.bond.enabled ? links : 0.0;
  e.bytes = p.particles * kBytesPerParticle + links * kBytesPerLink;
  return e;
}

void require_model_fits(const ModelEstimate& e, const ModelParams& params,
                        const std::string& source) {
  const std::string what = fmt::format(
      "{}the model of a {} sample with disks of packing.radius = {} m",
      source.empty() ? "" : source + ": ", describe_sample(params.sample), params.packing.radius);
  const std::string advice = "use larger particles (packing.radius) or a smaller sample";
  constexpr double max_index = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  if (!(e.particles <= max_index))
    throw ResourceError(
        fmt::format("{} would hold {} particles, more than a model can index "
                    "({}) and about {}, beyond the memory limit of {} ({}); {}",
                    what, format_count(e.particles), format_count(max_index), format_bytes(e.bytes),
                    format_bytes(memory_limit()), memory_limit_origin(), advice),
        e.bytes, memory_limit());
  require_memory(
      what, e.bytes,
      fmt::format("{} particles, {} bonds", format_count(e.particles), format_count(e.bonds)),
      advice);
}

}  // namespace demdfn
