#include "study/case_inputs.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.hpp"
#include "dfn/area_rings.hpp"
#include "dfn/clip.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/transform.hpp"
#include "imaging/image_outputs.hpp"
#include "imaging/image_pipeline.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/pipeline_presets.hpp"
#include "imaging/stage_pictures.hpp"
#include "imaging/synthetic_image.hpp"
#include "plot/panels.hpp"
#include "plot/scene.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

constexpr const char* kInput = "input";

nlohmann::json dfn_facts(const FractureSet& dfn) {
  std::vector<double> lengths;
  for (const Fracture& f : dfn.fractures) lengths.push_back(f.length());
  std::sort(lengths.begin(), lengths.end());
  const double median = lengths.empty() ? 0.0 : lengths[lengths.size() / 2];
  return {{"fractures", dfn.size()},
          {"total_length_m", dfn.total_length()},
          {"median_length_m", median},
          {"longest_m", lengths.empty() ? 0.0 : lengths.back()}};
}

// Scales a trace map onto [0, W] x [0, H] (its extent, or the crop, onto the width), mirrored
// when --flip-y says so (by default when its y points down).
FractureSet fit_trace_map(FractureSet map, const CaseSource& source, double width, double height) {
  if (source.crop) {
    const auto& c = *source.crop;
    if (!(c[2] > c[0] && c[3] > c[1]))
      throw Error(fmt::format("--crop {} {} {} {}: expected x0 y0 x1 y1 with x1 > x0 and y1 > y0",
                              c[0], c[1], c[2], c[3]));
    map = clip_to_domain(map, Domain::rectangle(c[0], c[1], c[2], c[3]));
    map.domain = Domain::rectangle(c[0], c[1], c[2], c[3]);
  } else {
    const Box b = map.bounds();
    map.domain = Domain::rectangle(b.x0, b.y0, b.x1, b.y1);
  }
  if (map.fractures.empty())
    throw Error(fmt::format("'{}': no traces inside the crop", source.traces));
  CoordinateTransform t;
  t.flip_y = flips(source.flip_y, map);
  t.fit = std::array<double, 2>{width, height};
  return transform_fractures(map, t);
}

// How the map was turned, for the report's description.
std::string orientation_note(const FractureSet& map, const CaseSource& source) {
  const bool mirrored = flips(source.flip_y, map);
  const std::string given = map.y_axis == YAxis::down ? "its y axis points down (image coordinates)"
                                                      : "its y axis points up";
  return fmt::format("{}; --flip-y {}: {}", given, to_string(source.flip_y),
                     mirrored ? "mirrored" : "kept as drawn");
}

plot::Polyline outline(const std::vector<Vec2>& ring, const char* name) {
  plot::Polyline p;
  for (Vec2 q : ring) {
    p.x.push_back(q.x);
    p.y.push_back(q.y);
  }
  p.closed = true;
  p.color = plot::colors::reference;
  p.width = 2.0;
  p.dashed = true;
  p.name = name;
  return p;
}

void add_traces(plot::SceneImage& s, const FractureSet& set) {
  for (const Fracture& f : set.fractures) {
    plot::Polyline p;
    for (Vec2 q : f.points) {
      p.x.push_back(q.x);
      p.y.push_back(q.y);
    }
    p.color = plot::colors::black;
    p.width = 1.5;
    s.overlays.polylines.push_back(std::move(p));
  }
}

