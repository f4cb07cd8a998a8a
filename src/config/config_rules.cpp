// The rules of a run configuration between keys and between sections (the domain of each key
// is its descriptor's, checked before these). They apply to a Config however it was made.
#include "config/config_rules.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "imaging/image_settings.hpp"
#include "inversion/sweep_rules.hpp"

namespace demdfn {
namespace {

void check_stiffness(const KeyChecker& c, const StiffnessInput& s, const std::string& table) {
  const std::string modulus = table + ".modulus";
  const std::string ratio = table + ".stiffness_ratio";
  const std::string normal = table + ".normal_stiffness";
  const std::string shear = table + ".shear_stiffness";
  const bool modulus_form = s.modulus || s.stiffness_ratio;
  const bool direct_form = s.normal || s.shear;
  const std::string either =
      "give either modulus (and optionally stiffness_ratio) or normal_stiffness and "
      "shear_stiffness, not both forms";
  if (modulus_form && direct_form) {
    const std::string& direct_key = s.normal ? normal : shear;
    const std::string& modulus_key = s.modulus ? modulus : ratio;
    c.fail(direct_key, fmt::format("cannot be combined with {}: {}", modulus_key, either));
  }
  if (direct_form) {
    c.require(s.normal.has_value(), normal,
              [&] {
                return fmt::format(
                    "missing: shear_stiffness is given, so normal_stiffness is needed too ({})",
                    either);
              },
              {shear});
    c.require(s.shear.has_value(), shear,
              [&] {
                return fmt::format(
                    "missing: normal_stiffness is given, so shear_stiffness is needed too ({})",
                    either);
              },
              {normal});
    return;
  }
  c.require(s.modulus.has_value(), modulus,
            [&] { return "missing: no stiffness given (" + either + ")"; });
  c.require(s.stiffness_ratio.has_value(), ratio,
            [&] { return std::string("missing: modulus is given without stiffness_ratio"); });
}

void check_joint(const KeyChecker& c, const JointParams& j) {
  const std::string normal = "material.joint.normal_stiffness";
  const std::string shear = "material.joint.shear_stiffness";
  const std::string both =
      "give both normal_stiffness and shear_stiffness, or neither (then each joint contact takes "
      "its pair's contact stiffness)";
  c.require(j.normal_stiffness.has_value() || !j.shear_stiffness.has_value(), normal,
            [&] { return "missing: shear_stiffness is given (" + both + ")"; }, {shear});
  c.require(j.shear_stiffness.has_value() || !j.normal_stiffness.has_value(), shear,
            [&] { return "missing: normal_stiffness is given (" + both + ")"; }, {normal});
  c.require(j.dilation_deg == 0.0 || j.law == JointParams::Law::smooth,
            "material.joint.dilation_deg", [] {
              return std::string(
                  "a dilation angle needs the smooth-joint law: set material.joint.model = "
                  "\"smooth\"");
            });
}

void check_names(const KeyChecker& c, const std::vector<std::string>& names,
                 std::string_view table) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = fmt::format("{}[{}].name", table, i);
    c.require(!names[i].empty(), key, [] { return std::string("expected a non-empty name"); });
    for (std::size_t j = 0; j < i; ++j) {
      c.require(names[i] != names[j], key, [&] {
        return fmt::format("duplicate name \"{}\" (also {}[{}].name); names must be unique",
                           names[i], table, j);
      });
    }
  }
}

// The sample must hold at least one particle. Polydisperse radii are uniform in
// [r_min, r_max] with mean `radius`, so r_max = 2 q r / (1 + q) for q = r_max/r_min.
void check_sample_holds_a_particle(const KeyChecker& c, const Config& config) {
  const SampleParams& sample = config.sample;
  const PackingParams& packing = config.packing;
  const bool poly = packing.kind == PackingParams::Kind::polydisperse;
  const double r_max =
      poly ? 2.0 * packing.radius_ratio * packing.radius / (1.0 + packing.radius_ratio)
           : packing.radius;
  const std::string particle =
      poly ? fmt::format("2 * r_max = {} m (packing.radius = {} m, radius_ratio = {})", 2.0 * r_max,
                         packing.radius, packing.radius_ratio)
           : fmt::format("2 * packing.radius = {} m", 2.0 * r_max);
  auto holds_a_particle = [&](double size, std::string_view key) {
    c.require(size >= 2.0 * r_max, key,
              [&] {
                return fmt::format(
                    "the sample is smaller than one particle: expected at least {}, got {}",
                    particle, size);
              },
              {"packing.radius", "packing.radius_ratio"});
  };
  if (sample.shape == SampleParams::Shape::rectangle) {
    holds_a_particle(sample.width, "sample.width");
    holds_a_particle(sample.height, "sample.height");
  } else {
    holds_a_particle(sample.diameter, "sample.diameter");
  }
}

