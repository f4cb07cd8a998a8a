// `demdfn dfn from-image`: extracts a fracture network from a photograph, thin-section map or
// binary fracture image (library: src/imaging/, documentation: docs/imaging.md).
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "imaging/image_outputs.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/image_settings.hpp"
#include "imaging/pipeline_presets.hpp"
#include "option_rules.hpp"

namespace demdfn::cli {

namespace {

// Command-line values: only the options given are set, over the preset (or the library's
// defaults), as a [[dfn]] kind = "image" entry's keys are.
struct FromImageArgs {
  std::string image;
  std::string out;
  std::optional<std::string> preset, threshold, fractures, grey, thinning;
  std::optional<double> pixel_size, width, smooth, adaptive_offset, ridge, spur, tolerance,
      min_length, bridge, junction_merge, join_angle;
  std::optional<std::int64_t> background_median, adaptive_block, min_component, close, fill_holes,
      max_width;
  bool stretch = false, no_join = false;
  std::vector<double> crop, disc, offset;
};

// The command line's values as the settings a [[dfn]] kind = "image" entry would give: one
// translation (imaging/image_settings.hpp) for both, so they accept the same values.
ImageSettings to_settings(const FromImageArgs& a) {
  if (!a.crop.empty() && !a.disc.empty()) throw Error("give either --crop or --disc, not both");
  ImageSettings s;
  s.preset = a.preset;
  s.grey = a.grey;
  if (a.stretch) s.stretch = true;
  s.fractures = a.fractures;
  s.smooth = a.smooth;
  s.background_median = a.background_median;
  s.threshold = a.threshold;
  s.adaptive_block = a.adaptive_block;
  s.adaptive_offset = a.adaptive_offset;
  s.ridge = a.ridge;
  s.close = a.close;
  s.fill_holes = a.fill_holes;
  s.max_width = a.max_width;
  s.min_component = a.min_component;
  s.thinning = a.thinning;
  s.spur = a.spur;
  s.junction_merge = a.junction_merge;
  s.bridge = a.bridge;
  if (a.no_join) s.join = false;
  s.join_angle = a.join_angle;
  s.tolerance = a.tolerance;
  s.min_length = a.min_length;
  if (!a.crop.empty()) s.crop = std::array<double, 4>{a.crop[0], a.crop[1], a.crop[2], a.crop[3]};
  if (!a.disc.empty()) s.disc = std::array<double, 3>{a.disc[0], a.disc[1], a.disc[2]};
  s.pixel_size = a.pixel_size;
  s.width = a.width;
  if (!a.offset.empty()) s.offset = Vec2{a.offset[0], a.offset[1]};
  return s;
}

ImagePipelineOptions to_options(const ImageSettings& s, int width, int height) {
  try {
    return image_pipeline_options(s, width, height);
  } catch (const ImageSettingError& e) {
    // Named as the option was typed: background_median -> --background-median.
    std::string flag = e.key();
    std::replace(flag.begin(), flag.end(), '_', '-');
    if (flag == "join") flag = "no-join";
    throw Error(fmt::format("--{}: {}", flag, e.rule()));
  }
}

void run_from_image(const FromImageArgs& a) {
  const ImageSettings settings = to_settings(a);
  (void)to_options(settings, 0, 0);  // bad options before reading a large image
  const Raster image = read_image(a.image);
  const ImagePipelineOptions options = to_options(settings, image.width, image.height);
  const ImageDfnResult result = extract_fractures(image, options);
  const std::vector<std::string> files = write_image_dfn_outputs(image, result, options, a.out);
  const ImageReport& r = result.report;
  std::string degrees;
  for (const auto& [d, n] : r.nodes_by_degree) degrees += fmt::format(" {}:{}", d, n);
  if (a.preset) fmt::print("preset {} for {} x {} px\n", *a.preset, image.width, image.height);
  fmt::print("{}: {} x {} px, fracture pixels {:.2f} % (after cleaning {:.2f} %)\n", a.image,
             r.width, r.height, 100.0 * r.foreground_fraction, 100.0 * r.cleaned_fraction);
  fmt::print("skeleton {:.0f} px in {} branches ({} after pruning); nodes by degree:{}\n",
             r.skeleton_length_px, r.branches_before_pruning, r.branches_after_pruning,
             degrees.empty() ? " none" : degrees);
  fmt::print("{} traces, total length {:.1f} px = {:.6g} {}\n", r.traces, r.total_length_px,
             r.total_length, r.unit);
  if (!options.scale.physical())
    fmt::print("note: no --pixel-size or --width given; the DFN is in pixel units\n");
  fmt::print("wrote {} files to {}\n", files.size(), a.out);
}

}  // namespace

void add_dfn_from_image_command(CLI::App& dfn) {
  auto args = std::make_shared<FromImageArgs>();
  CLI::App* c = dfn.add_subcommand(
      "from-image",
      "extract a fracture network from an image (PNG, TIFF, JPEG): threshold, clean, thin, trace, "
      "simplify, scale; writes the DFN (csv, txt, geojson, json, vtp), report.json and a picture "
      "of each stage");
  c->add_option("image", args->image, "input image (PNG, TIFF or JPEG; grey or colour)")
      ->required();
  c->add_option("--out", args->out, "output folder (created if needed)")->required();
  c->add_option("--preset", args->preset,
                "settings for a kind of image, sizes scaled to the image: outcrop-photo, "
                "drone-orthomosaic, thin-section, binary-map (other options override it)");
  c->add_option("--pixel-size", args->pixel_size, "pixel size in m");
  c->add_option("--width", args->width, "physical width of the whole image in m");
  // The defaults the help states are the pipeline's own (no preset): ImagePipelineOptions{}.
  const ImagePipelineOptions d{};
  auto off = [](double v) { return v == 0.0 ? fmt::format("{} = off", v) : fmt::format("{}", v); };
  c->add_option("--threshold", args->threshold,
                fmt::format("otsu, adaptive or a grey level 0..255 (default {})",
                            to_string(d.binarise.method)));
  c->add_option(
      "--fractures", args->fractures,
      fmt::format("fractures are dark or bright (default {})", to_string(d.binarise.fractures)));
  c->add_option("--grey", args->grey,
                fmt::format("grey conversion: luminance, mean, red, green, blue, min-channel, "
                            "max-channel (default {})",
                            to_string(d.grey.mode)));
  c->add_flag("--stretch", args->stretch, "stretch the grey range to 0..255 before thresholding");
  c->add_option("--smooth", args->smooth,
                fmt::format("Gaussian smoothing sigma in px (default {})", off(d.binarise.smooth)));
  c->add_option("--background-median", args->background_median,
                fmt::format("background correction: median kernel in px (odd, 3 to 4095, wider "
                            "than the fractures; default {})",
                            off(d.binarise.background_median)));
  c->add_option("--adaptive-block", args->adaptive_block,
                fmt::format("adaptive threshold: block size in px (odd, 3 to 4095; default {})",
                            d.binarise.adaptive_block));
  c->add_option("--adaptive-offset", args->adaptive_offset,
                fmt::format("adaptive threshold: grey levels darker (brighter) than the local "
                            "mean (default {})",
                            d.binarise.adaptive_offset));
  c->add_option("--ridge", args->ridge,
                fmt::format("line filter for thin cracks: scale in px, about the cracks' half "
                            "width (default {})",
                            off(d.binarise.ridge)));
  c->add_option(
      "--min-component", args->min_component,
      fmt::format("remove fracture blobs below this many px (default {})", d.clean.min_component));
  c->add_option("--close", args->close,
                fmt::format("close gaps: morphological closing kernel in px (default {})",
                            off(d.clean.close)));
  c->add_option("--fill-holes", args->fill_holes,
                fmt::format("fill rock islands below this many px (default {}; 0 = off)",
                            d.clean.fill_holes));
  c->add_option("--max-width", args->max_width,
                fmt::format("remove parts wider than this many px: dark grains, water, shadows "
                            "(default {})",
                            off(d.clean.max_width)));
  c->add_option("--thinning", args->thinning,
                fmt::format("zhang-suen or guo-hall (default {})", to_string(d.thinning)));
  c->add_option(
      "--spur", args->spur,
      fmt::format("prune side branches shorter than this many px (default {})", d.graph.spur));
  c->add_option("--junction-merge", args->junction_merge,
                fmt::format("merge junctions closer than this many px (default {}: {} x local "
                            "width)",
                            d.graph.junction_merge, d.graph.junction_merge_factor));
  c->add_option("--bridge", args->bridge,
                fmt::format("bridge aligned gaps between trace ends up to this many px "
                            "(default {})",
                            off(d.graph.bridge_gap)));
  c->add_flag("--no-join", args->no_join, "keep every branch between junctions as its own trace");
  c->add_option("--join-angle", args->join_angle,
                fmt::format("join branches through a junction when they deviate from straight "
                            "by at most this many degrees (default {})",
                            d.traces.join_angle_deg));
  c->add_option("--tolerance", args->tolerance,
                fmt::format("Douglas-Peucker tolerance in px (default {})", d.traces.tolerance));
  c->add_option("--min-length", args->min_length,
                fmt::format("drop traces shorter than this many px (default {})", d.min_length));
  c->add_option("--crop", args->crop, "keep the rectangle x0 y0 x1 y1 (px, y down)")
      ->expected(4)
      ->check(finite("px"));
  c->add_option("--disc", args->disc, "keep the disc cx cy r (px, y down), e.g. a Brazilian disc")
      ->expected(3)
      ->check(finite("px"));
  c->add_option("--offset", args->offset, "add dx dy (m) to the placed result")
      ->expected(2)
      ->check(finite("m"));
  add_memory_limit_option(c);
  c->callback([args] { run_from_image(*args); });
}

}  // namespace demdfn::cli
