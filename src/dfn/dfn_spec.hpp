// Typed description of one [[dfn]] entry of a run configuration (and of the spec files of
// `demdfn dfn generate`), and the function that builds its fractures. No TOML here: entries
// are read by the configuration's descriptors (config/dfn_sections.cpp), which state every
// key, its domain and the rules between keys.
//
// [[dfn]] kinds and keys (lengths in model units, angles in degrees; docs/dfn.md):
//   common:  kind, set, aperture, name
//   single:  length, dip = 0, centre = [x, y] (default: domain middle), clip = false
//   double:  arrangement = "distant" | "collinear" | "stacked", length, dip, centre, clip,
//            gap (collinear), spacing and offset (stacked),
//            normal_separation and along_separation (distant)
//   baecher: exactly one of count | intensity | p20 | p21; seed = 1; length (a number for a
//            constant, or a table {distribution, value, min, max, mean, sd, exponent});
//            orientation table {distribution = "constant" | "uniform" | "von_mises", dip,
//            min, max, mean, kappa} or [[dfn.sets]] {weight, id, orientation, length};
//            truncate = true, margin = 0, max_fractures
//   file:    path (relative to the spec file), format, scale, offset = [x, y],
//            fit = [W, H], flip_y = "auto" | "yes" | "no" (or true / false; auto mirrors
//            files whose y points down, FracPaQ), skip_invalid, clip = false
//   list:    segments = [[x1, y1, x2, y2], ...], clip = false
//   image:   path (relative to the spec file), the image pipeline's settings named as the
//            options of `demdfn dfn from-image` (dfn_image_source.hpp), fit = true |
//            pixel_size | width, crop | disc, offset, pictures = true, clip = false. Built
//            only with an ImageFractureBuilder (imaging/image_dfn_source.hpp): dfn/ does not
//            run the image pipeline.
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dfn/baecher.hpp"
#include "dfn/dfn_image_source.hpp"
#include "dfn/fracture.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/placements.hpp"
#include "dfn/transform.hpp"

namespace demdfn {

struct DfnFileSource {
  std::string path;  // absolute (a relative path is resolved against the spec file's folder)
  std::optional<FractureFormat> format;
  CoordinateTransform transform;  // flip_y there is resolved from `flip` when the file is read
  FlipY flip = FlipY::automatic;  // auto: mirror files whose y points down (FracPaQ)
  bool skip_invalid = false;

  bool operator==(const DfnFileSource&) const = default;
};

struct DfnSpec {
  enum class Kind { single, double_cracks, baecher, file, list, image };
  Kind kind = Kind::single;
  // Where the entry was written (for messages; not part of what it describes): the file, the
  // position of its table and its key ("dfn[0]").
  std::string source;
  std::size_t line = 0;
  std::size_t column = 0;
  std::string key;
  std::int32_t set = 0;            // set id of deterministic / file fractures without one
  std::optional<double> aperture;  // given to every fracture of the entry
  std::string name;                // given to every fracture of the entry
  bool clip = false;               // truncate at the domain (baecher: see baecher.truncate)

  SingleCrackParams single;
  DoubleCrackParams double_cracks;
  BaecherParams baecher;
  DfnFileSource file;
  DfnImageSource image;
  std::vector<std::array<double, 4>> segments;

  // Equal entries describe the same fractures, wherever they were written.
  bool operator==(const DfnSpec& o) const;
};
const char* to_string(DfnSpec::Kind kind);

// Makes the traces of a kind = "image" entry for a sample occupying `domain`, in model units
// (imaging/image_dfn_source.hpp has the one the run job uses). Ids, set, aperture, name and
// clipping are applied by build_fractures afterwards.
using ImageFractureBuilder = std::function<FractureSet(const DfnSpec& spec, const Domain& domain)>;

// Builds the fractures of one entry in `domain` (the result's domain, unless a file or an
// image brings its own and clip is false). Ids start at first_id. A kind = "image" entry
// needs `images`; without it building one is an error.
FractureSet build_fractures(const DfnSpec& spec, const Domain& domain, std::int64_t first_id = 0,
                            const ImageFractureBuilder& images = {});
// Builds all entries one after the other, ids consecutive across entries.
FractureSet build_fractures(const std::vector<DfnSpec>& specs, const Domain& domain,
                            const ImageFractureBuilder& images = {});

}  // namespace demdfn
