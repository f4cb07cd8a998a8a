// Typed run configuration. A TOML file is parsed once into these structs (config_parser);
// nothing downstream reads TOML. All values are SI (m, kg, s, N, Pa); angles in degrees
// where the key name says so.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace demdfn {

struct SampleConfig {
  enum class Shape { rectangle, disc };
  Shape shape = Shape::rectangle;
  double width = 0.1;      // rectangle, m
  double height = 0.1;     // rectangle, m
  double diameter = 0.1;   // disc, m
  double thickness = 1.0;  // out-of-plane thickness t, m (PFC2D default 1 m)

  bool operator==(const SampleConfig&) const = default;
};

struct PackingConfig {
  enum class Kind { hexagonal, square, polydisperse };
  Kind kind = Kind::hexagonal;
  double radius = 0.5e-3;      // regular packings: the radius; polydisperse: the mean radius
  double radius_ratio = 1.66;  // polydisperse: r_max / r_min (radii uniform in [r_min, r_max])
  std::uint64_t seed = 1;      // polydisperse placement
  // Bonds are created between particles whose gap is below this fraction of the mean radius.
  double bond_gap_tolerance = 1e-3;

  bool operator==(const PackingConfig&) const = default;
};

// Stiffness given either as an effective modulus and ratio ("deformability method":
// kn = E*A/L, A = 2 r t, L = r_i + r_j) or directly.
struct StiffnessInput {
  std::optional<double> modulus;          // E_c or E*, Pa
  std::optional<double> stiffness_ratio;  // kn/ks
  std::optional<double> normal;           // bonds: Pa/m (per unit area); contacts: N/m
  std::optional<double> shear;            // same units as normal

  bool operator==(const StiffnessInput&) const = default;
};

struct BondConfig {
  bool enabled = true;
  StiffnessInput stiffness{20e9, 2.5, {}, {}};  // default: E_c = 20 GPa, kn/ks = 2.5
  double tensile_strength = 20e6;               // sigma_c, Pa
  double cohesion = 40e6;                       // c, Pa
  double friction_angle_deg = 0.0;              // phi of the shear strength envelope, degrees
  double radius_multiplier = 1.0;               // lambda: bond radius = lambda * min(r_i, r_j)
  enum class Scatter { none, weibull, normal };
  Scatter strength_scatter = Scatter::none;
  double weibull_modulus = 10.0;          // shape of the Weibull scatter (mean kept)
  double coefficient_of_variation = 0.1;  // normal scatter: sd / mean (truncated at 0)
  std::uint64_t scatter_seed = 1;

  bool operator==(const BondConfig&) const = default;
};

struct ContactConfig {
  StiffnessInput stiffness{20e9, 2.5, {}, {}};  // default: E* = 20 GPa, kn/ks = 2.5
  double friction = 0.5;                        // Coulomb coefficient mu

  bool operator==(const ContactConfig&) const = default;
};

// Contacts of joint pairs (links removed by a fracture). Law `frictional`: the linear contact
// law along the centre line with the joint's own friction coefficient. Law `smooth`: the
// smooth joint (Mas Ivars et al. 2011): normal and shear forces in the frame of the fracture
// plane, so that the disks slide along the plane instead of rolling over each other
// (contact/smooth_joint_law.hpp). Stiffnesses (N/m per joint contact, both or neither):
// absent, each joint contact takes the contact stiffness of its pair ([material.contact]).
struct JointConfig {
  enum class Law { frictional, smooth };
  Law law = Law::frictional;  // key `model`
  double friction = 0.5;
  std::optional<double> normal_stiffness;  // N/m
  std::optional<double> shear_stiffness;   // N/m
  double dilation_deg = 0.0;               // smooth: dilation angle psi, degrees

  bool operator==(const JointConfig&) const = default;
};

struct MaterialConfig {
  double density = 2650.0;  // kg/m^3
  ContactConfig contact;
  BondConfig bond;
  JointConfig joint;

  bool operator==(const MaterialConfig&) const = default;
};

struct WallConfig {
  std::string name;
  Vec2 p1, p2;    // end points; the wall pushes disks on both sides
  Vec2 velocity;  // prescribed, m/s
  double friction = 0.0;

  bool operator==(const WallConfig&) const = default;
};

// Particles whose centre lies in the band [y_min, y_max] (and x in [x_min, x_max]) move
// at a prescribed velocity: the grips of a direct tension test.
struct GripConfig {
  std::string name;
  double x_min = -1e300, x_max = 1e300;
  double y_min = 0.0, y_max = 0.0;
  Vec2 velocity;
  bool lateral_free = false;  // true: only y is prescribed, the disks may move sideways and turn

  bool operator==(const GripConfig&) const = default;
};

struct SolverConfig {
  std::uint64_t steps = 1000;
  double damping = 0.7;                // local non-viscous damping alpha
  double safety = 0.8;                 // fraction of the critical time step
  std::optional<double> time_step;     // s; absent: automatic
  double skin = 0.1;                   // neighbour-list skin as a fraction of the mean radius
  int threads = 0;                     // 0: OpenMP default
  bool density_scaling = false;        // scale masses so that the time step is `time_step`
  std::uint64_t guard_interval = 100;  // steps between divergence checks

