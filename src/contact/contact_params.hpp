// Parameters of the unbonded contacts, of the contacts of joint pairs and of the walls, as a
// configuration gives them, and the law constants a model runs with (ContactStiffness,
// JointLaw), resolved from them once when the model is built.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "bonds/stiffness_input.hpp"
#include "core/vec2.hpp"

namespace demdfn {

struct ContactParams {
  StiffnessInput stiffness;  // default: E* = 20 GPa, kn/ks = 2.5
  double friction = 0.5;     // Coulomb coefficient mu

  bool operator==(const ContactParams&) const = default;
};

// Contacts of joint pairs (links removed by a fracture). Law `frictional`: the linear contact
// law along the centre line with the joint's own friction coefficient. Law `smooth`: the
// smooth joint (Mas Ivars et al. 2011): normal and shear forces in the frame of the fracture
// plane, so that the disks slide along the plane instead of rolling over each other
// (contact/smooth_joint_law.hpp). Stiffnesses (N/m per joint contact, both or neither):
// absent, each joint contact takes the contact stiffness of its pair ([material.contact]).
struct JointParams {
  enum class Law { frictional, smooth };
  Law law = Law::frictional;  // key `model`
  double friction = 0.5;
  std::optional<double> normal_stiffness;  // N/m
  std::optional<double> shear_stiffness;   // N/m
  double dilation_deg = 0.0;               // smooth: dilation angle psi, degrees

  bool operator==(const JointParams&) const = default;
};

std::string_view name_of(JointParams::Law law);

// A wall as configured: its end points (it pushes disks on both sides), prescribed velocity
// and friction.
struct WallParams {
  std::string name;
  Vec2 p1, p2;    // end points, m
  Vec2 velocity;  // prescribed, m/s
  double friction = 0.0;

  bool operator==(const WallParams&) const = default;
};

// Contact stiffness either from an effective modulus (kn = E* 2 rmin t / L) or constant.
struct ContactStiffness {
  bool by_modulus = true;
  double modulus = *StiffnessInput{}.modulus;               // Pa
  double ratio = *StiffnessInput{}.stiffness_ratio;         // kn/ks
  double normal = 0.0;                                      // N/m, when !by_modulus
  double shear = 0.0;                                       // N/m, when !by_modulus
  double kn(double ri, double rj, double thickness) const;  // disk-disk
  double kn_wall(double r, double thickness) const;         // disk-wall (L = r)
  double ks_from(double kn_value) const { return by_modulus ? kn_value / ratio : shear; }
};

// The law of the contacts of joint pairs (ContactKind::joint); the friction coefficient is
// Model::joint_friction.
struct JointLaw {
  enum class Kind : std::uint8_t { frictional = 0, smooth = 1 };
  Kind kind = Kind::frictional;   // frictional: the linear contact law along the centre line
  double normal_stiffness = 0.0;  // N/m; 0 (with shear 0): the pair's contact stiffness
  double shear_stiffness = 0.0;   // N/m
  double tan_dilation = 0.0;      // smooth joint: tan(psi)
};

// The model's contact stiffness from the configured input form.
ContactStiffness contact_stiffness_from(const StiffnessInput& input);
// The law of the joint contacts (its friction is set apart, Model::joint_friction).
JointLaw joint_law_from(const JointParams& joint);

}  // namespace demdfn
