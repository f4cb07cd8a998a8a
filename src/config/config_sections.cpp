// The descriptor table of every section of a run configuration (descriptor.hpp), and the list
// of sections in file order. A key's default is its member's default in the stage's parameter
// struct; its domain is stated here once and checked by the validator on every Config.
//
// Adding a key: add the member to its parameter struct (with its default) and one line to the
// section's table below; the parser, validator, writer and docs/config.md (regenerated with
// `demdfn docs config`) follow. Rules between keys go to config_rules.cpp.
#include <fmt/format.h>

#include <memory>

#include "config/config_schema.hpp"
#include "config/dfn_sections.hpp"
#include "config/keys.hpp"
#include "config/section_io.hpp"
#include "core/resources.hpp"
#include "core/step_limits.hpp"

namespace demdfn {
namespace {

using D = NumberDomain;

// The four stiffness keys of [material.contact] and [material.bond] (two forms: modulus and
// ratio, or the stiffnesses directly).
template <class S>
void add_stiffness_keys(std::vector<Key<S>>& keys, std::string modulus_note,
                        std::string modulus_doc, std::string direct_unit, std::string direct_what,
                        std::string direct_doc) {
  auto stiffness = [](auto& s) -> auto& {
    return s.stiffness;
  };
  keys.push_back(optional_number_key<S>(
      "modulus", [stiffness](auto& s) -> auto& { return stiffness(s).modulus; }, D::positive(),
      {.unit = "Pa",
       .doc = modulus_doc + " (modulus form)",
       .note = modulus_note,
       .what = "Pa",
       .absent = "direct form",
       .absent_comment = "-"}));
  keys.push_back(optional_number_key<S>(
      "stiffness_ratio", [stiffness](auto& s) -> auto& { return stiffness(s).stiffness_ratio; },
      D::positive(),
      {.unit = "",
       .doc = "kn/ks (modulus form)",
       .note = "kn/ks",
       .what = "kn/ks",
       .absent = "direct form",
       .absent_comment = "-"}));
  keys.push_back(optional_number_key<S>(
      "normal_stiffness", [stiffness](auto& s) -> auto& { return stiffness(s).normal; },
      D::positive(),
      {.unit = direct_unit,
       .doc = direct_doc + "direct form",
       .note = direct_unit,
       .what = direct_what,
       .absent = "modulus form",
       .absent_comment = "-"}));
  keys.push_back(optional_number_key<S>(
      "shear_stiffness", [stiffness](auto& s) -> auto& { return stiffness(s).shear; },
      D::positive(),
      {.unit = direct_unit,
       .doc = direct_doc + "direct form",
       .note = direct_unit,
       .what = direct_what,
       .absent = "modulus form",
       .absent_comment = "-"}));
}

// Reading keeps the modulus form's default for the half not given; the direct form replaces
// the modulus form entirely (mixing the forms is the validator's to reject).
void finish_stiffness(StiffnessInput& s, const std::vector<std::string>& given) {
  auto has = [&](std::string_view k) {
    return std::find(given.begin(), given.end(), k) != given.end();
  };
  if (!has("normal_stiffness") && !has("shear_stiffness")) return;
  if (!has("modulus")) s.modulus.reset();
  if (!has("stiffness_ratio")) s.stiffness_ratio.reset();
}

Section<SampleParams> sample_section() {
  using S = SampleParams;
  Section<S> sec{"sample"};
  sec.doc =
      "The sample occupies `[0, width] × [0, height]`; a disc sample is centred at "
      "`(diameter/2, diameter/2)`. `width`/`height` are used by a rectangle and `diameter` by a "
      "disc; the unused ones are kept (the resolved config states every key) but only checked "
      "for being positive. The sample must hold at least one particle: `width`, `height` "
      "(rectangle) or `diameter` (disc) >= 2 r_max.";
  sec.keys = {
      choice_key<S>("shape", &S::shape, std::vector{S::Shape::rectangle, S::Shape::disc},
                    [](S::Shape v) { return name_of(v); }, {}),
      number_key<S>("width", &S::width, D::positive(),
                    {.unit = "m", .doc = "rectangle", .note = "m (rectangle)"}),
      number_key<S>("height", &S::height, D::positive(),
                    {.unit = "m", .doc = "rectangle", .note = "m (rectangle)"}),
      number_key<S>("diameter", &S::diameter, D::positive(),
                    {.unit = "m", .doc = "disc", .note = "m (disc)"}),
      number_key<S>(
          "thickness", &S::thickness, D::positive(),
          {.unit = "m", .doc = "out-of-plane thickness t (PFC2D's default is 1 m)", .note = "m"}),
  };
  return sec;
}

Section<PackingParams> packing_section() {
  using S = PackingParams;
  Section<S> sec{"packing"};
  sec.doc =
      "Polydisperse radii are uniform in [r_min, r_max] with mean `radius` = r̄, so "
      "r_max = 2 q r̄ / (1 + q) for q = `radius_ratio`.";
  sec.keys = {
      choice_key<S>("type", &S::kind,
                    std::vector{S::Kind::hexagonal, S::Kind::square, S::Kind::polydisperse},
                    [](S::Kind v) { return name_of(v); }, {}),
      number_key<S>("radius", &S::radius, D::positive(),
                    {.unit = "m",
                     .doc = "polydisperse: the mean radius",
                     .note = "m (polydisperse: mean radius)"}),
      number_key<S>("radius_ratio", &S::radius_ratio, D::at_least(1.0),
                    {.unit = "",
                     .doc = "r_max / r_min, polydisperse only",
                     .note = "r_max/r_min (polydisperse)",
                     .what = "r_max/r_min"}),
      count_key<S>("seed", &S::seed,
                   {.doc = "polydisperse placement", .note = "polydisperse placement"}),
      number_key<S>("bond_gap_tolerance", &S::bond_gap_tolerance, D::non_negative(),
                    {.unit = "fraction of the mean radius",
                     .doc = "a bond is made between particles whose gap is below it",
                     .note = "fraction of the mean radius"}),
  };
  return sec;
}

Section<MaterialParams> material_section() {
  using S = MaterialParams;
  Section<S> sec{"material"};
  sec.subtables = {"contact", "bond", "joint"};
  sec.keys = {
      number_key<S>("density", &S::density, D::positive(), {.unit = "kg/m^3", .note = "kg/m^3"})};
  return sec;
}

Section<ContactParams> contact_section() {
  using S = ContactParams;
  Section<S> sec{"material.contact"};
  sec.title = "(unbonded contacts)";
  sec.doc =
      "`[material.contact]` and `[material.bond]` each take their stiffness in **one** of two "
      "forms: the **modulus form**, `modulus` (an effective modulus, Pa) and `stiffness_ratio` "
      "(kn/ks), the \"deformability method\": kn = E·A/L with A = 2 r̄ t and L = r_i + r_j; or "
      "the **direct form**, `normal_stiffness` and `shear_stiffness`, both required together. "
      "Giving keys of both forms is an error. When only one of `modulus` / `stiffness_ratio` "
      "is given, the other keeps its default; the resolved config always states one form "
      "whole. Disk–disk `kn = E*·2 r_min t/(r_i + r_j)`, disk–wall `kn = E*·2t`.";
  add_stiffness_keys(sec.keys, "E*, Pa", "E*", "N/m", "N/m", "");
  sec.keys.push_back(number_key<S>("friction", &S::friction, D::non_negative(),
                                   {.unit = "",
                                    .doc = "Coulomb coefficient μ",
                                    .note = "Coulomb coefficient",
                                    .what = "Coulomb coefficient"}));
  sec.finish = [](S& c, const std::vector<std::string>& given, KeyReader&) {
    finish_stiffness(c.stiffness, given);
  };
  return sec;
}

Section<BondParams> bond_section() {
  using S = BondParams;
  Section<S> sec{"material.bond"};
  sec.title = "(linear parallel bonds)";
  sec.doc = "Stiffness in one of the two forms of `[material.contact]`; kn = E_c·A/L per bond.";
  sec.keys.push_back(
      bool_key<S>("enabled", &S::enabled, {.doc = "`false`: no bonds (a granular sample)"}));
  add_stiffness_keys(sec.keys, "E_c, Pa", "E_c", "Pa/m (per unit area)", "Pa/m",
                     "per unit bond area ");
  sec.keys.push_back(number_key<S>("tensile_strength", &S::tensile_strength, D::positive(),
                                   {.unit = "Pa", .doc = "σ_c", .note = "Pa"}));
  sec.keys.push_back(
      number_key<S>("cohesion", &S::cohesion, D::positive(),
                    {.unit = "Pa", .doc = "c in τ_c = c + σ_n tan φ", .note = "Pa"}));
  sec.keys.push_back(number_key<S>("friction_angle", &S::friction_angle_deg,
                                   D::range(0.0, 90.0, false, false),
                                   {.unit = "degrees", .doc = "φ", .note = "degrees"}));
  sec.keys.push_back(number_key<S>("radius_multiplier", &S::radius_multiplier,
                                   D::range(0.0, 1.0, true, true),
                                   {.unit = "",
                                    .doc = "λ: bond radius = λ · min(r_i, r_j)",
                                    .note = "bond radius / min(r_i, r_j)",
                                    .what = "bond radius / min(r_i, r_j)"}));
  sec.keys.push_back(
      choice_key<S>("strength_scatter", &S::strength_scatter,
                    std::vector{S::Scatter::none, S::Scatter::weibull, S::Scatter::normal},
                    [](S::Scatter v) { return name_of(v); }, {}));
  sec.keys.push_back(number_key<S>(
      "weibull_modulus", &S::weibull_modulus, D::positive(),
      {.unit = "", .doc = "Weibull shape (the mean strength is kept)", .what = "Weibull shape"}));
  sec.keys.push_back(number_key<S>("coefficient_of_variation", &S::coefficient_of_variation,
                                   D::non_negative(),
                                   {.unit = "",
                                    .doc = "normal scatter: sd / mean (truncated at 0)",
                                    .note = "normal scatter: sd/mean",
                                    .what = "sd/mean"}));
  sec.keys.push_back(count_key<S>("scatter_seed", &S::scatter_seed, {}));
  sec.finish = [](S& b, const std::vector<std::string>& given, KeyReader&) {
    finish_stiffness(b.stiffness, given);
  };
  return sec;
}

Section<JointParams> joint_section() {
  using S = JointParams;
  Section<S> sec{"material.joint"};
  sec.title = "(contacts of joint pairs)";
  sec.doc =
      "The contacts of the disk pairs whose link a fracture removed. The smooth joint is "
      "unbonded: it carries no tension and has no cohesion (`docs/dfn.md`, *Joint contact "
      "laws*). A time step computed automatically accounts for joint contacts present when it "
      "is computed.";
  sec.keys = {
      choice_key<S>("model", &S::law, std::vector{S::Law::frictional, S::Law::smooth},
                    [](S::Law v) { return name_of(v); },
                    {.doc = "`\"frictional\"`: the linear contact law along the centre line, "
                            "with the joint's own friction; `\"smooth\"`: forces in the frame of "
                            "the fracture plane, so that the disks slide along it",
                     .note = "+ (smooth joint along the fracture plane)"}),
      number_key<S>("friction", &S::friction, D::non_negative(),
                    {.unit = "",
                     .doc = "Coulomb coefficient of the contacts of joint pairs",
                     .note = "Coulomb coefficient of joint contacts",
                     .what = "Coulomb coefficient"}),
      optional_number_key<S>(
          "normal_stiffness", &S::normal_stiffness, D::positive(),
          {.unit = "N/m",
           .doc = "with `shear_stiffness`: the stiffness of every joint contact",
           .note = "N/m",
           .absent = "each joint contact takes its pair's contact stiffness",
           .absent_comment =
               "normal_stiffness, shear_stiffness absent: the contact stiffness of each pair"}),
      optional_number_key<S>("shear_stiffness", &S::shear_stiffness, D::positive(),
                             {.unit = "N/m",
                              .doc = "with `normal_stiffness`",
                              .note = "N/m",
                              .absent = "as `normal_stiffness`",
                              .absent_comment = "-"}),
      number_key<S>("dilation_deg", &S::dilation_deg, D::range(0.0, 90.0, false, false),
                    {.unit = "degrees",
                     .doc = "smooth joint only: slip opens the joint by slip·tan ψ",
                     .note = "degrees (smooth joint)"}),
  };
  return sec;
}

Section<WallParams> wall_section() {
  using S = WallParams;
  Section<S> sec{"wall", true};
  sec.title = "(zero or more)";
  sec.doc =
      "Rigid straight walls (platens) moving at a prescribed velocity; the wall pushes disks on "
      "both sides. One `[[wall]]` block per wall, in order; a single `[wall]` table is an "
      "error.";
  Key<S> name = string_key<S>("name", &S::name, {.doc = "non-empty, unique among walls"});
  name.default_doc = "`\"wall<i>\"` (i: the index from 0)";
  Key<S> p1 = point_key<S>("p1", &S::p1, {.unit = "m", .doc = "first end point", .note = "m"});
  p1.required = true;
  p1.required_what = "first end point [x, y], m";
  Key<S> p2 = point_key<S>(
      "p2", &S::p2, {.unit = "m", .doc = "second end point; must differ from `p1`", .note = "m"});
  p2.required = true;
  p2.required_what = "second end point [x, y], m";
  sec.keys = {name, p1, p2, point_key<S>("velocity", &S::velocity, {.unit = "m/s", .note = "m/s"}),
              number_key<S>("friction", &S::friction, D::non_negative(),
                            {.unit = "",
                             .doc = "Coulomb coefficient",
                             .note = "Coulomb coefficient",
                             .what = "Coulomb coefficient"})};
  sec.init = [](S& w, std::size_t index) { w.name = fmt::format("wall{}", index); };
  return sec;
}

Section<GripParams> grip_section() {
  using S = GripParams;
  Section<S> sec{"grip", true};
  sec.title = "(zero or more)";
  sec.doc =
      "Particles whose centre lies in the band `y_min <= y <= y_max` (and `x_min <= x <= "
      "x_max`) move at the prescribed velocity: the grips of a direct tension test.";
  Key<S> name = string_key<S>("name", &S::name, {.doc = "non-empty, unique among grips"});
  name.default_doc = "`\"grip<i>\"`";
  Key<S> y_min = number_key<S>("y_min", &S::y_min, D::finite(),
                               {.unit = "m", .doc = "< `y_max`", .note = "m"});
  y_min.required = true;
  y_min.required_what = "lower edge of the band, m";
  Key<S> y_max = number_key<S>("y_max", &S::y_max, D::finite(), {.unit = "m", .note = "m"});
  y_max.required = true;
  y_max.required_what = "upper edge of the band, m";
  sec.keys = {
      name,
      number_key<S>("x_min", &S::x_min, D::finite(),
                    {.unit = "m", .doc = "< `x_max`; the default is unbounded", .note = "m"}),
      number_key<S>("x_max", &S::x_max, D::finite(),
                    {.unit = "m", .doc = "the default is unbounded", .note = "m"}),
      y_min,
      y_max,
      point_key<S>("velocity", &S::velocity, {.unit = "m/s", .note = "m/s"}),
      bool_key<S>("lateral_free", &S::lateral_free,
                  {.doc = "`true`: the band prescribes only the y velocity; its disks may "
                          "move sideways and turn"})};
  sec.init = [](S& g, std::size_t index) { g.name = fmt::format("grip{}", index); };
  return sec;
}

Section<SolverParams> solver_section() {
  using S = SolverParams;
  Section<S> sec{"solver"};
  sec.keys = {
      with_max(count_key<S>("steps", &S::steps,
                            {.unit = "steps",
                             .doc = "and disks x steps at most 1e17 particle-steps (about a "
                                    "year on a large machine; `demdfn validate` checks it)"}),
               kMaxSteps),
      number_key<S>("damping", &S::damping, D::range(0.0, 1.0, false, false),
                    {.unit = "",
                     .doc = "local non-viscous damping α",
                     .note = "local damping alpha",
                     .what = "local damping alpha"}),
      number_key<S>("safety", &S::safety, D::range(0.0, 1.0, true, true),
                    {.unit = "",
                     .doc = "fraction of the critical time step",
                     .note = "fraction of the critical time step",
                     .what = "fraction of the critical time step"}),
      optional_number_key<S>("time_step", &S::time_step, D::positive(),
                             {.unit = "s",
                              .doc = "a fixed time step",
                              .note = "s",
                              .absent = "automatic (safety * critical time step)"}),
      number_key<S>("skin", &S::skin, D::positive(),
                    {.unit = "fraction of the mean radius",
                     .doc = "neighbour-list skin",
                     .note = "fraction of the mean radius"}),
      with_max(int32_key<S>("threads", &S::threads,
                            {.doc = "0: the OpenMP default; at most 4 x the machine's cores "
                                    "(see `demdfn run --help`)",
                             .note = "0: OpenMP default"},
                            0, "0: OpenMP default"),
               kThreadBound),
      optional_number_key<S>(
          "memory_limit", &S::memory_limit, D::positive(),
          {.unit = "bytes",
           .doc = "the most memory a model may take, estimated before it is built (`demdfn "
                  "validate` prints the estimate); `--memory-limit` overrides it",
           .note = "bytes",
           .absent = default_memory_limit_text()}),
      bool_key<S>("density_scaling", &S::density_scaling,
                  {.doc = "`true` requires `time_step`: masses are scaled so that `time_step` is "
                          "stable"}),
      with_max(count_key<S>("guard_interval", &S::guard_interval,
                            {.unit = "steps",
                             .doc = "steps between divergence checks",
                             .note = "steps between divergence checks"},
                            1, "steps between divergence checks"),
               kMaxSteps),
  };
  return sec;
}

Section<OutputParams> output_section() {
  using S = OutputParams;
  Section<S> sec{"output"};
  sec.keys = {
      with_max(count_key<S>("vtk_interval", &S::vtk_interval,
                            {.unit = "steps",
                             .doc = "0: first and last frames only",
                             .note = "steps; 0: first and last frame only"}),
               kMaxSteps),
      with_max(
          count_key<S>("progress_interval", &S::progress_interval,
                       {.unit = "steps", .doc = "0: automatic", .note = "steps; 0: automatic"}),
          kMaxSteps),
      bool_key<S>("state_files", &S::state_files,
                  {.doc = "`false`: no particle/bond CSV and VTK files (final, frames, stages) and "
                          "no `checkpoint.bin` left after a finished run; summaries, curves, "
                          "maps and sweeps are still written (the lean folders of `demdfn "
                          "study`)"}),
      with_max(count_key<S>(
                   "aperture_interval", &S::aperture_interval,
                   {.unit = "steps",
                    .doc = "steps between the rows of `fracture_apertures.csv` (runs with "
                           "`[[dfn]]`); 0: `test.record_interval`",
                    .note = "steps between fracture_apertures.csv rows; 0: test.record_interval"}),
               kMaxSteps),
  };
  return sec;
}

// "x" (0 degrees), "y" (90 degrees) or a number of degrees from x.
Key<TestParams> loading_axis_key() {
  using S = TestParams;
  Key<S> k =
      number_key<S>("loading_axis", &S::loading_axis_deg, D::range(0.0, 180.0, false, false),
                    {.unit = "degrees from x",
                     .doc = "or `\"x\"` (0), `\"y\"` (90); lateral-free tension grips need 0 or 90 "
                            "(`docs/lab_tests.md`)",
                     .note = "degrees from x (90: y); TOML also \"x\" | \"y\"",
                     .what = "degrees from x"});
  k.read = [](S& s, const ConfigValue& v, KeyReader& r) {
    if (v.type == ConfigValue::Type::string) {
      if (v.string != "x" && v.string != "y")
        r.fail(v, "loading_axis",
               fmt::format("expected \"x\", \"y\" or an angle in degrees from x, got \"{}\"",
                           v.string));
      s.loading_axis_deg = v.string == "x" ? 0.0 : 90.0;
      return;
    }
    s.loading_axis_deg = r.number(v, "loading_axis");
  };
  return k;
}

Section<TestParams> test_section() {
  using S = TestParams;
  Section<S> sec{"test"};
  sec.title = "— a laboratory test (see `docs/lab_tests.md`)";
  sec.doc =
      "A test adds its own platens or grips, so `[[wall]]` and `[[grip]]` are not allowed with "
      "it; `\"brazilian\"` needs a disc sample, `\"tension\"` and `\"compression\"` a rectangle.";
  const std::string fraction = "fraction of the peak stress";
  sec.keys = {
      choice_key<S>(
          "type", &S::kind,
          std::vector{S::Kind::none, S::Kind::tension, S::Kind::compression, S::Kind::brazilian},
          [](S::Kind v) { return name_of(v); }, {}),
      number_key<S>("strain_rate", &S::strain_rate, D::positive(), {.unit = "1/s", .note = "1/s"}),
      optional_number_key<S>("platen_velocity", &S::platen_velocity, D::positive(),
                             {.unit = "m/s",
                              .doc = "speed of each platen, overrides `strain_rate`",
                              .note = "m/s per platen (overrides strain_rate)",
                              .absent = "from strain_rate"}),
      number_key<S>("platen_friction", &S::platen_friction, D::non_negative(),
                    {.unit = "", .note = "Coulomb coefficient", .what = "Coulomb coefficient"}),
      number_key<S>(
          "grip_thickness", &S::grip_thickness, D::positive(),
          {.unit = "mean particle diameters", .doc = "tension", .note = "mean particle diameters"}),
      bool_key<S>("grip_lateral_free", &S::grip_lateral_free,
                  {.doc = "tension grips prescribe only the axial velocity"}),
      with_max(count_key<S>("equilibration_steps", &S::equilibration_steps,
                            {.unit = "steps", .doc = "rest before loading"}),
               kMaxSteps),
      with_max(count_key<S>("ramp_steps", &S::ramp_steps,
                            {.unit = "steps",
                             .doc = "linear ramp of the loading speed",
                             .note = "loading speed ramped up over these steps"}),
               kMaxSteps),
      number_key<S>("max_strain", &S::max_strain, D::non_negative(),
                    {.unit = "", .doc = "0: no limit", .note = "0: no limit", .what = "strain"}),
      number_key<S>("post_peak_fraction", &S::post_peak_fraction, D::range(0.0, 1.0, false, false),
                    {.unit = "", .doc = "0: no limit", .note = "0: no limit", .what = fraction}),
      with_max(count_key<S>("record_interval", &S::record_interval,
                            {.unit = "steps",
                             .doc = "steps between rows of the stress–strain curve",
                             .note = "steps between curve rows"},
                            1, "steps"),
               kMaxSteps),
      loading_axis_key(),
      number_key<S>(
          "fit_from", &S::fit_from, D::range(0.0, 1.0, false, false),
          {.unit = fraction, .doc = "< `fit_to`: the modulus fit range", .note = fraction}),
      number_key<S>("fit_to", &S::fit_to, D::range(0.0, 1.0, true, true),
                    {.unit = fraction, .note = fraction}),
  };
  return sec;
}

Section<StageParams> stage_section() {
  using S = StageParams;
  Section<S> sec{"stage", true};
  sec.title = "— measurement stages (need a `[test]`)";
  Key<S> name = string_key<S>("name", &S::name, {.doc = "unique; the folder `stages/<name>/`"});
  name.default_doc = "`\"stage<i>\"`";
  Key<S> at = choice_key<S>("at", &S::kind,
                            std::vector{S::Kind::initial, S::Kind::strain, S::Kind::pre_peak,
                                        S::Kind::peak, S::Kind::post_peak, S::Kind::end},
                            [](S::Kind v) { return name_of(v); }, {});
  at.required = true;
  at.required_what = "when to save the state: initial, strain, pre_peak, peak, post_peak or end";
  sec.keys = {name, at,
              number_key<S>("value", &S::value, D::finite(),
                            {.unit = "",
                             .doc = "strain (> 0) for `strain`; fraction of the peak in (0, 1) for "
                                    "`pre_peak`/`post_peak`",
                             .note = "strain, or fraction of the peak"})};
  sec.init = [](S& st, std::size_t index) { st.name = fmt::format("stage{}", index); };
  return sec;
}

Section<MeasureParams> measure_section() {
  using S = MeasureParams;
  Section<S> sec{"measure"};
  sec.title = "— coordination-number measurements at every measurement stage";
  sec.doc =
      "Each stage folder then holds `maps/coordination_rw<ratio>.{csv,png,vti}` (no VTI for a "
      "hexagonal layout) and, with fractures, `window_sweep.{csv,png,json}` and "
      "`window_sweep_draws.csv` (`docs/coordination.md`).";
  std::vector<CountRule> rules;
  for (const std::string& n : count_rule_names()) rules.push_back(*count_rule_from_name(n));
  sec.keys = {
      numbers_key<S>("window_ratios", &S::window_ratios, D::positive(),
                     {.unit = "R_w/2R",
                      .doc = "empty: no measurement; needs a `[test]` with `[[stage]]` tables",
                      .note = "R_w/2R at every stage; empty: no measurement",
                      .what = "R_w / 2R"}),
      numbers_key<S>("map_ratios", &S::map_ratios, D::positive(),
                     {.unit = "R_w/2R",
                      .doc = "the map files (CSV, PNG, VTI) are written for these sizes; empty: "
                             "for every `window_ratios` value",
                      .note = "maps written for these R_w/2R; empty: window_ratios",
                      .what = "R_w / 2R"}),
      choice_key<S>("rule", &S::rule, rules, [](const CountRule& r) { return to_string(r); },
                    {.doc = "the contact counting rule (`docs/coordination.md`)",
                     .note = "contact counting rule"}),
      choice_key<S>("form", &S::form,
                    std::vector{CoordinationForm::itasca, CoordinationForm::thornton},
                    [](CoordinationForm f) { return to_string(f); },
                    {.doc = "Itasca (eq. 2) or Thornton (eq. 1)"}),
      number_key<S>("spacing_factor", &S::spacing_factor, D::positive(),
                    {.unit = "",
                     .doc = "window spacing / R_w",
                     .note = "window spacing / R_w",
                     .what = "window spacing / R_w"}),
      number_key<S>("margin", &S::margin, D::non_negative(),
                    {.unit = "mean particle diameters",
                     .doc = "windows closer to the sample boundary are flagged as cut",
                     .note = "mean particle diameters kept from the boundary"}),
      bool_key<S>("invert", &S::invert,
                  {.doc = "with fractures: invert each map and sweep the window sizes"}),
      choice_key<S>("extraction", &S::extraction,
                    std::vector{S::Extraction::components, S::Extraction::skeleton},
                    [](S::Extraction e) { return name_of(e); },
                    {.doc = "8-connected cracked windows, or skeleton branches joined through "
                            "junctions (for crossed and bent cracks)"}),
      number_key<S>("tolerance", &S::tolerance, D::non_negative(),
                    {.unit = "",
                     .doc = "the optimal-window tolerance criterion",
                     .note = "optimal-window criterion",
                     .what = "relative length error"}),
      count_key<S>("grid_phases", &S::grid_phases,
                   {.doc = "1 to 4096: grids per window size in the sweep, shifted by "
                           "sub-spacing offsets; the error is their mean (1: the centred grid "
                           "alone)",
                    .note = "grids per window size; the error is their mean"}),
      choice_key<S>("layout", &S::layout, std::vector{S::Layout::square, S::Layout::hexagonal},
                    [](S::Layout l) { return name_of(l); },
                    {.doc = "window centres; skeleton extraction needs `\"square\"`"}),
      choice_key<S>("length_estimator", &S::length_estimator,
                    std::vector{S::LengthEstimator::deficit_profile, S::LengthEstimator::extent,
                                S::LengthEstimator::centres},
                    [](S::LengthEstimator e) { return name_of(e); },
                    {.doc = "`\"deficit-profile\"`: ends from the deficit profile along each "
                            "crack; `\"extent\"`: the cells' extent plus one spacing (earlier "
                            "versions); `\"centres\"`: the extent alone"}),
  };
  return sec;
}

// ---- the sections as one list -------------------------------------------------------------

// The table at a dotted path under the root, or null; a value there that is not a table is an
// error.
const ConfigValue* table_at(const KeyReader& root, const std::string& path) {
  const ConfigValue* node = root.table();
  std::string walked;
  std::size_t from = 0;
  while (node != nullptr && from <= path.size()) {
    const std::size_t dot = path.find('.', from);
    const std::string part =
        path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const ConfigValue* child = node->find(part);
    const std::string full = walked.empty() ? part : walked + "." + part;
    if (child != nullptr && !child->is_table())
      fail_config(root.source(), child->at, full,
                  fmt::format("expected a table [{}], got {}", full, describe(*child)));
    node = child;
    walked = full;
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return node;
}

template <class S, class A>
ConfigSection table_section(Section<S> section, A access) {
  ConfigSection cs;
  const Config defaults{};
  cs.info = describe_section(section, std::invoke(access, defaults));
  auto shared = std::make_shared<const Section<S>>(std::move(section));
  cs.read = [shared, access](Config& c, const KeyReader& root) {
    const ConfigValue* table = table_at(root, shared->path);
    if (table != nullptr)
      read_section(*shared, root.nested(table, shared->path), std::invoke(access, c));
  };
  cs.write = [shared, access](const Config& c, ConfigText& w) {
    w.header(fmt::format("[{}]", shared->path));
    write_section(*shared, std::invoke(access, c), w);
  };
  cs.check = [shared, access](const Config& c, const KeyChecker& k) {
    check_section(*shared, std::invoke(access, c), shared->path, k);
  };
  return cs;
}

template <class S, class A>
ConfigSection array_section(Section<S> section, A access) {
  ConfigSection cs;
  S first{};
  if (section.init) section.init(first, 0);
  cs.info = describe_section(section, first);
  auto shared = std::make_shared<const Section<S>>(std::move(section));
  cs.read = [shared, access](Config& c, const KeyReader& root) {
    const ConfigValue* node = root.table() ? root.table()->find(shared->path) : nullptr;
    if (node == nullptr) return;
    if (!node->is_array_of_tables())
      root.fail(*node, shared->path,
                fmt::format("expected an array of tables (one [[{}]] block each), got {}",
                            shared->path, node->is_table() ? "a single table" : describe(*node)));
    std::vector<S> entries;
    for (std::size_t i = 0; i < node->items.size(); ++i) {
      S s{};
      if (shared->init) shared->init(s, i);
      read_section(*shared, root.nested(&node->items[i], fmt::format("{}[{}]", shared->path, i)),
                   s);
      entries.push_back(std::move(s));
    }
    std::invoke(access, c) = std::move(entries);
  };
  cs.write = [shared, access](const Config& c, ConfigText& w) {
    for (const S& s : std::invoke(access, c)) {
      w.header(fmt::format("[[{}]]", shared->path));
      write_section(*shared, s, w);
    }
  };
  cs.check = [shared, access](const Config& c, const KeyChecker& k) {
    const auto& entries = std::invoke(access, c);
    for (std::size_t i = 0; i < entries.size(); ++i)
      check_section(*shared, entries[i], fmt::format("{}[{}]", shared->path, i), k);
  };
  return cs;
}

std::vector<ConfigSection> make_sections() {
  std::vector<ConfigSection> all;
  all.push_back(table_section(
      sample_section(), [](auto& c) -> auto& { return c.sample; }));
  all.push_back(table_section(
      packing_section(), [](auto& c) -> auto& { return c.packing; }));
  all.push_back(table_section(
      material_section(), [](auto& c) -> auto& { return c.material; }));
  all.push_back(table_section(
      contact_section(), [](auto& c) -> auto& { return c.material.contact; }));
  all.push_back(table_section(
      bond_section(), [](auto& c) -> auto& { return c.material.bond; }));
  all.push_back(table_section(
      joint_section(), [](auto& c) -> auto& { return c.material.joint; }));
  all.push_back(array_section(
      wall_section(), [](auto& c) -> auto& { return c.walls; }));
  all.push_back(array_section(
      grip_section(), [](auto& c) -> auto& { return c.grips; }));
  all.push_back(table_section(
      solver_section(), [](auto& c) -> auto& { return c.solver; }));
  all.push_back(table_section(
      output_section(), [](auto& c) -> auto& { return c.output; }));
  all.push_back(table_section(
      test_section(), [](auto& c) -> auto& { return c.test; }));
  all.push_back(array_section(
      stage_section(), [](auto& c) -> auto& { return c.stages; }));
  all.push_back(table_section(
      measure_section(), [](auto& c) -> auto& { return c.measure; }));
  all.push_back(array_section(
      dfn_entry_section(), [](auto& c) -> auto& { return c.dfn; }));
  for (SectionInfo& info : dfn_nested_schema()) {  // read and written by the entry's keys
    ConfigSection nested;
    nested.info = std::move(info);
    nested.read = [](Config&, const KeyReader&) {};
    nested.write = [](const Config&, ConfigText&) {};
    nested.check = [](const Config&, const KeyChecker&) {};
    all.push_back(std::move(nested));
  }
  return all;
}

}  // namespace

const std::vector<ConfigSection>& config_sections() {
  static const std::vector<ConfigSection> sections = make_sections();
  return sections;
}

const std::vector<std::string>& config_tables() {
  static const std::vector<std::string> tables = [] {
    std::vector<std::string> names;
    for (const ConfigSection& s : config_sections()) {
      const std::string top = s.info.path.substr(0, s.info.path.find('.'));
      if (std::find(names.begin(), names.end(), top) == names.end()) names.push_back(top);
    }
    return names;
  }();
  return tables;
}

const std::vector<SectionInfo>& config_schema() {
  static const std::vector<SectionInfo> schema = [] {
    std::vector<SectionInfo> infos;
    for (const ConfigSection& s : config_sections()) infos.push_back(s.info);
    return infos;
  }();
  return schema;
}

}  // namespace demdfn