  bool operator==(const SolverConfig&) const = default;
};

struct OutputConfig {
  std::uint64_t vtk_interval = 0;       // steps between VTK frames; 0: first and last only
  std::uint64_t progress_interval = 0;  // steps between progress lines; 0: automatic
  // false: no particle/bond state files (CSV, VTK frames, stage states) and no checkpoint
  // kept after the run finishes: a lean folder for studies of many models.
  bool state_files = true;
  // Steps between rows of fracture_apertures.csv (runs with fractures); 0: the test's
  // record_interval.
  std::uint64_t aperture_interval = 0;

  bool operator==(const OutputConfig&) const = default;
};

// A laboratory test protocol (lab/): the platens or grips it adds, its loading and when it
// stops. Kind none: a plain run of the walls and grips given in the config.
struct TestConfig {
  enum class Kind { none, tension, compression, brazilian };
  Kind kind = Kind::none;
  // Loading: axial strain rate (1/s) of the sample, shared equally by both platens/grips;
  // or, when platen_velocity is given, that speed for each platen (m/s).
  double strain_rate = 0.5;
  std::optional<double> platen_velocity;
  double platen_friction = 0.0;   // compression and Brazilian platens
  double grip_thickness = 2.0;    // tension: grip band thickness, in mean particle diameters
  bool grip_lateral_free = true;  // tension: grips prescribe only the axial velocity
  std::uint64_t equilibration_steps = 0;  // steps with the platens at rest before loading
  std::uint64_t ramp_steps = 2000;        // loading speed ramped up linearly over these steps
  double max_strain = 0.0;                // stop at this axial strain; 0: no limit
  double post_peak_fraction = 0.0;     // stop when the stress falls below this fraction of the peak
  std::uint64_t record_interval = 20;  // steps between rows of the stress-strain curve
  double fit_from = 0.1, fit_to = 0.5;  // modulus fit range, fractions of the peak stress

  bool operator==(const TestConfig&) const = default;
};

// A measurement stage: the contact state saved (and measured) at a point of the test.
struct StageConfig {
  enum class Kind { initial, strain, pre_peak, peak, post_peak, end };
  std::string name;
  Kind kind = Kind::initial;
  double value = 0.0;  // strain for `strain`, fraction of the peak for pre_peak / post_peak

  bool operator==(const StageConfig&) const = default;
};

// Coordination-number measurements made at every measurement stage (src/measure,
// src/inversion): a coordination map per window size and, when the run has fractures, the
// crack inversion and window sweep against them.
struct MeasureConfig {
  std::vector<double> window_ratios;  // R_w / 2R; empty: no measurement
  std::vector<double> map_ratios;     // maps written for these R_w / 2R; empty: window_ratios
  std::string rule = "paper";         // contact counting rule (measure/contact_counting.hpp)
  enum class Form { itasca, thornton };
  Form form = Form::itasca;
  double spacing_factor = 2.0;  // window spacing / R_w (2: tangent circles)
  // Windows closer than this to the sample boundary (in mean particle diameters) are flagged
  // as cut and kept out of crack detection: boundary disks have fewer contacts.
  double margin = 1.0;
  bool invert = true;  // with fractures: invert each map and sweep the window sizes
  // Crack extraction from the binarised map: 8-connected components, or skeleton branches
  // joined through junctions (for crossed and bent cracks; inversion/skeleton.hpp).
  enum class Extraction { components, skeleton };
  Extraction extraction = Extraction::components;
  double tolerance = 0.05;  // optimal-window criterion (docs/coordination.md)

  bool operator==(const MeasureConfig&) const = default;
};

struct Config {
  std::string source;  // file the config was read from (for messages)
  SampleConfig sample;
  PackingConfig packing;
  MaterialConfig material;
  std::vector<WallConfig> walls;
  std::vector<GripConfig> grips;
  SolverConfig solver;
  OutputConfig output;
  TestConfig test;
  std::vector<StageConfig> stages;
  MeasureConfig measure;
  // [[dfn]] entries (dfn/dfn_spec.hpp), kept as their resolved TOML text (file paths made
  // absolute): the fracture set is built from them when the model is built.
  std::vector<std::string> dfn;
  // Line of each [[dfn]] entry in `source` (0: unknown), so that errors found when the
  // fractures are built name it; like `source`, not part of what a config describes.
  std::vector<std::size_t> dfn_lines;

  // Equal configurations describe the same run: `source` (where it was read from) is not
  // compared, so that parse_config(to_toml(c)) == c whatever the file name.
  bool operator==(const Config& o) const {
    return sample == o.sample && packing == o.packing && material == o.material &&
           walls == o.walls && grips == o.grips && solver == o.solver && output == o.output &&
           test == o.test && stages == o.stages && measure == o.measure && dfn == o.dfn;
  }
};

}  // namespace demdfn
