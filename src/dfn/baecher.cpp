// Baecher fracture generator (Poisson centres, random lengths and orientation sets).
#include "dfn/baecher.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/resources.hpp"
#include "dfn/clip.hpp"

namespace demdfn {

namespace {

// Bytes a kept fracture of one segment takes: the Fracture, its two points on the heap and
// the set's vector growing by doubling.
constexpr double kBytesPerFracture = 256.0;

// The fractures a draw is known to need before it starts (kept for count and p20, drawn for
// a Poisson count; 0 for p21, whose count depends on the lengths drawn): beyond
// max_fractures it could never finish, and such counts do not even convert to an integer.
void require_draw_fits(const BaecherParams& p, double area, double region_area,
                       const Domain& domain) {
  double planned = 0.0;
  std::string what;
  if (p.stop == BaecherParams::Stop::count) {
    planned = static_cast<double>(p.count);
    what = "count";
  } else if (p.stop == BaecherParams::Stop::poisson) {
    planned = p.intensity * region_area;
    what = fmt::format("intensity = {} per unit area", p.intensity);
  } else if (p.stop == BaecherParams::Stop::p20) {
    planned = p.target * area;
    what = fmt::format("p20 = {} per unit area", p.target);
  }
  if (planned > static_cast<double>(p.max_fractures))
    throw Error(fmt::format(
        "fracture generator: baecher: {} asks for about {} fractures in the domain ({}), more "
        "than max_fractures = {}; lower it or use a smaller domain (or raise max_fractures)",
        what, format_count(planned), domain.describe(),
        format_count(static_cast<double>(p.max_fractures))));
  require_memory("fracture generator: baecher: the network", planned * kBytesPerFracture,
                 fmt::format("about {} fractures", format_count(planned)),
                 "lower the count, intensity or target, or use a smaller domain");
}

}  // namespace

const char* to_string(BaecherParams::Stop stop) {
  switch (stop) {
    case BaecherParams::Stop::count:
      return "count";
    case BaecherParams::Stop::poisson:
      return "poisson";
    case BaecherParams::Stop::p20:
      return "p20";
    case BaecherParams::Stop::p21:
      return "p21";
  }
  return "unknown";
}

void BaecherParams::validate(const std::string& context) const {
  const std::string ctx = context + ": baecher";
  switch (stop) {
    case Stop::count:
      if (count == 0) throw Error(ctx + ": count must be at least 1");
      if (count > max_fractures)
        throw Error(fmt::format("{}: count {} exceeds the limit of {} fractures", ctx, count,
                                max_fractures));
      break;
    case Stop::poisson:
      if (!(intensity > 0.0) || !std::isfinite(intensity))
        throw Error(fmt::format("{}: intensity = {} must be > 0 (fracture centres per unit area)",
                                ctx, intensity));
      break;
    case Stop::p20:
    case Stop::p21:
      if (!(target > 0.0) || !std::isfinite(target))
        throw Error(fmt::format("{}: {} target = {} must be > 0", ctx, to_string(stop), target));
      break;
  }
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw Error(fmt::format("{}: margin = {} must be >= 0", ctx, margin));
  length.validate(ctx);
  double total = 0.0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto& s = sets[k];
    const std::string sctx = fmt::format("{} set {}", ctx, k);
    if (!(s.weight >= 0.0) || !std::isfinite(s.weight))
      throw Error(fmt::format("{}: weight = {} must be >= 0", sctx, s.weight));
    total += s.weight;
    s.orientation.validate(sctx);
    if (s.length) s.length->validate(sctx);
  }
  if (!sets.empty() && !(total > 0.0))
    throw Error(ctx + ": the set weights sum to zero; give at least one positive weight");
}

