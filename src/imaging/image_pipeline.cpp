// The image-to-DFN pipeline (see image_pipeline.hpp).
#include "imaging/image_pipeline.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "core/error.hpp"
#include "dfn/clip.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/opencv_bridge.hpp"

namespace demdfn {

void ImagePipelineOptions::validate() const {
  demdfn::validate(binarise);
  demdfn::validate(clean);
  demdfn::validate(graph);
  demdfn::validate(traces);
  scale.validate();
  if (!(min_length >= 0.0) || !std::isfinite(min_length))
    throw Error(fmt::format("minimum trace length {} px: expected a number >= 0", min_length));
  if (!std::isfinite(region_margin))
    throw Error("region margin: expected a finite number of pixels");
}

namespace {

// Local fracture width (px) from the distance transform of the mask: a pixel at distance d
// from the nearest rock pixel centre lies on a fracture about 2 d - 1 pixels wide.
struct WidthField {
  cv::Mat dist;  // CV_32F
  double at(Vec2 p) const {
    const int c0 = static_cast<int>(std::floor(p.x)), r0 = static_cast<int>(std::floor(p.y));
    float best = 0.0f;
    for (int r = r0 - 1; r <= r0 + 1; ++r)
      for (int c = c0 - 1; c <= c0 + 1; ++c)
        if (r >= 0 && c >= 0 && r < dist.rows && c < dist.cols)
          best = std::max(best, dist.at<float>(r, c));
    return std::max(1.0, 2.0 * best - 1.0);
  }
};

}  // namespace

ImageDfnResult extract_fractures(const Raster& image, const ImagePipelineOptions& o) {
  o.validate();
  if (image.width <= 0 || image.height <= 0 || image.samples.empty())
    throw Error(fmt::format("{}: empty image", image.source.empty() ? "image" : image.source));
  o.region.validate(image.width, image.height);
  const int w = image.width, h = image.height;

  ImageDfnResult res;
  ImageReport& rep = res.report;
  rep.source = image.source;
  rep.width = w;
  rep.height = h;
  rep.channels = image.channels;
  rep.bit_depth = image.bit_depth;
  rep.white_is_zero = image.white_is_zero;
  rep.pixels = image.pixel_count();
  rep.region = o.region.describe();

  const bool dark = o.binarise.fractures == FracturePolarity::dark;
  Image8 grey = to_grey(image, o.grey, dark ? 255 : 0);
  const Image8 region = region_mask(o.region, w, h);
  const bool whole = o.region.kind == ImageRegion::Kind::whole;
  rep.region_pixels = region.count_nonzero();
  BinariseResult bin = binarise(grey, o.binarise, whole ? Image8{} : region);
  rep.threshold = bin.threshold;
  auto count_in_region = [&](const Image8& m) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < m.pixels.size(); ++i)
      n += m.pixels[i] != 0 && region.pixels[i] != 0;
    return n;
  };
  const double region_px = std::max<double>(1.0, static_cast<double>(rep.region_pixels));
  rep.foreground_pixels = count_in_region(bin.mask);
  rep.foreground_fraction = static_cast<double>(rep.foreground_pixels) / region_px;

  Image8 cleaned = clean_mask(bin.mask, o.clean, &rep.clean);
  if (!whole) {
    const double margin =
        o.region_margin >= 0.0 ? o.region_margin : std::max(16.0, 2.0 * o.graph.spur);
    const Image8 keep = region_mask(o.region, w, h, margin);
    for (std::size_t i = 0; i < cleaned.pixels.size(); ++i)
      if (!keep.pixels[i]) cleaned.pixels[i] = 0;
  }
  rep.cleaned_pixels = count_in_region(cleaned);
  rep.cleaned_fraction = static_cast<double>(rep.cleaned_pixels) / region_px;

  WidthField width;
  cv::distanceTransform(imaging_detail::as_mat(cleaned), width.dist, cv::DIST_L2,
                        cv::DIST_MASK_PRECISE);

  Image8 skeleton = thin(cleaned, o.thinning);
  rep.skeleton_pixels = skeleton.count_nonzero();
  {
    double sum = 0.0;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        if (skeleton.at(c, r)) sum += std::max(1.0, 2.0 * width.dist.at<float>(r, c) - 1.0);
    rep.mean_width_px = rep.skeleton_pixels ? sum / static_cast<double>(rep.skeleton_pixels) : 0.0;
  }

  SkeletonGraph graph = trace_skeleton(skeleton);
  rep.isolated_pixels = graph.isolated_pixels;
  rep.skeleton_length_px = graph.total_length();
  rep.branches_before_pruning = graph.live_edges();
  rep.graph = cleanup_graph(graph, o.graph, [&](Vec2 p) { return width.at(p); });
  rep.branches_after_pruning = graph.live_edges();
  rep.refinement = refine_nodes(
      graph, cleaned, [&](Vec2 p) { return width.at(p); }, o.nodes);
  rep.branch_length_px = graph.total_length();

  const std::vector<Trace> traces = assemble_traces(graph, o.traces);
  rep.traces_assembled = traces.size();

  // Clip to the region, drop short pieces, convert to model units.
  const Domain px_domain = o.region.pixel_domain(w, h);
  res.region = o.region;
  res.to_model = pixel_to_model(o.region, o.scale, w, h);
  rep.pixel_size = res.to_model.scale;
  rep.unit = o.scale.physical() ? "m" : "px";
  res.dfn.domain = model_domain(o.region, res.to_model, w, h);
  std::int64_t scratch_id = 0;
  for (const Trace& t : traces) {
    Fracture f;
    f.points = t.points;
    const double full = f.length();
    const std::vector<Fracture> pieces = clip_fracture(f, px_domain, scratch_id);
    double inside = 0.0;
    for (const Fracture& piece : pieces) {
      const double l = piece.length();
      inside += l;
      ++rep.pieces_after_clip;
      if (l < o.min_length || piece.points.size() < 2) {
        ++rep.traces_too_short;
        rep.length_too_short_px += l;
        continue;
      }
      Fracture out;
      out.id = static_cast<std::int64_t>(res.dfn.fractures.size()) + 1;
      for (const Vec2& p : piece.points) out.points.push_back(res.to_model(p));
      res.dfn.fractures.push_back(std::move(out));
      res.traces_px.push_back(piece.points);
      rep.total_length_px += l;
    }
    rep.length_outside_px += std::max(0.0, full - inside);
  }
  rep.traces = res.dfn.fractures.size();
  rep.total_length = res.dfn.total_length();

  // Node degrees in the result: how many kept traces end at (1 each) or pass through (2 each)
  // each graph node inside the region. Trace points at nodes are the nodes' own coordinates
  // (simplification keeps them), so they are matched exactly.
  std::map<std::pair<double, double>, int> degree_at;
  for (const SkeletonNode& n : graph.nodes)
    if (n.alive && px_domain.contains(n.position)) degree_at[{n.position.x, n.position.y}] = 0;
  for (const auto& pts : res.traces_px)
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto it = degree_at.find({pts[k].x, pts[k].y});
      if (it != degree_at.end()) it->second += (k == 0 || k + 1 == pts.size()) ? 1 : 2;
    }
  for (const auto& [xy, degree] : degree_at) {
    if (degree == 0 || degree == 2) continue;
    const Vec2 p{xy.first, xy.second};
    ++rep.nodes_by_degree[degree];
    rep.nodes.push_back({p, res.to_model(p), degree});
  }
  res.graph = std::move(graph);
  if (o.keep_stages) {
    res.stages.grey = std::move(grey);
    if (o.binarise.background_median > 0 || o.binarise.smooth > 0.0 || o.binarise.ridge > 0.0)
      res.stages.corrected = std::move(bin.corrected);
    res.stages.binary = std::move(bin.mask);
    res.stages.cleaned = std::move(cleaned);
    res.stages.skeleton = std::move(skeleton);
  }
  return res;
}

ImageDfnResult extract_fractures_from_file(const std::string& path, const ImagePipelineOptions& o) {
  o.validate();  // report option errors before reading a large file
  return extract_fractures(read_image(path), o);
}

}  // namespace demdfn
