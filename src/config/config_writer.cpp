// The resolved configuration as TOML. Written by hand rather than through toml++ so that the
// file keeps the schema's order and carries each key's unit as a comment. Floats are written
// in their shortest form that reads back to the same double, so the round trip is exact.
#include "config/config_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

namespace demdfn {

namespace {

std::string toml_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);  // shortest round-trip form
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string toml_point(Vec2 p) {
  return fmt::format("[{}, {}]", toml_float(p.x), toml_float(p.y));
}

class Writer {
 public:
  void header(std::string_view line) { text_ += fmt::format("\n{}\n", line); }
  void comment(std::string_view line) { text_ += fmt::format("# {}\n", line); }
  // A block of TOML written by another formatter (a [[dfn]] entry), on its own lines.
  void raw(std::string_view block) { text_ += fmt::format("\n{}\n", block); }
  void key(std::string_view name, const std::string& value, std::string_view note = {}) {
    std::string line = fmt::format("{} = {}", name, value);
    if (!note.empty()) line = fmt::format("{:<36} # {}", line, note);
    text_ += line + "\n";
  }
  void number(std::string_view name, double v, std::string_view note = {}) {
    key(name, toml_float(v), note);
  }
  void integer(std::string_view name, std::uint64_t v, std::string_view note = {}) {
    key(name, fmt::format("{}", v), note);
  }
  void boolean(std::string_view name, bool v, std::string_view note = {}) {
    key(name, v ? "true" : "false", note);
  }
  void name(std::string_view key_name, std::string_view v, std::string_view note = {}) {
    key(key_name, toml_string(v), note);
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

void write_stiffness(Writer& w, const StiffnessInput& s, std::string_view modulus_note,
                     std::string_view direct_unit) {
  if (s.modulus) w.number("modulus", *s.modulus, modulus_note);
  if (s.stiffness_ratio) w.number("stiffness_ratio", *s.stiffness_ratio, "kn/ks");
  const std::string unit(direct_unit);
  if (s.normal) w.number("normal_stiffness", *s.normal, unit);
  if (s.shear) w.number("shear_stiffness", *s.shear, unit);
}

}  // namespace

std::string to_toml(const Config& c) {
  Writer w;
  w.comment("demdfn run configuration, resolved: every key with its value, defaults filled in.");
  if (!c.source.empty()) {
    std::string source = c.source;
    for (char& ch : source) {
      if (ch == '\n' || ch == '\r') ch = ' ';
    }
    w.comment(fmt::format("Read from: {}", source));
  }
  w.comment("SI units throughout; the schema is documented in docs/config.md.");

  w.header("[sample]");
  w.name("shape", name_of(c.sample.shape), "\"rectangle\" | \"disc\"");
  w.number("width", c.sample.width, "m (rectangle)");
  w.number("height", c.sample.height, "m (rectangle)");
  w.number("diameter", c.sample.diameter, "m (disc)");
  w.number("thickness", c.sample.thickness, "m");

  w.header("[packing]");
  w.name("type", name_of(c.packing.kind), "\"hexagonal\" | \"square\" | \"polydisperse\"");
  w.number("radius", c.packing.radius, "m (polydisperse: mean radius)");
  w.number("radius_ratio", c.packing.radius_ratio, "r_max/r_min (polydisperse)");
  w.integer("seed", c.packing.seed, "polydisperse placement");
  w.number("bond_gap_tolerance", c.packing.bond_gap_tolerance, "fraction of the mean radius");

  w.header("[material]");
  w.number("density", c.material.density, "kg/m^3");

  w.header("[material.contact]");
  write_stiffness(w, c.material.contact.stiffness, "E*, Pa", "N/m");
  w.number("friction", c.material.contact.friction, "Coulomb coefficient");

  const BondParams& b = c.material.bond;
  w.header("[material.bond]");
  w.boolean("enabled", b.enabled);
  write_stiffness(w, b.stiffness, "E_c, Pa", "Pa/m (per unit area)");
  w.number("tensile_strength", b.tensile_strength, "Pa");
  w.number("cohesion", b.cohesion, "Pa");
  w.number("friction_angle", b.friction_angle_deg, "degrees");
  w.number("radius_multiplier", b.radius_multiplier, "bond radius / min(r_i, r_j)");
  w.name("strength_scatter", name_of(b.strength_scatter), "\"none\" | \"weibull\" | \"normal\"");
  w.number("weibull_modulus", b.weibull_modulus);
  w.number("coefficient_of_variation", b.coefficient_of_variation, "normal scatter: sd/mean");
  w.integer("scatter_seed", b.scatter_seed);

  w.header("[material.joint]");
  const JointParams& joint = c.material.joint;
  w.name("model", name_of(joint.law),
         "\"frictional\" | \"smooth\" (smooth joint along the fracture plane)");
  w.number("friction", joint.friction, "Coulomb coefficient of joint contacts");
  if (joint.normal_stiffness) w.number("normal_stiffness", *joint.normal_stiffness, "N/m");
  if (joint.shear_stiffness) w.number("shear_stiffness", *joint.shear_stiffness, "N/m");
  if (!joint.normal_stiffness && !joint.shear_stiffness)
    w.comment("normal_stiffness, shear_stiffness absent: the contact stiffness of each pair");
  w.number("dilation_deg", joint.dilation_deg, "degrees (smooth joint)");

  for (const WallParams& wall : c.walls) {
    w.header("[[wall]]");
    w.name("name", wall.name);
    w.key("p1", toml_point(wall.p1), "m");
    w.key("p2", toml_point(wall.p2), "m");
    w.key("velocity", toml_point(wall.velocity), "m/s");
    w.number("friction", wall.friction, "Coulomb coefficient");
  }

  for (const GripParams& grip : c.grips) {
    w.header("[[grip]]");
    w.name("name", grip.name);
    w.number("x_min", grip.x_min, "m");
    w.number("x_max", grip.x_max, "m");
    w.number("y_min", grip.y_min, "m");
    w.number("y_max", grip.y_max, "m");
    w.key("velocity", toml_point(grip.velocity), "m/s");
    w.boolean("lateral_free", grip.lateral_free);
  }

  const SolverParams& s = c.solver;
  w.header("[solver]");
  w.integer("steps", s.steps);
  w.number("damping", s.damping, "local damping alpha");
  w.number("safety", s.safety, "fraction of the critical time step");
  if (s.time_step) {
    w.number("time_step", *s.time_step, "s");
  } else {
    w.comment("time_step absent: automatic (safety * critical time step)");
  }
  w.number("skin", s.skin, "fraction of the mean radius");
  w.key("threads", fmt::format("{}", s.threads), "0: OpenMP default");
  w.boolean("density_scaling", s.density_scaling);
  w.integer("guard_interval", s.guard_interval, "steps between divergence checks");

  w.header("[output]");
  w.integer("vtk_interval", c.output.vtk_interval, "steps; 0: first and last frame only");
  w.integer("progress_interval", c.output.progress_interval, "steps; 0: automatic");
  w.boolean("state_files", c.output.state_files);
  w.integer("aperture_interval", c.output.aperture_interval,
            "steps between fracture_apertures.csv rows; 0: test.record_interval");

  const TestParams& t = c.test;
  w.header("[test]");
  w.name("type", name_of(t.kind), "\"none\" | \"tension\" | \"compression\" | \"brazilian\"");
  w.number("strain_rate", t.strain_rate, "1/s");
  if (t.platen_velocity) {
    w.number("platen_velocity", *t.platen_velocity, "m/s per platen (overrides strain_rate)");
  } else {
    w.comment("platen_velocity absent: from strain_rate");
  }
  w.number("platen_friction", t.platen_friction, "Coulomb coefficient");
  w.number("grip_thickness", t.grip_thickness, "mean particle diameters");
  w.boolean("grip_lateral_free", t.grip_lateral_free);
  w.integer("equilibration_steps", t.equilibration_steps);
  w.integer("ramp_steps", t.ramp_steps, "loading speed ramped up over these steps");
  w.number("max_strain", t.max_strain, "0: no limit");
  w.number("post_peak_fraction", t.post_peak_fraction, "0: no limit");
  w.integer("record_interval", t.record_interval, "steps between curve rows");
  w.number("fit_from", t.fit_from, "fraction of the peak stress");
  w.number("fit_to", t.fit_to, "fraction of the peak stress");

  for (const StageParams& stage : c.stages) {
    w.header("[[stage]]");
    w.name("name", stage.name);
    w.name("at", name_of(stage.kind),
           "\"initial\" | \"strain\" | \"pre_peak\" | \"peak\" | \"post_peak\" | \"end\"");
    w.number("value", stage.value, "strain, or fraction of the peak");
  }

  const MeasureParams& m = c.measure;
  w.header("[measure]");
  const auto list = [](const std::vector<double>& values) {
    std::string text;
    for (double v : values) text += fmt::format("{}{}", text.empty() ? "" : ", ", toml_float(v));
    return "[" + text + "]";
  };
  w.key("window_ratios", list(m.window_ratios), "R_w/2R at every stage; empty: no measurement");
  w.key("map_ratios", list(m.map_ratios), "maps written for these R_w/2R; empty: window_ratios");
  w.name("rule", m.rule, "contact counting rule");
  w.name("form", name_of(m.form), "\"itasca\" | \"thornton\"");
  w.number("spacing_factor", m.spacing_factor, "window spacing / R_w");
  w.number("margin", m.margin, "mean particle diameters kept from the boundary");
  w.boolean("invert", m.invert);
  w.name("extraction", name_of(m.extraction), "\"components\" | \"skeleton\"");
  w.number("tolerance", m.tolerance, "optimal-window criterion");

  for (const std::string& entry : c.dfn) w.raw(entry);
  return w.take();
}

}  // namespace demdfn
