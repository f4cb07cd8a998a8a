// The settings of image -> DFN extraction as plain values, for a [[dfn]] kind = "image" entry
// of a run configuration and for `demdfn dfn from-image`. Each setting is named as the command
// line option (TOML writes `background_median` where the command line writes
// `--background-median`); an unset value keeps the pipeline's default (docs/imaging.md).
//
// This header is deliberately free of the image pipeline: dfn/ holds what an entry says, and
// imaging/image_settings.hpp turns it into ImagePipelineOptions (checking every value), while
// imaging/image_dfn_source.hpp runs the pipeline (OpenCV) for a sample. The run job and the
// config parser call those; dfn/ never includes imaging/ (ARCHITECTURE.md, "Image sources").
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/vec2.hpp"

namespace demdfn {

struct ImageSettings {
  // A preset named by the kind of image (imaging/pipeline_presets.hpp), its sizes scaled with
  // the image; the other settings override it.
  std::optional<std::string> preset;  // outcrop-photo, drone-orthomosaic, thin-section, binary-map
  // 1 grey conversion
  std::optional<std::string> grey;  // luminance, mean, red, green, blue, min-channel, max-channel
  std::optional<bool> stretch;
  // 2 smoothing and background correction
  std::optional<double> smooth;                   // Gaussian sigma, px
  std::optional<std::int64_t> background_median;  // odd kernel, px; 0 = off
  // 3 binarisation
  std::optional<std::string> threshold;  // "otsu", "adaptive" or a grey level 0..255 (as text)
  std::optional<std::string> fractures;  // "dark" | "bright"
  std::optional<std::int64_t> adaptive_block;
  std::optional<double> adaptive_offset;
  std::optional<double> ridge;  // line filter scale, px (0 = off)
  // 4 cleaning (px)
  std::optional<std::int64_t> close, fill_holes, max_width, min_component;
  // 5 thinning
  std::optional<std::string> thinning;  // "zhang-suen" | "guo-hall"
  // 7 graph cleanup (px)
  std::optional<double> spur, junction_merge, bridge;
  // 8 traces
  std::optional<bool> join;
  std::optional<double> join_angle;  // degrees
  std::optional<double> tolerance;   // Douglas-Peucker, px
  // 10 minimum trace length, px
  std::optional<double> min_length;
  // 9 region (px, y down) and 11 scale and placement
  std::optional<std::array<double, 4>> crop;  // x0, y0, x1, y1
  std::optional<std::array<double, 3>> disc;  // cx, cy, r
  std::optional<double> pixel_size;           // m per pixel
  std::optional<double> width;                // physical width of the whole image, m
  std::optional<Vec2> offset;                 // m, added after placement

  bool operator==(const ImageSettings&) const = default;
};

// A [[dfn]] kind = "image" entry: the image, how it is processed, and how it is placed.
struct DfnImageSource {
  std::string path;  // resolved against the config file's folder
  ImageSettings settings;
  // Scale the image region to fill the sample's bounding box (kept centred, aspect kept); a
  // disc sample without crop or disc gets the largest disc centred in the image. False when
  // pixel_size or width is given.
  bool fit = true;
  bool pictures = true;  // write the pipeline's stage pictures into the run folder

  bool operator==(const DfnImageSource&) const = default;
};

}  // namespace demdfn