void check_boundaries(const KeyChecker& c, const Config& config) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < config.walls.size(); ++i) {
    const WallParams& w = config.walls[i];
    c.require(!(w.p1 == w.p2), fmt::format("wall[{}].p2", i), [&] {
      return fmt::format("a wall needs two distinct end points: p2 equals p1 = [{}, {}]", w.p1.x,
                         w.p1.y);
    });
    names.push_back(w.name);
  }
  check_names(c, names, "wall");
  names.clear();
  for (std::size_t i = 0; i < config.grips.size(); ++i) {
    const GripParams& g = config.grips[i];
    const std::string key = fmt::format("grip[{}]", i);
    c.require(g.y_min < g.y_max, key + ".y_min", [&] {
      return fmt::format("expected y_min < y_max = {} m (an empty band), got {}", g.y_max, g.y_min);
    });
    c.require(g.x_min < g.x_max, key + ".x_min",
              [&] {
                return fmt::format("expected x_min < x_max = {} m (an empty band), got {}", g.x_max,
                                   g.x_min);
              },
              {key + ".x_max"});
    names.push_back(g.name);
  }
  check_names(c, names, "grip");
}

void check_test(const KeyChecker& c, const Config& config) {
  using Kind = TestParams::Kind;
  const TestParams& t = config.test;
  c.require(t.fit_from < t.fit_to, "test.fit_from", [&] {
    return fmt::format("expected fit_from < fit_to = {}, got {}", t.fit_to, t.fit_from);
  });
  const bool axis_aligned = t.loading_axis_deg == 0.0 || t.loading_axis_deg == 90.0;
  c.require(!(t.kind == Kind::tension && t.grip_lateral_free && !axis_aligned), "test.loading_axis",
            [&] {
              return fmt::format(
                  "lateral-free grips hold the disks along x or y only; loading axis {} deg needs "
                  "test.grip_lateral_free = false",
                  t.loading_axis_deg);
            });
  const bool disc = config.sample.shape == SampleParams::Shape::disc;
  if (t.kind == Kind::brazilian)
    c.require(disc, "test.type", [] {
      return std::string("a Brazilian test needs a disc sample: set sample.shape = \"disc\"");
    });
  if (t.kind == Kind::tension || t.kind == Kind::compression)
    c.require(!disc, "test.type", [] {
      return std::string(
          "tension and compression tests need a rectangular sample (sample.shape = \"rectangle\")");
    });
  if (t.kind != Kind::none)
    c.require(config.walls.empty() && config.grips.empty(), "test.type", [] {
      return std::string(
          "a test adds its own platens or grips: remove the [[wall]] and [[grip]] tables");
    });
  std::vector<std::string> names;
  for (std::size_t i = 0; i < config.stages.size(); ++i) {
    const StageParams& st = config.stages[i];
    const std::string key = fmt::format("stage[{}]", i);
    c.require(t.kind != Kind::none, key + ".at",
              [] { return std::string("measurement stages need a test: set test.type"); });
    if (st.kind == StageParams::Kind::strain)
      c.require(std::isfinite(st.value) && st.value > 0.0, key + ".value", [&] {
        return fmt::format("expected a positive number (axial strain), got {}", st.value);
      });
    if (st.kind == StageParams::Kind::pre_peak || st.kind == StageParams::Kind::post_peak)
      c.require(std::isfinite(st.value) && st.value > 0.0 && st.value < 1.0, key + ".value", [&] {
        return fmt::format("expected a number in (0, 1) (fraction of the peak stress), got {}",
                           st.value);
      });
    names.push_back(st.name);
  }
  check_names(c, names, "stage");
}