// The trace map as the file gives it (its orientation: y down for image-like maps) beside the
// DFN placed on the sample (y up), in one picture for the report.
void map_pictures(const FractureSet& map, const CaseSource& source, const Domain& sample,
                  const fs::path& study_dir, CaseInput& input) {
  const fs::path dir = study_dir / kInput;
  fs::create_directories(dir);
  plot::SceneImage given;
  given.title = fmt::format("{} as given (y {})", fs::path(source.traces).filename().string(),
                            map.y_axis == YAxis::down ? "down" : "up");
  given.x_axis.label = "x (file units)";
  given.y_axis.label = "y (file units)";
  given.y_axis.reversed = map.y_axis == YAxis::down;
  add_traces(given, map);
  if (source.crop) {
    const auto& c = *source.crop;
    given.overlays.polylines.push_back(
        outline({{c[0], c[1]}, {c[2], c[1]}, {c[2], c[3]}, {c[0], c[3]}}, "crop"));
  }
  const bool mirrored = flips(source.flip_y, map);
  plot::SceneImage model;
  model.title = fmt::format("on the sample (y up{})", mirrored ? ", mirrored" : "");
  model.x_axis = {"x (mm)", 1000.0, {}, {}, 0.02};
  model.y_axis = {"y (mm)", 1000.0, {}, {}, 0.02};
  add_traces(model, input.dfn);
  model.overlays.polylines.push_back(outline(polygon_parts(sample)[0][0], "sample"));
  const std::string a = (dir / "map_as_given.png").string(),
                    b = (dir / "map_on_sample.png").string();
  given.save_png(a, 900, 900);
  model.save_png(b, 900, 900);
  const std::string both = (fs::path(kInput) / "map_and_model.png").string();
  plot::save_side_by_side({a, b}, (study_dir / both).string());
  for (const fs::path& f :
       {fs::path(kInput) / "map_as_given.png", fs::path(kInput) / "map_on_sample.png"})
    input.pictures.push_back(f.string());
  input.pictures.push_back(both);
  input.report_pictures.push_back(both);
}

void write_dfn(CaseInput& input, const fs::path& study_dir) {
  fs::create_directories(study_dir / kInput);
  input.dfn_file = fs::absolute(study_dir / kInput / "dfn.csv");
  write_fractures(input.dfn, input.dfn_file.string());
  write_fractures(input.dfn, (study_dir / kInput / "dfn.vtp").string());
  input.facts["dfn"] = dfn_facts(input.dfn);
}

FractureSet read_trace_file(const std::string& path) {
  if (!fs::exists(path)) throw Error(fmt::format("--traces '{}': no such file", path));
  return read_fractures(path);
}

// The image pipeline on `raster`, its outputs in input/; the DFN spans the sample width.
ImageDfnResult extract_case_image(const Raster& raster, ImagePipelineOptions options, double width,
                                  const fs::path& study_dir, CaseInput& input) {
  options.scale.image_width = width;
  const ImageDfnResult result = extract_fractures(raster, options);
  const fs::path dir = study_dir / kInput / "image";
  for (const std::string& file : write_image_dfn_outputs(raster, result, options, dir.string())) {
    if (!file.ends_with(".png")) continue;
    input.pictures.push_back((fs::path(kInput) / "image" / file).string());
    if (fs::path(file).filename() == kTracesPictureName)
      input.report_pictures.push_back(input.pictures.back());
  }
  input.sample_width = width;
  input.sample_height =
      width * static_cast<double>(raster.height) / static_cast<double>(raster.width);
  input.dfn = clip_to_domain(result.dfn,
                             Domain::rectangle(0.0, 0.0, input.sample_width, input.sample_height));
  input.facts["image"] = {{"width_px", raster.width},
                          {"height_px", raster.height},
                          {"pixel_size_m", width / raster.width},
                          {"traces", result.dfn.size()}};
  return result;
}

}  // namespace

