// Study set-up: layered configs (preset, --config, --set), model plans, and the
// recommendation's interpolation against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"
#include "config/config_overlay.hpp"
#include "core/error.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture_io.hpp"
#include "study/recommendation.hpp"
#include "study/study_plan.hpp"

namespace demdfn {
namespace {

using testing::test_dir;

TEST(ConfigOverlay, TablesMergeAndValuesReplace) {
  Config c;
  apply_layers(c,
               {ConfigLayer("[material]\ndensity = 2000\n[material.bond]\ncohesion = 1e6\n"
                            "[[stage]]\nat = \"initial\"\n[[stage]]\nat = \"peak\"\n",
                            "base"),
                ConfigLayer("[material.bond]\ntensile_strength = 5e6\n[[stage]]\nname = \"end\"\n"
                            "at = \"end\"\n",
                            "over"),
                toml_assignment_layer("material.density = 3000"),
                ConfigLayer::value("packing.radius", ConfigValue::of(1e-3), "--particle-radius")});
  EXPECT_EQ(c.material.density, 3000.0);     // replaced by the --set value
  EXPECT_EQ(c.material.bond.cohesion, 1e6);  // kept: the table merges
  EXPECT_EQ(c.material.bond.tensile_strength, 5e6);
  EXPECT_EQ(c.packing.radius, 1e-3);                  // a typed value, no text
  EXPECT_EQ(c.material.bond.radius_multiplier, 1.0);  // untouched default
  // Arrays of tables are replaced whole: one [[stage]], the last layer's.
  ASSERT_EQ(c.stages.size(), 1u);
  EXPECT_EQ(c.stages[0].name, "end");
}

TEST(ConfigOverlay, ErrorsNameTheLayer) {
  try {
    ConfigLayer("[a]\nx = = 2\n", "my.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("my.toml:2:"), std::string::npos) << e.what();
  }
  try {
    Config c;
    apply_layers(c, {ConfigLayer("[material]\ndensity = 1\n", "base"),
                     ConfigLayer("[material]\ndensty = 2\n", "my.toml")});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("my.toml:2:1: material.densty: unknown key"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(toml_assignment_layer("material.density"), Error);
  EXPECT_THROW(toml_assignment_layer("=3"), Error);
  EXPECT_THROW(toml_assignment_layer("material.density=abc"), Error);
  EXPECT_NO_THROW(toml_assignment_layer("material.density=2700"));
}

TEST(StudyPlan, SingleCrackPresetHasTheSixteenPaperModels) {
  const auto dir = test_dir("study_plan_single");
  const StudyPlan plan = plan_study(StudyKind::single_crack, {}, dir);
  ASSERT_EQ(plan.models.size(), 16u);
  EXPECT_EQ(plan.stage_names, (std::vector<std::string>{"initial", "peak"}));
  EXPECT_EQ(plan.base.measure.window_ratios.size(), 12u);
  EXPECT_DOUBLE_EQ(plan.base.sample.width, 0.1);
  EXPECT_DOUBLE_EQ(plan.base.packing.radius, 0.5e-3);
  EXPECT_EQ(plan.base.test.kind, TestParams::Kind::tension);
  EXPECT_EQ(plan.models[5].name, "single_L30_dip15");
  EXPECT_DOUBLE_EQ(plan.models[5].length, 0.03);
  EXPECT_DOUBLE_EQ(plan.models[5].dip_deg, 15.0);
  const Config& c = plan.models[5].config;
  ASSERT_EQ(c.dfn.size(), 1u);
  EXPECT_EQ(c.dfn[0].kind, DfnSpec::Kind::single);
  EXPECT_DOUBLE_EQ(c.dfn[0].single.length, 0.03);
  EXPECT_DOUBLE_EQ(c.dfn[0].single.dip_deg, 15.0);
  EXPECT_FALSE(c.output.state_files);
  EXPECT_TRUE(std::filesystem::exists(dir / "base_config.toml"));
}

TEST(StudyPlan, DoubleCrackHasThreeArrangements) {
  const StudyPlan plan = plan_study(StudyKind::double_crack, {}, test_dir("study_plan_double"));
  ASSERT_EQ(plan.models.size(), 48u);
  EXPECT_EQ(plan.models.front().arrangement, "distant");
  EXPECT_EQ(plan.models.back().arrangement, "stacked");
  EXPECT_EQ(plan.models.back().config.dfn[0].double_cracks.arrangement, DoubleArrangement::stacked);
}

TEST(StudyPlan, OverridesReachEveryModel) {
  StudySettings s;
  s.lengths = {0.02};
  s.dips = {0.0, 45.0};
  s.overrides = {{"[material.bond]\ntensile_strength = 30e6\n", "user.toml"},
                 toml_assignment_layer("packing.radius = 0.4e-3")};
  const StudyPlan plan = plan_study(StudyKind::single_crack, s, test_dir("study_plan_override"));
  ASSERT_EQ(plan.models.size(), 2u);
  for (const StudyModel& m : plan.models) {
    EXPECT_DOUBLE_EQ(m.config.material.bond.tensile_strength, 30e6);
    EXPECT_DOUBLE_EQ(m.config.packing.radius, 0.4e-3);
    EXPECT_DOUBLE_EQ(m.config.material.bond.cohesion, 40e6);  // the preset's, untouched
  }
}

TEST(StudyPlan, BadOverridesAreRefusedWithTheKey) {
  StudySettings s;
  s.overrides = {toml_assignment_layer("material.density = -3")};
  try {
    plan_study(StudyKind::single_crack, s, test_dir("study_plan_bad"));
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    // Located in the layer that wrote the key: the --set option.
    EXPECT_NE(what.find("--set material.density = -3:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("material.density"), std::string::npos) << what;
  }
  StudySettings with_dfn;
  with_dfn.overrides = {{"[[dfn]]\nkind = \"single\"\nlength = 0.01\n", "user.toml"}};
  EXPECT_THROW(plan_study(StudyKind::single_crack, with_dfn, test_dir("study_plan_dfn")), Error);
  StudySettings negative;
  negative.lengths = {-0.01};
  EXPECT_THROW(plan_study(StudyKind::single_crack, negative, test_dir("study_plan_negative")),
               Error);
  StudySettings too_long;
  too_long.lengths = {0.2};  // longer than the 100 mm sample
  EXPECT_THROW(plan_study(StudyKind::double_crack, too_long, test_dir("study_plan_long")), Error);
  StudySettings unknown;
  unknown.overrides = {toml_assignment_layer("material.densty = 3")};
  EXPECT_THROW(plan_study(StudyKind::single_crack, unknown, test_dir("study_plan_unknown")), Error);
}

TEST(StudyPlan, CaseInputsAreWrittenWithTheirSample) {
  const auto dir = test_dir("study_plan_cases");
  const StudyPlan c1 = plan_study(StudyKind::case_1, {}, dir / "c1");
  ASSERT_EQ(c1.models.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(c1.case_input.dfn_file));
  EXPECT_GE(c1.case_input.dfn.size(), 5u);
  EXPECT_EQ(c1.models[0].config.test.kind, TestParams::Kind::compression);
  // The example image is square: the sample is too.
  EXPECT_NEAR(c1.models[0].config.sample.height, c1.models[0].config.sample.width, 1e-12);
  const StudyPlan c2 = plan_study(StudyKind::case_2, {}, dir / "c2");
  EXPECT_EQ(c2.models[0].config.sample.shape, SampleParams::Shape::disc);
  EXPECT_EQ(c2.models[0].config.test.kind, TestParams::Kind::brazilian);
  // Every trace lies inside the disc.
  const Domain disc = Domain::circle({0.05, 0.05}, 0.05 + 1e-9);
  for (const Fracture& f : c2.case_input.dfn.fractures)
    for (const Vec2& p : f.points) EXPECT_TRUE(disc.contains(p));
}

// A trace near the top of its map stays near the top of the disc when the map is a GIS map
// (y up), and goes to the bottom when the file is image-like (FracPaQ, y down), unless
// --flip-y says otherwise; the report shows the map as given beside the model.
TEST(StudyPlan, TraceMapsKeepTheirOrientation) {
  const auto dir = test_dir("study_plan_orientation");
  const std::string geojson =
      testing::write_file(dir / "map.geojson", R"({"type": "FeatureCollection",
    "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
      "coordinates": [[10, 90], [90, 90]]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
      "coordinates": [[50, 0], [50, 100]]}}]})")
          .string();
  const std::string txt =
      testing::write_file(dir / "map.txt", "10 90 90 90\n50 0 50 100\n").string();
  auto top_trace_y = [&](const std::string& file, FlipY flip, const std::string& name) {
    StudySettings s;
    s.case_2.traces = file;
    s.case_2.flip_y = flip;
    const StudyPlan p = plan_study(StudyKind::case_2, s, dir / name);
    EXPECT_EQ(p.case_input.report_pictures.size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(dir / name / "input" / "map_and_model.png"));
    for (const Fracture& f : p.case_input.dfn.fractures)
      if (std::abs(f.points.front().y - f.points.back().y) < 1e-12) return f.points.front().y;
    ADD_FAILURE() << "no horizontal trace";
    return 0.0;
  };
  // The same map as a GeoPackage (written through OGR): a GIS map too, y up.
  const std::string gpkg = (dir / "map.gpkg").string();
  std::filesystem::remove(gpkg);
  write_fractures(read_fractures(geojson), gpkg);
  const double d = 0.1;  // the preset's disc diameter
  EXPECT_NEAR(top_trace_y(geojson, FlipY::automatic, "gis"), 0.9 * d, 1e-12);
  EXPECT_NEAR(top_trace_y(gpkg, FlipY::automatic, "gpkg"), 0.9 * d, 1e-12);
  EXPECT_NEAR(top_trace_y(txt, FlipY::automatic, "fracpaq"), 0.1 * d, 1e-12);
  EXPECT_NEAR(top_trace_y(txt, FlipY::no, "fracpaq_no"), 0.9 * d, 1e-12);
  EXPECT_NEAR(top_trace_y(geojson, FlipY::yes, "gis_yes"), 0.1 * d, 1e-12);
}

// A table with two dips: interpolation by hand.
const char* kTable =
    "model,arrangement,length_m,dip_deg,radius_m,L_over_2R,stage,optimal_ratio,optimal_ratio_knee,"
    "error_smallest,error_at_optimal\n"
    "a,single,0.02,0,0.0005,20,initial,0.8,0.9,0.01,0.04\n"
    "b,single,0.04,0,0.0005,40,initial,1.2,1.3,0.01,0.05\n"
    "c,single,0.02,45,0.0005,20,initial,0.6,0.7,0.02,0.05\n"
    "d,single,0.04,45,0.0005,40,initial,1.4,1.4,0.02,0.06\n"
    "e,stacked,0.02,0,0.0005,20,initial,0.9,0.9,0.02,0.06\n";

TEST(Recommendation, InterpolatesInLengthAndTakesTheSafestDip) {
  const auto table = parse_optimal_windows(kTable, "t.csv");
  ASSERT_EQ(table.size(), 5u);
  // L/2R = 25: dip 0 -> 0.8 + 0.25 * 0.4 = 0.9; dip 45 -> 0.6 + 0.25 * 0.8 = 0.8.
  const Recommendation r = recommend_window(table, {0.5e-3, 0.025, "single", {}, {}});
  EXPECT_NEAR(r.length_ratio, 25.0, 1e-12);
  ASSERT_EQ(r.dips.size(), 2u);
  EXPECT_NEAR(r.dips[0].ratio, 0.9, 1e-12);
  EXPECT_NEAR(r.dips[1].ratio, 0.8, 1e-12);
  EXPECT_NEAR(r.window_ratio, 0.8, 1e-12);
  EXPECT_NEAR(r.window_radius, 0.8 * 1e-3, 1e-15);
  EXPECT_EQ(r.dips[1].evidence.size(), 2u);
  // A given dip: the nearest one's value.
  const Recommendation at10 = recommend_window(table, {0.5e-3, 0.025, "single", 10.0, {}});
  EXPECT_NEAR(at10.window_ratio, 0.9, 1e-12);
  // Outside the studied range: the end value, flagged.
  const Recommendation far = recommend_window(table, {0.5e-3, 0.1, "single", {}, {}});
  EXPECT_TRUE(far.dips[0].extrapolated);
  EXPECT_NEAR(far.window_ratio, 1.2, 1e-12);
}

// The same with the interval and censoring columns of tables with error statistics.
const char* kTableWithIntervals =
    "model,arrangement,length_m,dip_deg,radius_m,L_over_2R,stage,optimal_ratio,optimal_ratio_knee,"
    "error_smallest,error_at_optimal,optimal_ratio_lo,optimal_ratio_hi,optimal_ratio_knee_lo,"
    "optimal_ratio_knee_hi,optimal_censored,draws,windows_at_optimal,member_visits_at_optimal\n"
    "a,single,0.02,0,0.0005,20,initial,0.8,0.9,0.01,0.04,0.7,1.0,0.9,0.9,0,16,3906,8900\n"
    "b,single,0.04,0,0.0005,40,initial,1.2,1.3,0.01,0.05,1.1,1.4,1.3,1.3,0,16,1736,8950\n"
    "c,single,0.02,45,0.0005,20,initial,0.6,0.7,0.02,0.05,0.5,0.6,0.7,0.7,0,16,6944,8980\n"
    "d,single,0.04,45,0.0005,40,initial,1.6,1.6,0.02,0.06,1.6,1.6,1.6,1.6,1,16,977,8900\n";

TEST(Recommendation, IntervalsInterpolateAndCensoringCarriesOver) {
  const auto table = parse_optimal_windows(kTableWithIntervals, "t.csv");
  ASSERT_EQ(table.size(), 4u);
  EXPECT_TRUE(table[3].censored);
  EXPECT_DOUBLE_EQ(table[0].windows_at_optimal, 3906.0);
  // L/2R = 25: dip 0 -> 0.9 in [0.7 + 0.25 * 0.4, 1.0 + 0.25 * 0.4] = [0.8, 1.1];
  // dip 45 -> 0.6 + 0.25 * 1.0 = 0.85 in [0.5 + 0.25 * 1.1, 0.6 + 0.25 * 1.0] = [0.775, 0.85].
  const Recommendation r = recommend_window(table, {0.5e-3, 0.025, "single", {}, {}});
  EXPECT_NEAR(r.window_ratio, 0.85, 1e-12);
  EXPECT_NEAR(r.window_ratio_lo, 0.775, 1e-12);
  EXPECT_NEAR(r.window_ratio_hi, 0.85, 1e-12);
  EXPECT_TRUE(r.censored);  // dip 45 rests on a censored row
  const std::string text = describe(r);
  EXPECT_NE(text.find("or larger (interval 0.78-0.85)"), std::string::npos) << text;
  EXPECT_NE(text.find("windows per cm^2"), std::string::npos) << text;
  // A table without those columns: the optimum is its own interval.
  const Recommendation old =
      recommend_window(parse_optimal_windows(kTable, "t.csv"), {0.5e-3, 0.025, "single", {}, {}});
  EXPECT_NEAR(old.window_ratio_lo, 0.8, 1e-12);
  EXPECT_NEAR(old.window_ratio_hi, 0.8, 1e-12);
  EXPECT_FALSE(old.censored);
}

TEST(Recommendation, RefusesWhatTheTableCannotAnswer) {
  const auto table = parse_optimal_windows(kTable, "t.csv");
  EXPECT_THROW(recommend_window(table, {0.5e-3, 0.02, "collinear", {}, {}}), Error);
  EXPECT_THROW(recommend_window(table, {-1.0, 0.02, "single", {}, {}}), Error);
  EXPECT_THROW(recommend_window(table, {0.5e-3, 0.02, "single", {}, "peak"}), Error);
  try {
    parse_optimal_windows("model,arrangement\nx,y\n", "bad.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv: line 1: missing column"), std::string::npos)
        << e.what();
  }
  std::string broken = kTable;
  broken.replace(broken.find("0.8,0.9"), 3, "x.8");
  try {
    parse_optimal_windows(broken, "broken.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.csv: line 2, column 8"), std::string::npos)
        << e.what();
  }
}

TEST(Recommendation, ShippedTableCoversThePaperStudies) {
  const auto table = shipped_optimal_windows();
  std::map<std::string, std::size_t> rows;
  for (const OptimalWindowRow& r : table)
    if (r.stage == "initial") ++rows[r.arrangement];
  EXPECT_EQ(rows["single"], 16u);
  EXPECT_EQ(rows["distant"], 16u);
  EXPECT_EQ(rows["collinear"], 16u);
  EXPECT_EQ(rows["stacked"], 16u);
  const Recommendation r = recommend_window(table, {0.5e-3, 0.03, "single", {}, {}});
  EXPECT_GE(r.window_ratio, 0.5);
  EXPECT_LE(r.window_ratio, 1.6);
}

}  // namespace
}  // namespace demdfn