FractureSet generate_baecher(const BaecherParams& params, const Domain& domain,
                             BaecherReport* report) {
  params.validate("fracture generator");
  if (domain.shape == Domain::Shape::polygon)
    throw Error(
        "fracture generator: baecher: networks are generated in a rectangle or a circle, not "
        "in a polygon area");
  const Domain region = params.margin > 0.0 ? domain.grown(params.margin) : domain;
  std::vector<OrientationSet> sets = params.sets;
  if (sets.empty()) sets.push_back(OrientationSet{});
  std::vector<double> cumulative;
  double total_weight = 0.0;
  for (const auto& s : sets) cumulative.push_back(total_weight += s.weight);

  Rng rng(params.seed);
  const double area = domain.area();
  require_draw_fits(params, area, region.area(), domain);
  std::uint64_t to_draw = ~std::uint64_t{0};
  if (params.stop == BaecherParams::Stop::poisson)
    to_draw = rng.poisson(params.intensity * region.area());
  std::uint64_t p20_goal = 0;
  if (params.stop == BaecherParams::Stop::p20)
    p20_goal = static_cast<std::uint64_t>(std::ceil(params.target * area - 1e-9));

  FractureSet out;
  out.domain = domain;
  BaecherReport rep;
  double length_inside_total = 0.0;
  std::int64_t next_extra_id = 0;  // unused: a segment clipped by a convex domain keeps one piece
  auto done = [&]() {
    switch (params.stop) {
      case BaecherParams::Stop::count:
        return rep.kept >= params.count;
      case BaecherParams::Stop::poisson:
        return rep.drawn >= to_draw;
      case BaecherParams::Stop::p20:
        return rep.kept >= p20_goal;
      case BaecherParams::Stop::p21:
        return length_inside_total / area >= params.target;
    }
    return true;
  };
  while (!done()) {
    if (rep.drawn >= params.max_fractures)
      throw Error(
          fmt::format("fracture generator: baecher: {} fractures drawn without reaching "
                      "the {} target; check the target and the domain ({})",
                      rep.drawn, to_string(params.stop), domain.describe()));
    if (rep.drawn >= 100000 && rep.kept * 10000 < rep.drawn)
      throw Error(
          fmt::format("fracture generator: baecher: only {} of {} fractures drawn reach "
                      "into the domain ({}); check the margin and the domain size",
                      rep.kept, rep.drawn, domain.describe()));
    ++rep.drawn;
    Vec2 c;
    if (region.shape == Domain::Shape::rectangle) {
      c.x = rng.uniform(region.x0, region.x1);
      c.y = rng.uniform(region.y0, region.y1);
    } else {
      const double rr = region.radius * std::sqrt(rng.uniform());
      const double phi = 2.0 * std::numbers::pi * rng.uniform();
      c = region.centre + Vec2{rr * std::cos(phi), rr * std::sin(phi)};
    }
    std::size_t si = 0;
    if (sets.size() > 1) {
      const double u = rng.uniform() * total_weight;
      while (si + 1 < sets.size() && u >= cumulative[si]) ++si;
    }
    const OrientationSet& set = sets[si];
    const double len = (set.length ? *set.length : params.length).sample(rng);
    const double dip = set.orientation.sample_deg(rng);
    Fracture f = make_segment_fracture(c, len, dip, static_cast<std::int64_t>(rep.kept),
                                       set.id.value_or(static_cast<std::int32_t>(si)));
    const double inside = length_inside(f, domain);
    if (!(inside > 0.0)) {
      ++rep.missed_domain;
      continue;
    }
    if (params.truncate) {
      auto pieces = clip_fracture(f, domain, next_extra_id);
      if (pieces.empty()) {
        ++rep.missed_domain;
        continue;
      }
      f = std::move(pieces.front());
    }
    length_inside_total += inside;
    out.fractures.push_back(std::move(f));
    ++rep.kept;
    if (rep.kept % (1u << 20) == 0)  // a p21 target: its count shows as it grows
      require_memory(
          "fracture generator: baecher: the network",
          static_cast<double>(rep.kept) * kBytesPerFracture,
          fmt::format("{} fractures so far", format_count(static_cast<double>(rep.kept))),
          "lower the target or use a smaller domain");
  }
  rep.p20 = static_cast<double>(rep.kept) / area;
  rep.p21 = length_inside_total / area;
  if (report) *report = rep;
  return out;
}

}  // namespace demdfn