void check_measure(const KeyChecker& c, const MeasureParams& m) {
  const std::string order = window_ratio_order(m.window_ratios);
  c.require(order.empty(), "measure.window_ratios", [&] { return order; });
  // Each map size names its files (output/stage_outputs.cpp: coordination_rw0.50.csv, ...).
  const bool own_maps = !m.map_ratios.empty();
  const std::vector<double>& maps = own_maps ? m.map_ratios : m.window_ratios;
  for (std::size_t i = 0; i < maps.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const std::string name = fmt::format("{:.2f}", maps[i]);
      c.require(name != fmt::format("{:.2f}", maps[j]),
                own_maps ? "measure.map_ratios" : "measure.window_ratios", [&] {
                  return fmt::format(
                      "{} and {} both write the maps coordination_rw{}.*; expected sizes that "
                      "differ in the first two decimals{}",
                      maps[j], maps[i], name,
                      own_maps ? "" : " (or set measure.map_ratios to the sizes to draw)");
                });
    }
  c.require(m.grid_phases >= 1 && m.grid_phases <= kMaxGridPhases, "measure.grid_phases", [&] {
    return fmt::format("expected an integer from 1 to {} (grids per window size), got {}",
                       kMaxGridPhases, m.grid_phases);
  });
  c.require(!(m.layout == MeasureParams::Layout::hexagonal &&
              m.extraction == MeasureParams::Extraction::skeleton),
            "measure.layout", [] {
              return std::string(
                  "skeleton extraction thins a square raster: use layout = \"square\" with "
                  "extraction = \"skeleton\"");
            });
}

// A kind = "image" entry's values by the image pipeline's rules, and that its image is a file.
// Decoding the image waits for the run.
void check_image_entry(const KeyChecker& c, const DfnSpec& spec, const std::string& key) {
  try {
    check_image_settings(spec.image.settings);
  } catch (const ImageSettingError& e) {
    if (e.key().empty()) c.fail(key, e.rule());
    c.fail(key + "." + e.key(), e.rule());
  }
  std::error_code ec;
  const std::filesystem::path path(spec.image.path);
  if (std::filesystem::is_directory(path, ec))
    c.fail(key + ".path", fmt::format("'{}' is a directory, not an image", spec.image.path));
  if (!std::filesystem::is_regular_file(path, ec))
    c.fail(key + ".path", fmt::format("no such image file '{}'", spec.image.path));
  if (!std::ifstream(path, std::ios::binary))
    c.fail(key + ".path", fmt::format("cannot open image file '{}'", spec.image.path));
}

void check_dfn_entry(const KeyChecker& c, const DfnSpec& spec, const std::string& key) {
  using Kind = DfnSpec::Kind;
  auto positive_length = [&](double length) {
    c.require(std::isfinite(length) && length > 0.0, key + ".length",
              [&] { return fmt::format("must be > 0, got {}", length); });
  };
  try {
    switch (spec.kind) {
      case Kind::single:
        positive_length(spec.single.length);
        break;
      case Kind::double_cracks: {
        const DoubleCrackParams& d = spec.double_cracks;
        positive_length(d.length);
        if (d.offset)
          c.require(std::abs(*d.offset) < d.length, key + ".offset", [] {
            return std::string(
                "must be smaller than the crack length in magnitude (the cracks must overlap in "
                "projection)");
          });
        break;
      }
      case Kind::baecher:
        spec.baecher.validate("entry");
        break;
      case Kind::file:
        c.require(!spec.file.transform.scale || !spec.file.transform.fit, key + ".fit",
                  [] { return std::string("give either scale or fit, not both"); });
        break;
      case Kind::image:
        check_image_entry(c, spec, key);
        break;
      case Kind::list:
        c.require(!spec.segments.empty(), key + ".segments",
                  [] { return std::string("expected [[x1, y1, x2, y2], ...]"); });
        break;
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    c.fail(key, e.what());
  }
}

}  // namespace

void check_config_rules(const KeyChecker& c, const Config& config) {
  check_sample_holds_a_particle(c, config);
  check_stiffness(c, config.material.contact.stiffness, "material.contact");
  check_stiffness(c, config.material.bond.stiffness, "material.bond");
  check_joint(c, config.material.joint);
  check_boundaries(c, config);
  const SolverParams& solver = config.solver;
  c.require(!solver.density_scaling || solver.time_step.has_value(), "solver.density_scaling", [] {
    return std::string("density scaling needs the target time step: set solver.time_step");
  });
  check_test(c, config);
  check_measure(c, config.measure);
  c.require(config.measure.window_ratios.empty() || config.test.kind != TestParams::Kind::none,
            "measure.window_ratios", [] {
              return std::string(
                  "measurements are made at the measurement stages of a test: set test.type and "
                  "add [[stage]] tables");
            });
  for (std::size_t k = 0; k < config.dfn.size(); ++k)
    check_dfn_entry(c, config.dfn[k], fmt::format("dfn[{}]", k));
}

void check_dfn_entries(const KeyChecker& c, const std::vector<DfnSpec>& entries) {
  for (std::size_t k = 0; k < entries.size(); ++k)
    check_dfn_entry(c, entries[k], fmt::format("dfn[{}]", k));
}

}  // namespace demdfn
