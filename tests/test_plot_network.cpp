// The figure types of fracture-network statistics: logarithmic and reversed axes, rose
// diagrams and ternary plots, checked pixel by pixel through their own layouts. The figures
// are left in DEMDFN_TEST_OUTPUT/plot for a person to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "core/error.hpp"
#include "plot/line_plot.hpp"
#include "plot/rose_diagram.hpp"
#include "plot/scene.hpp"
#include "plot/ternary_plot.hpp"

namespace demdfn {
namespace {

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

int distance(plot::Rgb a, plot::Rgb b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

TEST(PlotLogAxes, DecadesAreEquallySpacedAndTicksSitOnPowersOfTen) {
  plot::LinePlot lp;
  lp.x_axis.log = lp.y_axis.log = true;
  lp.add("ccdf", {0.01, 0.1, 1, 10}, {1000, 100, 10, 1}, plot::LineStyle::line_and_markers);
  lp.add("with a zero", {0.0, 1.0}, {5.0, -1.0});  // not drawn on log axes, no limits from it
  const auto a = lp.pixel_of(0.01, 1, 1200, 800), b = lp.pixel_of(0.1, 1, 1200, 800),
             c = lp.pixel_of(10, 1, 1200, 800);
  EXPECT_NEAR(b.x - a.x, (c.x - a.x) / 3.0, 1e-9);
  const auto y10 = lp.pixel_of(1, 10, 1200, 800), y100 = lp.pixel_of(1, 100, 1200, 800);
  EXPECT_LT(y100.y, y10.y);  // up the picture
  const plot::Ticks t = plot::log_ticks(std::log10(0.008), std::log10(12.0));
  ASSERT_EQ(t.values.size(), 4u);  // 0.01, 0.1, 1, 10
  EXPECT_NEAR(t.values.front(), -2.0, 1e-12);
  // Less than two decades: 1, 2 and 5 times the powers of ten.
  EXPECT_EQ(plot::log_ticks(0.0, 1.0).values.size(), 4u);  // 1 2 5 10
  lp.save_png(out_path("log_axes.png"));
  const cv::Mat img = cv::imread(out_path("log_axes.png"));
  const auto mid = lp.pixel_of(std::sqrt(0.01 * 0.1), std::sqrt(1000.0 * 100.0), 1200, 800);
  EXPECT_LT(distance(pixel_at(img, mid), plot::palette_color(0)), 120);  // on the line
  plot::Axis bad;
  bad.min = -1.0;
  EXPECT_THROW(plot::log_axis_limits(bad, 1, 10), Error);
}

TEST(PlotReversedAxis, ImageLikeMapsGrowDownwards) {
  plot::SceneImage s;
  s.y_axis.reversed = true;
  s.overlays.polylines.push_back({{0, 10}, {0, 5}, plot::colors::red, 3, false, false, ""});
  const auto top = s.pixel_of(0, 0, 800, 800), low = s.pixel_of(0, 5, 800, 800);
  EXPECT_LT(top.y, low.y);
  s.y_axis.reversed = false;
  EXPECT_GT(s.pixel_of(0, 0, 800, 800).y, s.pixel_of(0, 5, 800, 800).y);
}

TEST(PlotRose, SectorsLieAtTheirAngleAndTheOppositeOne) {
  plot::RoseDiagram r;
  r.title = "one bin at 30-40 deg";
  r.edges_deg = {0, 10, 20, 30, 40, 180};
  r.values = {0, 0, 0, 8, 2};
  r.value_label = "traces";
  const std::string file = out_path("rose.png");
  r.save_png(file, 1000, 1000);
  const cv::Mat img = cv::imread(file);
  for (double a : {35.0, 215.0})  // the full bin, and its axial twin
    EXPECT_LT(distance(pixel_at(img, r.pixel_of(a, 4.0, 1000, 1000)), r.color), 30) << a;
  EXPECT_GT(distance(pixel_at(img, r.pixel_of(15.0, 4.0, 1000, 1000)), r.color), 200);
  // The 40-180 bin holds 2 of 8: its sector reaches sqrt(2 / 8) of the 30-40 one.
  const auto centre = r.pixel_of(0, 0, 1000, 1000);
  const auto full = r.pixel_of(35, 8, 1000, 1000), quarter = r.pixel_of(100, 2, 1000, 1000);
  EXPECT_NEAR(std::hypot(quarter.x - centre.x, quarter.y - centre.y),
              0.5 * std::hypot(full.x - centre.x, full.y - centre.y), 1e-9);
  r.values.pop_back();
  EXPECT_THROW(r.save_png(file), Error);
}

TEST(PlotTernary, ProportionsLandInsideTheTriangle) {
  plot::TernaryPlot t;
  t.title = "nodes";
  t.corners = {"X", "I", "Y"};
  t.points.push_back({1, 1, 1, "equal", 1, plot::Marker::circle, 20});
  t.points.push_back({0, 3, 1, "no X", 2, plot::Marker::square, 20});
  t.curves.push_back({{0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}, "a line", plot::colors::reference, true});
  const std::string file = out_path("ternary.png");
  t.save_png(file, 1000, 900);
  const auto top = t.pixel_of(1, 0, 0, 1000, 900), left = t.pixel_of(0, 1, 0, 1000, 900),
             right = t.pixel_of(0, 0, 1, 1000, 900);
  EXPECT_NEAR(left.y, right.y, 1e-9);
  EXPECT_NEAR(std::hypot(top.x - left.x, top.y - left.y), right.x - left.x, 1e-6);  // equilateral
  const auto c = t.pixel_of(1, 1, 1, 1000, 900);
  EXPECT_NEAR(c.x, (top.x + left.x + right.x) / 3.0, 1e-9);
  const cv::Mat img = cv::imread(file);
  EXPECT_LT(distance(pixel_at(img, c), plot::palette_color(1)), 30);
  const auto e = t.pixel_of(0, 3, 1, 1000, 900);  // on the bottom edge, a quarter from I
  EXPECT_NEAR(e.x, left.x + 0.25 * (right.x - left.x), 1e-9);
  EXPECT_LT(distance(pixel_at(img, {e.x, e.y - 3}), plot::palette_color(2)), 60);
  t.points.push_back({0, 0, 0, "nothing", 0, plot::Marker::circle, 10});
  EXPECT_THROW(t.save_png(file), Error);
}

}  // namespace
}  // namespace demdfn
