// [[dfn]] entries: building the fractures of an entry.
#include "dfn/dfn_spec.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dfn/clip.hpp"

namespace demdfn {

const char* to_string(DfnSpec::Kind kind) {
  switch (kind) {
    case DfnSpec::Kind::single:
      return "single";
    case DfnSpec::Kind::double_cracks:
      return "double";
    case DfnSpec::Kind::baecher:
      return "baecher";
    case DfnSpec::Kind::file:
      return "file";
    case DfnSpec::Kind::list:
      return "list";
    case DfnSpec::Kind::image:
      return "image";
  }
  return "unknown";
}

bool DfnSpec::operator==(const DfnSpec& o) const {
  return kind == o.kind && set == o.set && aperture == o.aperture && name == o.name &&
         clip == o.clip && single == o.single && double_cracks == o.double_cracks &&
         baecher == o.baecher && file == o.file && image == o.image && segments == o.segments;
}

FractureSet build_fractures(const DfnSpec& spec, const Domain& domain, std::int64_t first_id,
                            const ImageFractureBuilder& images) {
  // The configuration's error format (config/config_error.hpp): SOURCE:LINE:COLUMN: KEY: RULE.
  std::string where = spec.source;
  if (spec.line != 0) where += fmt::format(":{}:{}", spec.line, spec.column);
  where += fmt::format(": {} (kind = \"{}\")", spec.key.empty() ? "dfn" : spec.key,
                       to_string(spec.kind));
  FractureSet set;
  try {
    switch (spec.kind) {
      case DfnSpec::Kind::single:
        set = single_crack(spec.single, domain, first_id, spec.set);
        break;
      case DfnSpec::Kind::double_cracks:
        set = double_cracks(spec.double_cracks, domain, first_id, spec.set);
        break;
      case DfnSpec::Kind::list:
        set = explicit_segments(spec.segments, first_id, spec.set);
        set.domain = domain;
        break;
      case DfnSpec::Kind::baecher: {
        set = generate_baecher(spec.baecher, domain);
        for (auto& f : set.fractures) f.id += first_id;
        break;
      }
      case DfnSpec::Kind::file: {
        ImportOptions opt;
        opt.skip_invalid = spec.file.skip_invalid;
        set = read_fractures(spec.file.path, spec.file.format, opt);
        CoordinateTransform t = spec.file.transform;
        t.flip_y = flips(spec.file.flip, set);
        set = transform_fractures(set, t);
        std::int64_t k = first_id;
        for (auto& f : set.fractures) f.id = k++;
        if (!set.domain) set.domain = domain;
        break;
      }
      case DfnSpec::Kind::image: {
        if (!images)
          throw Error(
              "image entries are built by the image pipeline: use them in a run "
              "configuration, or extract the traces with `demdfn dfn from-image`");
        set = images(spec, domain);
        std::int64_t k = first_id;
        for (auto& f : set.fractures) {
          f.id = k++;
          f.set = spec.set;
        }
        if (!set.domain) set.domain = domain;
        break;
      }
    }
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", where, e.what()));
  }
  for (auto& f : set.fractures) {
    if (spec.aperture) f.aperture = spec.aperture;
    if (!spec.name.empty()) f.name = spec.name;
  }
  if (spec.clip && spec.kind != DfnSpec::Kind::baecher) {
    set = clip_to_domain(set, domain);
    if (set.fractures.empty())
      throw Error(fmt::format("{}: no fracture reaches into the domain ({}) after clipping", where,
                              domain.describe()));
  }
  return set;
}

FractureSet build_fractures(const std::vector<DfnSpec>& specs, const Domain& domain,
                            const ImageFractureBuilder& images) {
  FractureSet all;
  all.domain = domain;
  std::int64_t next = 0;
  for (const auto& s : specs) {
    FractureSet part = build_fractures(s, domain, next, images);
    for (const auto& f : part.fractures) next = std::max(next, f.id + 1);
    all.fractures.insert(all.fractures.end(), part.fractures.begin(), part.fractures.end());
  }
  return all;
}

}  // namespace demdfn
