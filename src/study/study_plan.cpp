#include "study/study_plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "config/config_parser.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

std::string millimetres(double metres) {
  return fmt::format("{:g}", std::round(metres * 1e4) / 10.0);
}

// The model's own layer: lean output unless asked otherwise, its fractures last.
std::string model_layer(bool keep_states, const std::string& dfn_entry,
                        const std::string& extra = {}) {
  std::string text = fmt::format("[output]\nstate_files = {}\n", keep_states ? "true" : "false");
  if (!keep_states) text += "vtk_interval = 0\n";
  return text + extra + "\n[[dfn]]\n" + dfn_entry;
}

Config model_config(const std::string& base_text, const std::string& layer,
                    const fs::path& folder) {
  const std::string text =
      merge_toml_layers({{base_text, "base_config.toml"}, {layer, "model layer"}});
  return parse_config(text, (folder / "config.toml").string());
}

void refuse_fractures(const std::string& base_text, StudyKind kind) {
  if (toml_has_key(base_text, "dfn"))
    throw Error(fmt::format(
        "study {}: the configuration has [[dfn]] entries, but the study places the fractures "
        "itself; remove them from the --config file",
        name_of(kind)));
}

void plan_crack_models(StudyPlan& plan, const StudySettings& s, const std::string& base_text) {
  const auto lengths = s.lengths.empty() ? preset_lengths(plan.kind, plan.quick) : s.lengths;
  const auto dips = s.dips.empty() ? preset_dips(plan.kind, plan.quick) : s.dips;
  const double side = std::min(plan.base.sample.width, plan.base.sample.height);
  for (double length : lengths)
    if (!(length > 0.0) || !(length <= side))
      throw Error(
          fmt::format("--lengths: expected crack lengths (m) in (0, {:g}] (the sample's smaller "
                      "side), got {:g}",
                      side, length));
  for (double dip : dips)
    if (!(dip >= -90.0 && dip <= 180.0))
      throw Error(
          fmt::format("--angles: expected dip angles in degrees within [-90, 180], got {:g}", dip));
  std::vector<std::string> arrangements{"single"};
  if (plan.kind == StudyKind::double_crack) {
    arrangements.clear();
    const std::vector<DoubleArrangement> all{
        DoubleArrangement::distant, DoubleArrangement::collinear, DoubleArrangement::stacked};
    for (DoubleArrangement a : s.arrangements.empty() ? all : s.arrangements)
      arrangements.push_back(to_string(a));
  }
  for (const std::string& arrangement : arrangements)
    for (double length : lengths)
      for (double dip : dips) {
        StudyModel m;
        m.arrangement = arrangement;
        m.length = length;
        m.dip_deg = dip;
        m.name = fmt::format("{}_L{}_dip{:g}", arrangement, millimetres(length), dip);
        m.folder = plan.dir / "models" / m.name;
        std::string entry =
            arrangement == "single"
                ? fmt::format("kind = \"single\"\nlength = {}\ndip = {}\n", length, dip)
                : fmt::format("kind = \"double\"\narrangement = \"{}\"\nlength = {}\ndip = {}\n",
                              arrangement, length, dip);
        m.config = model_config(base_text, model_layer(s.keep_states, entry), m.folder);
        plan.models.push_back(std::move(m));
      }
}

void plan_case_model(StudyPlan& plan, const StudySettings& s, const std::string& base_text) {
  StudyModel m;
  m.arrangement = name_of(plan.kind);
  m.name = plan.kind == StudyKind::case_1 ? "case1" : "case2";
  m.folder = plan.dir / "models" / m.name;
  std::string extra;
  if (plan.kind == StudyKind::case_1) {
    if (plan.base.sample.shape != SampleParams::Shape::rectangle)
      throw Error("study case-1: the sample must be a rectangle (sample.shape = \"rectangle\")");
    plan.case_input = prepare_case_1(s.case_1, plan.base.sample.width, plan.dir);
    extra = fmt::format("\n[sample]\nheight = {}\n", plan.case_input.sample_height);
  } else {
    if (plan.base.sample.shape != SampleParams::Shape::disc)
      throw Error("study case-2: the sample must be a disc (sample.shape = \"disc\")");
    plan.case_input = prepare_case_2(s.case_2, plan.base.sample.diameter, plan.dir);
  }
  // The path as a TOML literal string: no escapes to worry about.
  const std::string entry = fmt::format("kind = \"file\"\npath = '{}'\nformat = \"csv\"\n",
                                        plan.case_input.dfn_file.string());
  m.config = model_config(base_text, model_layer(s.keep_states, entry, extra), m.folder);
  plan.models.push_back(std::move(m));
}

}  // namespace

std::vector<double> preset_lengths(StudyKind kind, bool quick) {
  if (kind == StudyKind::double_crack && quick) return {0.015};
  return quick ? std::vector<double>{0.015, 0.025} : std::vector<double>{0.02, 0.03, 0.04, 0.05};
}

std::vector<double> preset_dips(StudyKind kind, bool quick) {
  if (kind == StudyKind::double_crack && quick) return {0.0};
  return quick ? std::vector<double>{0.0, 30.0} : std::vector<double>{0.0, 15.0, 30.0, 45.0};
}

StudyPlan plan_study(StudyKind kind, const StudySettings& settings, const fs::path& dir) {
  StudyPlan plan;
  plan.kind = kind;
  plan.quick = settings.quick;
  plan.dir = dir;
  fs::create_directories(dir);
  std::vector<TomlLayer> layers{
      {study_preset(kind, settings.quick), fmt::format("{} preset", name_of(kind))}};
  layers.insert(layers.end(), settings.overrides.begin(), settings.overrides.end());
  const std::string base_text = merge_toml_layers(layers);
  refuse_fractures(base_text, kind);
  const fs::path base_path = dir / "base_config.toml";
  write_text_file(base_path, base_text);
  plan.base = parse_config(base_text, base_path.string());
  if (plan.base.measure.window_ratios.size() < 2)
    throw Error(fmt::format("{}: measure.window_ratios: a study sweeps at least two window sizes",
                            base_path.string()));
  if (plan.base.stages.empty())
    throw Error(
        fmt::format("{}: a study measures at its [[stage]]s; none is given", base_path.string()));
  for (const StageParams& st : plan.base.stages) plan.stage_names.push_back(st.name);
  if (kind == StudyKind::single_crack || kind == StudyKind::double_crack) {
    plan_crack_models(plan, settings, base_text);
  } else {
    plan_case_model(plan, settings, base_text);
  }
  return plan;
}

}  // namespace demdfn
