#include "output/measure_params.hpp"

namespace demdfn {

std::string_view name_of(MeasureParams::Extraction extraction) {
  return extraction == MeasureParams::Extraction::skeleton ? "skeleton" : "components";
}

std::string_view name_of(MeasureParams::Layout layout) {
  return layout == MeasureParams::Layout::hexagonal ? "hexagonal" : "square";
}

std::string_view name_of(MeasureParams::LengthEstimator estimator) {
  switch (estimator) {
    case MeasureParams::LengthEstimator::deficit_profile:
      return "deficit-profile";
    case MeasureParams::LengthEstimator::extent:
      return "extent";
    case MeasureParams::LengthEstimator::centres:
      return "centres";
  }
  return "?";
}

namespace {

LayoutKind layout_kind(const MeasureParams& params) {
  return params.layout == MeasureParams::Layout::hexagonal ? LayoutKind::hexagonal
                                                           : LayoutKind::square;
}

}  // namespace

WindowLayoutOptions map_layout(const MeasureParams& params, double ratio, double mean_radius) {
  WindowLayoutOptions layout;
  layout.radius = window_radius_from_ratio(ratio, mean_radius);
  layout.spacing = params.spacing_factor * layout.radius;
  layout.margin = params.margin * 2.0 * mean_radius;
  layout.kind = layout_kind(params);
  return layout;
}

SweepOptions sweep_options(const MeasureParams& params, double mean_radius) {
  SweepOptions options;
  options.ratios = params.window_ratios;
  options.spacing_factor = params.spacing_factor;
  options.margin = params.margin * 2.0 * mean_radius;
  options.window = WindowOptions{params.rule, params.form};
  options.tolerance = params.tolerance;
  options.inversion.skeleton = params.extraction == MeasureParams::Extraction::skeleton;
  options.phases = params.grid_phases;
  options.layout = layout_kind(params);
  using Estimator = MeasureParams::LengthEstimator;
  options.inversion.length =
      params.length_estimator == Estimator::deficit_profile ? LengthEstimator::deficit_profile
      : params.length_estimator == Estimator::centres       ? LengthEstimator::centres
                                                            : LengthEstimator::centres_plus_spacing;
  return options;
}

}  // namespace demdfn
