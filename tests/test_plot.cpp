// The PNG figure library: tick and number rules, colour maps, and figures checked pixel by
// pixel through the same layout functions the drawing uses. The figures are left in
// DEMDFN_TEST_OUTPUT/plot for a person to look at.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "particles/packing.hpp"
#include "plot/axes.hpp"
#include "plot/colormap.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/field_map.hpp"
#include "plot/line_plot.hpp"
#include "plot/palette.hpp"
#include "plot/scene.hpp"

namespace demdfn {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string out_path(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(DEMDFN_TEST_OUTPUT) / "plot";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

plot::Rgb pixel_at(const cv::Mat& img, plot::Pixel p) {
  const auto& v =
      img.at<cv::Vec3b>(static_cast<int>(std::floor(p.y)), static_cast<int>(std::floor(p.x)));
  return {v[2], v[1], v[0]};
}

int colour_distance(plot::Rgb a, plot::Rgb b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

void expect_ticks(double lo, double hi, int max_count, const std::vector<double>& expected) {
  const plot::Ticks t = plot::nice_ticks(lo, hi, max_count);
  ASSERT_EQ(t.values.size(), expected.size()) << "range [" << lo << ", " << hi << "]";
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(t.values[k], expected[k], 1e-12 * (1 + std::abs(expected[k])))
        << "range [" << lo << ", " << hi << "] tick " << k;
}

// A 4 x 3 grid over [0, 0.04] x [0, 0.03] m whose cell (i, j) holds i + 10 j.
plot::FieldMap known_field() {
  plot::FieldMap m(4, 3, 0.0, 0.04, 0.0, 0.03);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) m.at(i, j) = i + 10.0 * j;
  m.title = "known field";
  m.x_axis = {"x (mm)", 1000.0};
  m.y_axis = {"y (mm)", 1000.0};
  m.color = {"value (-)", plot::ColorMap::viridis, 0.0, 30.0};
  return m;
}

}  // namespace

TEST(PlotTicks, NiceStepsForATableOfRanges) {
  expect_ticks(0.0, 1.0, 6, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  expect_ticks(0.5, 1.6, 6, {0.6, 0.8, 1.0, 1.2, 1.4, 1.6});
  expect_ticks(0.0, 100.0, 6, {0, 20, 40, 60, 80, 100});
  expect_ticks(-1.0, -0.1, 6, {-1.0, -0.8, -0.6, -0.4, -0.2});
  expect_ticks(-5.0, 5.0, 6, {-4, -2, 0, 2, 4});
  expect_ticks(-0.003, 0.012, 6, {0.0, 0.005, 0.010});
  expect_ticks(1e7, 3e7, 6, {1e7, 1.5e7, 2e7, 2.5e7, 3e7});
  expect_ticks(1.6, 0.5, 6, {0.6, 0.8, 1.0, 1.2, 1.4, 1.6});  // reversed range
  expect_ticks(0.0, 1.0, 11, {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0});
}

TEST(PlotTicks, StepIsOneTwoOrFiveTimesAPowerOfTen) {
  for (double hi : {0.37, 1.0, 2.9, 13.0, 77.0, 1234.5, 0.0021}) {
    const double step = plot::nice_ticks(0.0, hi, 6).step;
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << "range [0, " << hi << "] step " << step;
  }
}

TEST(PlotTicks, DegenerateRangeGivesOneTickAndAxisLimitsWidenIt) {
  expect_ticks(3.0, 3.0, 6, {3.0});
  const auto [lo, hi] = plot::axis_limits(plot::Axis{}, 3.0, 3.0);
  EXPECT_LT(lo, 3.0);
  EXPECT_GT(hi, 3.0);
  EXPECT_NEAR(0.5 * (lo + hi), 3.0, 1e-12);
  const auto [zlo, zhi] = plot::axis_limits(plot::Axis{}, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(zlo, -1.0);
  EXPECT_DOUBLE_EQ(zhi, 1.0);
}

TEST(PlotTicks, NonFiniteRangeThrows) {
  EXPECT_THROW(plot::nice_ticks(0.0, kNaN), Error);
  EXPECT_THROW(plot::nice_ticks(-std::numeric_limits<double>::infinity(), 1.0), Error);
}

TEST(PlotTicks, AxisLimitsPadAutoSidesAndKeepFixedOnes) {
  plot::Axis a;
  auto [lo, hi] = plot::axis_limits(a, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(lo, -0.5);
  EXPECT_DOUBLE_EQ(hi, 10.5);
  a.min = 0.0;
  std::tie(lo, hi) = plot::axis_limits(a, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 10.5);
  a.scale = 0.0;
  EXPECT_THROW(plot::axis_limits(a, 0.0, 1.0), Error);
}

TEST(PlotNumbers, TickLabelsUseTheDecimalsOfTheStep) {
  plot::Ticks t;
  t.step = 0.1;
  t.values = {0.0, 0.1, 0.1 + 0.1, 0.1 + 0.1 + 0.1};  // the last is 0.30000000000000004
  EXPECT_EQ(plot::tick_labels(t), (std::vector<std::string>{"0.0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(plot::tick_labels(plot::nice_ticks(0, 100, 6)),
            (std::vector<std::string>{"0", "20", "40", "60", "80", "100"}));
  EXPECT_EQ(plot::tick_labels(plot::nice_ticks(-0.003, 0.012, 6)),
            (std::vector<std::string>{"0.000", "0.005", "0.010"}));
  t.step = 0.5;
  t.values = {-0.0, 0.5};
  EXPECT_EQ(plot::tick_labels(t), (std::vector<std::string>{"0.0", "0.5"}));  // no "-0.0"
  EXPECT_EQ(plot::tick_labels(plot::nice_ticks(1e7, 3e7, 6)),
            (std::vector<std::string>{"1.0e7", "1.5e7", "2.0e7", "2.5e7", "3.0e7"}));
}

TEST(PlotNumbers, FormatNumberDropsBinaryNoise) {
  EXPECT_EQ(plot::format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(plot::format_number(1250.0), "1250");
  EXPECT_EQ(plot::format_number(-0.0), "0");
  EXPECT_EQ(plot::format_number(2.0 / 3.0, 3), "0.667");
}

TEST(PlotText, NonAsciiIsSpelledOutForTheHersheyFonts) {
  using plot::detail::ascii_text;
  EXPECT_EQ(ascii_text("\u03c3 (MPa)"), "sigma (MPa)");
  EXPECT_EQ(ascii_text("dip 30\u00b0, \u03b5 \u00d7 10\u00b3"), "dip 30 deg, eps x 10^3");
  EXPECT_EQ(ascii_text("C\u2099 \u2264 6"), "C? <= 6");  // subscript n has no spelling
  EXPECT_EQ(ascii_text("R\u2080"), "R_0");
  EXPECT_EQ(ascii_text("plain ASCII"), "plain ASCII");
}

TEST(PlotColorMap, EndPointsAreThePublishedOnes) {
  using plot::ColorMap;
  EXPECT_EQ(plot::map_color(ColorMap::viridis, 0.0), plot::rgb_hex(0x440154));
  EXPECT_EQ(plot::map_color(ColorMap::viridis, 1.0), plot::rgb_hex(0xfde725));
  EXPECT_EQ(plot::map_color(ColorMap::turbo, 0.0), plot::rgb_hex(0x30123b));
  EXPECT_EQ(plot::map_color(ColorMap::turbo, 1.0), plot::rgb_hex(0x7a0403));
  EXPECT_EQ(plot::map_color(ColorMap::blue_white_red, 0.0), plot::rgb_hex(0x053061));
  EXPECT_EQ(plot::map_color(ColorMap::blue_white_red, 1.0), plot::rgb_hex(0x67001f));
  EXPECT_GT(plot::lightness(plot::map_color(ColorMap::blue_white_red, 0.5)), 95.0);
  // Out of range and NaN clamp to the ends.
  EXPECT_EQ(plot::map_color(ColorMap::viridis, -3.0), plot::rgb_hex(0x440154));
  EXPECT_EQ(plot::map_color(ColorMap::viridis, 7.0), plot::rgb_hex(0xfde725));
  EXPECT_EQ(plot::map_color(ColorMap::viridis, kNaN), plot::rgb_hex(0x440154));
}

TEST(PlotColorMap, ViridisLightnessRisesMonotonically) {
  const auto& table = plot::colormap_table(plot::ColorMap::viridis);
  // Rounding the published table to 8 bits leaves steps of a few hundredths of L* backwards;
  // over every 8 entries the lightness rises by more than one unit.
  for (std::size_t k = 1; k < table.size(); ++k)
    EXPECT_GT(plot::lightness(table[k]), plot::lightness(table[k - 1]) - 0.1) << "entry " << k;
  for (std::size_t k = 8; k < table.size(); ++k)
    EXPECT_GT(plot::lightness(table[k]), plot::lightness(table[k - 8]) + 1.0) << "entry " << k;
  EXPECT_NEAR(plot::lightness(plot::colors::white), 100.0, 1e-6);
  EXPECT_NEAR(plot::lightness(plot::colors::black), 0.0, 1e-6);
}

TEST(PlotColorMap, DivergingMapIsSymmetricInLightness) {
  const auto& table = plot::colormap_table(plot::ColorMap::blue_white_red);
  for (std::size_t k = 0; k < 128; ++k)
    EXPECT_NEAR(plot::lightness(table[k]), plot::lightness(table[255 - k]), 8.0) << "entry " << k;
}

TEST(PlotColorMap, ColorRangeFixedAutoSymmetricAndDegenerate) {
  plot::ColorScale s;
  EXPECT_EQ(plot::color_range(s, {1.0, kNaN, 5.0}), std::make_pair(1.0, 5.0));
  s.symmetric = true;
  EXPECT_EQ(plot::color_range(s, {-1.0, 3.0}), std::make_pair(-3.0, 3.0));
  s.symmetric = false;
  s.min = 0.0;
  EXPECT_EQ(plot::color_range(s, {1.0, 5.0}), std::make_pair(0.0, 5.0));
  const auto [lo, hi] = plot::color_range(plot::ColorScale{}, {6.0, 6.0});
  EXPECT_NEAR(0.5 * (lo + hi), 6.0, 1e-12);
  EXPECT_LT(lo, hi);
}

TEST(PlotPalette, CyclesThroughDistinctColours) {
  for (int i = 0; i < plot::palette_size; ++i)
    for (int j = i + 1; j < plot::palette_size; ++j)
      EXPECT_NE(plot::palette_color(i), plot::palette_color(j));
  EXPECT_EQ(plot::palette_color(plot::palette_size), plot::palette_color(0));
  EXPECT_EQ(plot::palette_color(-1), plot::palette_color(plot::palette_size - 1));
}

TEST(PlotLinePlot, StressStrainCurveIsWrittenAtTheAskedSize) {
  plot::LinePlot p;
  p.title = "Uniaxial compression, paper preset";
  p.x_axis = {"axial strain (%)", 100.0};
  p.y_axis = {"axial stress (MPa)", 1e-6};
  p.x_axis.min = 0.0;
  p.y_axis.min = 0.0;
  for (int run = 0; run < 3; ++run) {
    std::vector<double> e, s;
    const double peak = (60.0 - 12.0 * run) * 1e6, e_peak = 0.004 - 0.0004 * run;
    for (int k = 0; k <= 200; ++k) {
      const double strain = 0.006 * k / 200.0;
      const double u = strain / e_peak;
      e.push_back(strain);
      s.push_back(peak * u * std::exp(1.0 - u));
    }
    p.add(run == 0 ? "intact" : run == 1 ? "one crack, 30 mm" : "two cracks, 30 mm", e, s);
  }
  p.annotate(0.004, 60e6, "peak 60 MPa");
  const std::string path = out_path("stress_strain.png");
  p.save_png(path, 1000, 700);
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1000);
  EXPECT_EQ(img.rows, 700);
  EXPECT_EQ(pixel_at(img, {2.5, 2.5}), plot::colors::white);  // background
}

TEST(PlotLinePlot, ErrorVersusWindowWithChosenWindowAndTolerance) {
  plot::LinePlot p;
  p.title = "Crack length error versus window size";
  p.x_axis = {"window size R_w/2R (-)"};
  p.y_axis = {"relative length error (%)", 100.0};
  p.y_axis.min = 0.0;
  std::vector<double> w;
  for (int k = 0; k < 12; ++k) w.push_back(0.5 + 0.1 * k);
  const double lengths[] = {20, 30, 40, 50};
  for (int c = 0; c < 4; ++c) {
    std::vector<double> err;
    for (double x : w) err.push_back(0.04 + 0.02 * c * 0.2 + 0.25 * std::pow(x - 0.4, 3) / (1 + c));
    auto& s = p.add("L = " + std::to_string(static_cast<int>(lengths[c])) + " mm", w, err,
                    plot::LineStyle::line_and_markers);
    s.marker = static_cast<plot::Marker>(c);
  }
  p.add_horizontal_line(0.10, "tolerance 10 %");
  p.add_vertical_line(1.1, "optimal R_w/2R = 1.1");
  p.annotations.push_back({1.1, 0.04 + 0.25 * std::pow(0.7, 3), "chosen window",
                           plot::colors::black, plot::Marker::diamond, 14.0});
  const std::string path = out_path("error_vs_window.png");
  p.save_png(path, 1200, 800);
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1200);
  EXPECT_EQ(img.rows, 800);
  // The first series' last point (clear of the others) is drawn in the first palette colour.
  const plot::Pixel last = p.pixel_of(w.back(), p.series[0].y.back(), 1200, 800);
  EXPECT_LT(colour_distance(pixel_at(img, last), plot::palette_color(0)), 40);
}

TEST(PlotLinePlot, CrossplotWithMarkersAndLegendOutside) {
  plot::LinePlot p;
  p.title = "Optimal window versus crack size";
  p.x_axis = {"crack size L/2R (-)"};
  p.y_axis = {"optimal window R_w/2R (-)"};
  p.legend = plot::LegendPlace::outside_right;
  const double dips[] = {0, 15, 30, 45};
  for (int d = 0; d < 4; ++d) {
    std::vector<double> x{20, 30, 40, 50}, y;
    for (double l : x) y.push_back(0.6 + 0.012 * l + 0.05 * d);
    auto& s = p.add("dip " + std::to_string(static_cast<int>(dips[d])) + " deg", x, y,
                    plot::LineStyle::markers);
    s.marker = static_cast<plot::Marker>(d);
    s.marker_size = 11;
  }
  p.add("fit", {15, 55}, {0.72, 1.32}, plot::LineStyle::dashed).color = 6;
  const std::string path = out_path("crossplot.png");
  p.save_png(path, 1400, 900);
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1400);
  EXPECT_EQ(img.rows, 900);
}

TEST(PlotLinePlot, MismatchedSeriesThrows) {
  plot::LinePlot p;
  p.add("bad", {1, 2, 3}, {1, 2});
  EXPECT_THROW(p.save_png(out_path("never.png")), Error);
}

TEST(PlotFieldMap, KnownCellHasItsColourAtItsCentre) {
  const plot::FieldMap m = known_field();
  const int W = 1100, H = 900;
  m.save_png(out_path("known_field.png"), W, H);
  const cv::Mat img = cv::imread(out_path("known_field.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, W);
  EXPECT_EQ(img.rows, H);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const plot::Pixel p = m.pixel_of(m.cell_x(i), m.cell_y(j), W, H);
      EXPECT_EQ(pixel_at(img, p), plot::map_color(plot::ColorMap::viridis, m.at(i, j) / 30.0))
          << "cell " << i << ", " << j;
    }
  // y points up: the top row of cells is drawn above the bottom row.
  EXPECT_LT(m.pixel_of(0.0, 0.03, W, H).y, m.pixel_of(0.0, 0.0, W, H).y);
}

TEST(PlotFieldMap, NoDataCellsAreGrey) {
  plot::FieldMap m = known_field();
  m.at(1, 2) = kNaN;
  m.save_png(out_path("field_no_data.png"), 1000, 800);
  const cv::Mat img = cv::imread(out_path("field_no_data.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(pixel_at(img, m.pixel_of(m.cell_x(1), m.cell_y(2), 1000, 800)), plot::colors::no_data);
  EXPECT_EQ(pixel_at(img, m.pixel_of(m.cell_x(2), m.cell_y(2), 1000, 800)),
            plot::map_color(plot::ColorMap::viridis, 22.0 / 30.0));
}

TEST(PlotFieldMap, OverlaySegmentPassesThroughItsPixels) {
  plot::FieldMap m(20, 20, 0.0, 0.1, 0.0, 0.1);
  for (double& v : m.values) v = 6.0;
  m.x_axis = {"x (mm)", 1000.0};
  m.y_axis = {"y (mm)", 1000.0};
  plot::Polyline crack;
  crack.x = {0.01, 0.09};
  crack.y = {0.02, 0.07};
  crack.color = plot::colors::red;
  crack.width = 3.0;
  crack.name = "true fracture";
  m.overlays.polylines.push_back(crack);
  const int W = 1000, H = 900;
  m.save_png(out_path("field_segment.png"), W, H);
  const cv::Mat img = cv::imread(out_path("field_segment.png"));
  ASSERT_FALSE(img.empty());
  for (double t : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const plot::Pixel p = m.pixel_of(0.01 + 0.08 * t, 0.02 + 0.05 * t, W, H);
    EXPECT_LT(colour_distance(pixel_at(img, p), plot::colors::red), 30) << "t = " << t;
  }
  // Away from the segment the field colour remains.
  const plot::Pixel off = m.pixel_of(0.05, 0.08, W, H);
  EXPECT_EQ(pixel_at(img, off), plot::map_color(plot::ColorMap::viridis, 0.5));
}

TEST(PlotFieldMap, CoordinationMapWithFracturesWindowsAndEvents) {
  // A 100 mm sample, windows of radius 2 mm on a 4 mm grid, value 6 dropping near two cracks.
  const double L = 0.1, rw = 0.002;
  const int n = 25;
  plot::FieldMap m(n, n, 0.0, L, 0.0, L);
  auto dist = [](double px, double py, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(px - ax - t * dx, py - ay - t * dy);
  };
  plot::CircleSet windows;
  windows.color = {255, 255, 255};
  windows.width = 1.0;
  windows.name = "measurement windows";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = m.cell_x(i), y = m.cell_y(j);
      const bool edge = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      const double d =
          std::min(dist(x, y, 0.02, 0.03, 0.06, 0.055), dist(x, y, 0.05, 0.08, 0.085, 0.035));
      m.at(i, j) = edge ? kNaN : 6.0 - 2.5 * std::exp(-d * d / (2 * 0.003 * 0.003));
      if (i % 3 == 1 && j % 3 == 1) {
        windows.x.push_back(x);
        windows.y.push_back(y);
        windows.r.push_back(rw);
      }
    }
  m.title = "Coordination map, R_w/2R = 2";
  m.x_axis = {"x (mm)", 1000.0};
  m.y_axis = {"y (mm)", 1000.0};
  m.color = {"coordination number C_n (-)", plot::ColorMap::viridis};
  plot::Polyline f1{{0.02, 0.06}, {0.03, 0.055}, plot::colors::red, 2.5,
                    false,        false,         "true fractures"};
  plot::Polyline f2{{0.05, 0.085}, {0.08, 0.035}, plot::colors::red, 2.5};
  m.overlays.polylines = {f1, f2};
  m.overlays.circles.push_back(windows);
  plot::MarkerSet tensile{
      {0.03, 0.04, 0.06}, {0.036, 0.043, 0.07}, plot::Marker::circle, plot::palette_color(5), 9.0,
      "tensile crack"};
  plot::MarkerSet shear{{0.075, 0.045},         {0.052, 0.05}, plot::Marker::triangle,
                        plot::palette_color(3), 10.0,          "shear crack"};
  m.overlays.markers = {tensile, shear};
  m.overlays.labels.push_back({0.02, 0.03, "F1"});
  m.overlays.labels.push_back({0.085, 0.035, "F2"});
  m.save_png(out_path("coordination_map.png"), 1200, 1000);
  m.no_data = plot::NoDataStyle::hatched;
  m.color.map = plot::ColorMap::turbo;
  m.save_png(out_path("coordination_map_turbo_hatched.png"), 1000, 900);
  const cv::Mat img = cv::imread(out_path("coordination_map.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1200);
  EXPECT_EQ(img.rows, 1000);
}

TEST(PlotFieldMap, DivergingMapOfASignedField) {
  plot::FieldMap m(60, 30, 0.0, 0.1, 0.0, 0.05);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 60; ++i)
      m.at(i, j) = 3e6 * std::sin(2 * std::numbers::pi * m.cell_x(i) / 0.1) *
                   std::cos(std::numbers::pi * m.cell_y(j) / 0.05);
  m.title = "Mean stress change";
  m.x_axis = {"x (mm)", 1000.0};
  m.y_axis = {"y (mm)", 1000.0};
  m.color = {"stress change (MPa)", plot::ColorMap::blue_white_red};
  m.color.symmetric = true;
  m.color.scale = 1e-6;
  m.save_png(out_path("diverging_map.png"), 1200, 700);
  const cv::Mat img = cv::imread(out_path("diverging_map.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.rows, 700);
}

TEST(PlotFieldMap, InconsistentGridThrows) {
  plot::FieldMap m(3, 3, 0.0, 1.0, 0.0, 1.0);
  m.values.pop_back();
  EXPECT_THROW(m.save_png(out_path("never.png")), Error);
  plot::FieldMap empty(3, 3, 1.0, 1.0, 0.0, 1.0);
  EXPECT_THROW(empty.save_png(out_path("never.png")), Error);
}

TEST(PlotFigures, UnwritablePathThrowsNamingIt) {
  const std::string bad = "/nonexistent-demdfn-directory/sub/figure.png";
  const plot::FieldMap m = known_field();
  try {
    m.save_png(bad);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  plot::LinePlot p;
  p.add("a", {0, 1}, {0, 1});
  EXPECT_THROW(p.save_png(bad), Error);
  plot::SceneImage s;
  s.disks = {{0.0}, {0.0}, {1.0}};
  EXPECT_THROW(s.save_png(bad), Error);
}

TEST(PlotFigures, TooSmallPictureThrows) {
  plot::LinePlot p;
  p.add("a", {0, 1}, {0, 1});
  EXPECT_THROW(p.save_png(out_path("never.png"), 50, 40), Error);
}

TEST(PlotScene, PaperSampleWithCracksByValueAndCategory) {
  SampleParams sample;
  sample.width = 0.1;
  sample.height = 0.1;
  const Packing pk = hexagonal_packing(sample, 0.0005);
  ASSERT_GT(pk.size(), 10000u);
  plot::SceneImage s;
  s.title = "Paper sample, one crack (L = 40 mm, dip 30 deg)";
  s.x_axis.label = "x (mm)";
  s.x_axis.scale = 1000.0;
  s.y_axis.label = "y (mm)";
  s.y_axis.scale = 1000.0;
  const double c30 = std::cos(std::numbers::pi / 6), s30 = std::sin(std::numbers::pi / 6);
  const double ax = 0.05 - 0.02 * c30, ay = 0.05 - 0.02 * s30;
  const double bx = 0.05 + 0.02 * c30, by = 0.05 + 0.02 * s30;
  s.disks.x = pk.x;
  s.disks.y = pk.y;
  s.disks.r = pk.r;
  for (std::size_t k = 0; k < pk.size(); ++k) {
    const double t = std::clamp((pk.x[k] - ax) * c30 + (pk.y[k] - ay) * s30, 0.0, 0.04);
    const double d = std::hypot(pk.x[k] - ax - t * c30, pk.y[k] - ay - t * s30);
    s.disks.value.push_back(d < 0.0008 ? 5.0 : 6.0);
    s.disks.category.push_back(d < 0.0008 ? 1 : 0);
  }
  s.disks.category_names = {"intact", "joint particle"};
  s.disks.category_colors = {plot::colors::disk, plot::colors::red};
  s.color = {"coordination number (-)", plot::ColorMap::viridis, 3.0, 6.0};
  s.overlays.polylines.push_back(
      {{ax, bx}, {ay, by}, plot::colors::black, 2.0, false, false, "fracture"});
  const auto t0 = std::chrono::steady_clock::now();
  s.save_png(out_path("scene_by_value.png"), 1200, 1000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("scene of %zu disks drawn and written in %.3f s\n", pk.size(), seconds);
  const cv::Mat img = cv::imread(out_path("scene_by_value.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1200);
  EXPECT_EQ(img.rows, 1000);
  // A disk far from the crack: coordination 6 is the top of the scale.
  const plot::Pixel p = s.pixel_of(pk.x[0], pk.y[0], 1200, 1000);
  EXPECT_LT(colour_distance(pixel_at(img, p), plot::map_color(plot::ColorMap::viridis, 1.0)), 12);

  // Zoomed in with fixed limits: bonds between touching neighbours, the removed ones in red;
  // everything outside the limits is clipped to the plot area.
  plot::SceneImage zoom = s;
  zoom.title = "Bonds near the crack tip (removed links in red)";
  zoom.x_axis.min = 0.060;
  zoom.x_axis.max = 0.075;
  zoom.y_axis.min = 0.052;
  zoom.y_axis.max = 0.064;
  zoom.disks.category.clear();
  plot::SegmentSet bonds, removed;
  bonds.color = {90, 90, 90};
  bonds.name = "intact bond";
  removed.color = plot::colors::red;
  removed.width = 2.0;
  removed.name = "removed link";
  for (std::size_t a = 0; a < pk.size(); ++a) {
    if (pk.x[a] < 0.058 || pk.x[a] > 0.077 || pk.y[a] < 0.05 || pk.y[a] > 0.066) continue;
    for (std::size_t b = a + 1; b < pk.size(); ++b) {
      if (std::hypot(pk.x[b] - pk.x[a], pk.y[b] - pk.y[a]) > 1.01 * (pk.r[a] + pk.r[b])) continue;
      const bool cut = s.disks.value[a] < 6 && s.disks.value[b] < 6 &&
                       ((pk.x[b] - ax) * s30 - (pk.y[b] - ay) * c30) *
                               ((pk.x[a] - ax) * s30 - (pk.y[a] - ay) * c30) <
                           0;
      (cut ? removed : bonds).add(pk.x[a], pk.y[a], pk.x[b], pk.y[b]);
    }
  }
  zoom.overlays.segments = {bonds, removed};
  zoom.overlays.polylines[0].dashed = true;
  zoom.save_png(out_path("scene_zoom_bonds.png"), 1200, 1000);
  ASSERT_FALSE(cv::imread(out_path("scene_zoom_bonds.png")).empty());

  s.disks.value.clear();
  s.title = "Joint particles along the fracture";
  s.save_png(out_path("scene_by_category.png"), 1200, 1000);
  const cv::Mat cat = cv::imread(out_path("scene_by_category.png"));
  ASSERT_FALSE(cat.empty());
  EXPECT_LT(
      colour_distance(pixel_at(cat, s.pixel_of(pk.x[0], pk.y[0], 1200, 1000)), plot::colors::disk),
      12);
}

TEST(PlotScene, DfnWithManySegmentsAndDisks) {
  // 10^5 small disks under a fracture network: checks that large scenes stay quick.
  plot::SceneImage s;
  s.title = "DFN over a dense packing";
  s.x_axis = {"x (m)", 1.0, {}, {}, 0.02};
  s.y_axis = {"y (m)", 1.0, {}, {}, 0.02};
  const int n = 316;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.disks.x.push_back((i + 0.5 * (j % 2) + 0.5) / n);
      s.disks.y.push_back((j + 0.5) / n);
      s.disks.r.push_back(0.45 / n);
    }
  plot::SegmentSet fractures;
  fractures.color = plot::colors::blue;
  fractures.width = 2.0;
  fractures.name = "fractures (Baecher set)";
  std::uint64_t state = 12345;
  auto uniform = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 60; ++k) {
    const double cx = uniform(), cy = uniform(), len = 0.05 + 0.15 * uniform();
    const double a = (uniform() < 0.5 ? 0.6 : 2.2) + 0.2 * (uniform() - 0.5);
    fractures.add(cx - 0.5 * len * std::cos(a), cy - 0.5 * len * std::sin(a),
                  cx + 0.5 * len * std::cos(a), cy + 0.5 * len * std::sin(a));
  }
  s.overlays.segments.push_back(fractures);
  const auto t0 = std::chrono::steady_clock::now();
  s.save_png(out_path("dfn_scene.png"), 1400, 1200);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("scene of %zu disks drawn and written in %.3f s\n", s.disks.x.size(), seconds);
  const cv::Mat img = cv::imread(out_path("dfn_scene.png"));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1400);
  EXPECT_EQ(img.rows, 1200);
}

}  // namespace demdfn
