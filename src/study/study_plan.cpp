#include "study/study_plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "config/dfn_sections.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

std::string millimetres(double metres) {
  return fmt::format("{:g}", std::round(metres * 1e4) / 10.0);
}

// A model's config: the base, lean output unless asked otherwise, and its fractures.
Config model_config(const Config& base, bool keep_states, DfnSpec fractures,
                    const fs::path& folder) {
  Config c = base;
  c.source = (folder / "config.toml").string();
  c.output.state_files = keep_states;
  if (!keep_states) c.output.vtk_interval = 0;
  fractures.source = c.source;
  fractures.key = "dfn[0]";
  c.dfn = {std::move(fractures)};
  validate_config(c, c.source);
  return c;
}

void refuse_fractures(const std::vector<ConfigLayer>& layers, StudyKind kind) {
  for (const ConfigLayer& layer : layers)
    if (layer.has_table("dfn"))
      throw Error(fmt::format(
          "study {}: {} has [[dfn]] entries, but the study places the fractures itself; remove "
          "them",
          name_of(kind), layer.source));
}

// Each value names its own models and their folders ("L20", "dip30", "distant"): two values
// of one name would run into one folder.
template <class T, class Name>
void require_distinct(const std::vector<T>& values, std::string_view option, Name name) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (name(values[i]) == name(values[j]))
        throw Error(
            fmt::format("{}: values {} and {} both name the models '{}'; expected distinct values",
                        option, j + 1, i + 1, name(values[i])));
}

void plan_crack_models(StudyPlan& plan, const StudySettings& s) {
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
  require_distinct(lengths, "--lengths", [](double l) { return "L" + millimetres(l); });
  require_distinct(dips, "--angles", [](double d) { return fmt::format("dip{:g}", d); });
  std::vector<std::string> arrangements{"single"};
  if (plan.kind == StudyKind::double_crack) {
    arrangements.clear();
    const std::vector<DoubleArrangement> all{
        DoubleArrangement::distant, DoubleArrangement::collinear, DoubleArrangement::stacked};
    for (DoubleArrangement a : s.arrangements.empty() ? all : s.arrangements)
      arrangements.push_back(to_string(a));
    require_distinct(arrangements, "--arrangements", [](const std::string& a) { return a; });
  }
  const std::size_t realisations = std::max<std::size_t>(1, s.realisations);
  if (realisations > 1 && plan.base.packing.kind != PackingParams::Kind::polydisperse)
    throw Error(fmt::format(
        "--realisations {}: a {} packing is the same for every seed; realisations need a random "
        "packing (--packing polydisperse)",
        realisations,
        plan.base.packing.kind == PackingParams::Kind::square ? "square" : "hexagonal"));
  for (const std::string& arrangement : arrangements)
    for (double length : lengths)
      for (double dip : dips)
        for (std::size_t k = 0; k < realisations; ++k) {
          StudyModel m;
          m.arrangement = arrangement;
          m.length = length;
          m.dip_deg = dip;
          m.group = fmt::format("{}_L{}_dip{:g}", arrangement, millimetres(length), dip);
          m.realisation = k;
          m.name = realisations > 1 ? fmt::format("{}_r{}", m.group, k) : m.group;
          m.folder = plan.dir / "models" / m.name;
          DfnSpec entry;
          if (arrangement == "single") {
            entry.kind = DfnSpec::Kind::single;
            entry.single.length = length;
            entry.single.dip_deg = dip;
          } else {
            entry.kind = DfnSpec::Kind::double_cracks;
            entry.double_cracks.arrangement = parse_double_arrangement(arrangement);
            entry.double_cracks.length = length;
            entry.double_cracks.dip_deg = dip;
          }
          Config base = plan.base;
          if (realisations > 1) base.packing.seed = plan.base.packing.seed + k;
          m.config = model_config(base, s.keep_states, entry, m.folder);
          plan.models.push_back(std::move(m));
        }
}

void plan_case_model(StudyPlan& plan, const StudySettings& s) {
  StudyModel m;
  m.arrangement = name_of(plan.kind);
  m.name = m.group = plan.kind == StudyKind::case_1 ? "case1" : "case2";
  m.folder = plan.dir / "models" / m.name;
  Config base = plan.base;
  if (plan.kind == StudyKind::case_1) {
    if (plan.base.sample.shape != SampleParams::Shape::rectangle)
      throw Error("study case-1: the sample must be a rectangle (sample.shape = \"rectangle\")");
    plan.case_input = prepare_case_1(s.case_1, plan.base.sample.width, plan.dir);
    base.sample.height = plan.case_input.sample_height;
  } else {
    if (plan.base.sample.shape != SampleParams::Shape::disc)
      throw Error("study case-2: the sample must be a disc (sample.shape = \"disc\")");
    plan.case_input = prepare_case_2(s.case_2, plan.base.sample.diameter, plan.dir);
  }
  DfnSpec entry;
  entry.kind = DfnSpec::Kind::file;
  entry.file.path = config_path(plan.case_input.dfn_file.string(), "");
  entry.file.format = FractureFormat::csv;
  m.config = model_config(base, s.keep_states, entry, m.folder);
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
  refuse_fractures(settings.overrides, kind);
  const fs::path base_path = dir / "base_config.toml";
  plan.base = study_preset(kind, settings.quick);
  plan.base.source = base_path.string();
  KeyLocations locations;
  apply_layers(plan.base, settings.overrides, &locations);
  validate_config(plan.base, KeyChecker(base_path.string(), &locations));
  write_text_file(base_path, to_toml(plan.base));
  if (plan.base.measure.window_ratios.size() < 2)
    throw Error(fmt::format("{}: measure.window_ratios: a study sweeps at least two window sizes",
                            base_path.string()));
  if (plan.base.stages.empty())
    throw Error(
        fmt::format("{}: a study measures at its [[stage]]s; none is given", base_path.string()));
  for (const StageParams& st : plan.base.stages) plan.stage_names.push_back(st.name);
  if (kind == StudyKind::single_crack || kind == StudyKind::double_crack) {
    plan_crack_models(plan, settings);
  } else {
    plan_case_model(plan, settings);
  }
  return plan;
}

}  // namespace demdfn