CaseInput prepare_case_1(const CaseSource& source, double sample_width, const fs::path& study_dir) {
  CaseInput input;
  if (!source.image.empty() && !source.traces.empty())
    throw Error("case-1: give either --image or --traces, not both");
  if (!source.traces.empty()) {
    const FractureSet map = read_trace_file(source.traces);
    const Box b = source.crop ? Box{(*source.crop)[0], (*source.crop)[1], (*source.crop)[2],
                                    (*source.crop)[3]}
                              : map.bounds();
    if (!(b.width() > 0.0 && b.height() > 0.0))
      throw Error(fmt::format("--traces '{}': the map has no extent", source.traces));
    input.sample_width = sample_width;
    input.sample_height = sample_width * b.height() / b.width();
    input.dfn = fit_trace_map(map, source, input.sample_width, input.sample_height);
    map_pictures(map, source, Domain::rectangle(0, 0, input.sample_width, input.sample_height),
                 study_dir, input);
    input.description = fmt::format("the trace map '{}'{}, scaled to a {:.0f} mm wide sample ({})",
                                    source.traces, source.crop ? " (cropped)" : "",
                                    1e3 * sample_width, orientation_note(map, source));
  } else if (!source.image.empty()) {
    if (!fs::exists(source.image))
      throw Error(fmt::format("--image '{}': no such file", source.image));
    const Raster raster = read_image(source.image);
    extract_case_image(
        raster,
        preset_options(source.binary_image ? ImageKind::binary_map : ImageKind::outcrop_photo,
                       raster.width, raster.height),
        sample_width, study_dir, input);
    input.description =
        fmt::format("the {} '{}' through the image pipeline ({} settings), {:.0f} mm wide",
                    source.binary_image ? "binary fracture map" : "photograph", source.image,
                    source.binary_image ? "binary-map" : "photograph", 1e3 * sample_width);
  } else {
    // demdfn's own example: crossed fractures drawn with a known ground truth, read back by
    // the pipeline as a user's image would be.
    const ExampleImage example = example_crossed_fractures();
    const Raster raster = render_fracture_image(example.truth_px, example.render);
    fs::create_directories(study_dir / kInput);
    write_png(raster, (study_dir / kInput / (example.name + ".png")).string());
    input.pictures.push_back((fs::path(kInput) / (example.name + ".png")).string());
    input.report_pictures.push_back(input.pictures.back());
    extract_case_image(raster, ImagePipelineOptions{}, sample_width, study_dir, input);
    // Ground truth scaled like the extraction: the pipeline's own accuracy, for the report.
    FractureSet truth = example_truth_model(example);
    CoordinateTransform t;
    t.scale = sample_width / (example.pixel_size * raster.width);
    truth = transform_fractures(truth, t);
    input.facts["example_truth"] = dfn_facts(truth);
    input.description = fmt::format(
        "demdfn's example image of crossed fractures ({}: {}), drawn with its ground "
        "truth and read back by the image pipeline, {:.0f} mm wide",
        example.name, example.description, 1e3 * sample_width);
  }
  write_dfn(input, study_dir);
  return input;
}

CaseInput prepare_case_2(const CaseSource& source, double diameter, const fs::path& study_dir) {
  CaseInput input;
  if (!source.image.empty())
    throw Error("case-2: the fracture map is given as --traces FILE (a trace map), not --image");
  const Domain disc = Domain::circle({0.5 * diameter, 0.5 * diameter}, 0.5 * diameter);
  input.sample_width = input.sample_height = diameter;
  if (!source.traces.empty()) {
    // A map of traces inside a circle: its extent (or the crop) becomes the disc's square.
    const FractureSet map = read_trace_file(source.traces);
    input.dfn = clip_to_domain(fit_trace_map(map, source, diameter, diameter), disc);
    if (input.dfn.fractures.empty()) throw Error("case-2: no fracture trace lies inside the disc");
    map_pictures(map, source, disc, study_dir, input);
    input.description = fmt::format(
        "the trace map '{}'{}, its extent fitted to the {:.0f} mm disc and cut to it ({})",
        source.traces, source.crop ? " (cropped)" : "", 1e3 * diameter,
        orientation_note(map, source));
  } else {
    const ExampleImage example = example_disc_map();
    FractureSet map = example_truth_model(example);
    CoordinateTransform t;
    t.scale = diameter / (2.0 * example.region.r * example.pixel_size);
    input.dfn = clip_to_domain(transform_fractures(map, t), disc);
    input.description =
        fmt::format("demdfn's example fracture map cut to a circle ({}: {}), a {:.0f} mm disc",
                    example.name, example.description, 1e3 * diameter);
  }
  if (input.dfn.fractures.empty()) throw Error("case-2: no fracture trace lies inside the disc");
  input.dfn.domain = disc;
  write_dfn(input, study_dir);
  return input;
}

}  // namespace demdfn
