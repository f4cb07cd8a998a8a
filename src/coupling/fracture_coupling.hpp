// Coupling of a fracture set into a bonded-disk model (Curtin & Scher 1990; Xu et al. 2021):
// every intact bond whose centre-to-centre link crosses a fracture is removed, and so is the
// potential contact of every touching unbonded pair whose link crosses one. Those pairs become
// joint pairs (Model::joints) and their disks joint particles (type II).
//
// "Crosses" means the closed link segment and a fracture segment share a point (exact test,
// segment_geometry.hpp), or come within crossing_tolerance x mean radius of each other: a
// fracture tip within that distance of a link, or a link end (disk centre) within it of a
// fracture, counts as crossing.
//
// The crossing tests run in parallel over bonds (then over candidate contact pairs) and write
// only to per-link slots; the model is changed afterwards in link order, so the result is the
// same for any number of threads.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/contact_list.hpp"
#include "core/vec2.hpp"
#include "dfn/fracture.hpp"

namespace demdfn {

class Model;

struct CouplingOptions {
  // Unbonded pairs with r_i + r_j - d > -touch_tolerance * mean radius are tested too.
  double touch_tolerance = 1e-3;
  // A link within crossing_tolerance * mean radius of a fracture counts as crossing it.
  double crossing_tolerance = 1e-9;
  bool include_contacts = true;  // test touching unbonded pairs
  double cell_size = 0.0;        // segment-index cell (model units); 0: twice the longest link
};

// One (pair, fracture) crossing. A link crossing two fractures appears once for each.
struct JointPair {
  std::int32_t i = 0, j = 0;   // disks, i < j
  std::uint32_t fracture = 0;  // index in the fracture set
  std::uint32_t segment = 0;   // segment of the fracture crossed (lowest index if several)
  std::int64_t bond = -1;      // the removed bond, or -1 for a touching unbonded pair
  std::int64_t fracture_id = 0;
  Vec2 normal;  // unit normal of that segment: its direction turned +90 degrees
  Vec2 point;   // crossing point on the link
  // Branch vector x_j - x_i at insertion, split along the normal and along the fracture
  // direction t = (n.y, -n.x), and its length.
  double normal_distance0 = 0.0;
  double tangential_distance0 = 0.0;
  double distance0 = 0.0;
};

struct FractureCoupling {
  std::int64_t id = 0;
  std::size_t removed_links = 0;    // bonds removed by this fracture
  std::size_t joint_contacts = 0;   // unbonded touching pairs made joint by this fracture
  std::size_t joint_particles = 0;  // distinct disks of this fracture's joint pairs
  std::size_t first_pair = 0, pair_count = 0;  // range in CouplingReport::joint_pairs
};

struct CouplingReport {
  std::vector<FractureCoupling> fractures;  // one per fracture, in set order
  // Grouped by fracture index; within a fracture, bonds in bond order, then touching pairs
  // in (i, j) order.
  std::vector<JointPair> joint_pairs;
  std::vector<std::int32_t> joint_particles;  // all disks marked joint by this call, sorted
  std::size_t removed_links = 0;              // bonds whose state became removed
  std::size_t joint_contact_pairs = 0;        // distinct unbonded pairs made joint
  std::size_t joint_pair_keys_added = 0;      // pairs new to Model::joints
  std::size_t links_tested = 0;               // intact bonds
  std::size_t contacts_tested = 0;            // touching unbonded pairs
  double seconds_index = 0.0, seconds_bonds = 0.0, seconds_contacts = 0.0, seconds_apply = 0.0;

  // The joint pairs of fracture k (index in the set).
  const JointPair* pairs_begin(std::size_t k) const {
    return joint_pairs.data() + fractures[k].first_pair;
  }
  const JointPair* pairs_end(std::size_t k) const {
    return pairs_begin(k) + fractures[k].pair_count;
  }
};

// Inserts the fractures, in steps: checks the set and the options, indexes the fractures'
// segments, crosses the intact bonds and the touching unbonded pairs with them, removes the
// crossed bonds and adds the pairs to the model's joint set (Model::add_joint_pairs; the
// model finds its contacts again), marks their disks ParticleType::joint, reports the pairs
// by fracture and records each new pair's smooth-joint plane (the first fracture crossing it
// gives it; a pair that already has one keeps it), timing each step. Throws demdfn::Error for
// an invalid fracture set or options.
CouplingReport couple_fractures(Model& model, const FractureSet& fractures,
                                const CouplingOptions& options = {});

// The smooth-joint plane of a joint pair: the fracture normal turned to point from disk i to
// disk j (sign of normal_distance0, + when 0), and the faces touching where the gap along the
// centre line at insertion (distance0 - touch_distance, negative for overlapping disks) is
// closed along the normal: touch = |normal_distance0| - gap0. So a pair is force-free at
// insertion under the smooth joint exactly when it is under the frictional law.
JointPlane joint_plane(const JointPair& pair, double touch_distance);

}  // namespace demdfn
