// Configuration texts shared by the parser's tests (test_config.cpp) and the descriptors'
// tests (test_config_schema.cpp).
#pragma once
#include <string>
#include <string_view>

namespace demdfn::testing {

// The model's sections with a value other than the default for every key: [sample],
// [packing], [material] with its contact and bond tables, and [solver]. Each test file adds
// the tables it needs (walls and grips, or a test with its stages, measurements and [[dfn]]
// entries: a run with a test has no walls of its own).
inline constexpr std::string_view kFullModelSections = R"(
[sample]
shape = "rectangle"
width = 0.02
height = 0.03
diameter = 0.05
thickness = 0.5

[packing]
type = "polydisperse"
radius = 0.25e-3
radius_ratio = 2.0
seed = 42
bond_gap_tolerance = 0.01

[material]
density = 2500.0

[material.contact]
normal_stiffness = 1.5e9
shear_stiffness = 6e8
friction = 0.6

[material.bond]
enabled = false
modulus = 30e9
stiffness_ratio = 2.0
tensile_strength = 10e6
cohesion = 25e6
friction_angle = 30.0
radius_multiplier = 0.8
strength_scatter = "weibull"
weibull_modulus = 6.0
coefficient_of_variation = 0.2
scatter_seed = 7

[solver]
steps = 500
damping = 0.5
safety = 0.5
time_step = 1e-8
skin = 0.2
threads = 2
density_scaling = true
guard_interval = 10
)";

// kFullModelSections followed by `rest`.
inline std::string full_model_config(std::string_view rest) {
  return std::string(kFullModelSections) + std::string(rest);
}

}  // namespace demdfn::testing
