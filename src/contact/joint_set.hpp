// The joint pairs of a model (disk pairs whose link a fracture removed) with the fracture
// plane of each: one sorted list of pair keys (core/pair_key.hpp) and, at the same index, the
// plane of each pair's smooth joint. The set keeps the two in step, so that adding pairs never
// leaves a plane at another pair's index.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "contact/contact_list.hpp"

namespace demdfn {

class JointSet {
 public:
  std::span<const std::uint64_t> keys() const { return keys_; }
  std::span<const JointPlane> planes() const { return planes_; }
  std::size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }

  bool contains(std::uint64_t key) const;
  // The index of the pair's key, if it is a joint pair.
  std::optional<std::size_t> find(std::uint64_t key) const;
  // The pair's recorded plane (JointPlane::recorded() false: none was recorded; a smooth
  // joint then takes the pair's centre line when its contact forms).
  const JointPlane& plane(std::size_t index) const { return planes_[index]; }

  // Makes the pairs of `keys` (any order, repeats allowed) joint pairs; pairs already in the
  // set keep their planes, new ones have none. Returns how many were new.
  std::size_t add(std::vector<std::uint64_t> keys);
  // Records the plane of the pair at `index` unless it has one.
  void record_plane(std::size_t index, const JointPlane& plane);
  void clear();

  // The stored form (checkpoints): the keys, then the planes; `planes` may be empty (no plane
  // recorded), else one per key.
  void assign(std::vector<std::uint64_t> keys, std::vector<JointPlane> planes = {});
  const std::vector<std::uint64_t>& key_vector() const { return keys_; }
  const std::vector<JointPlane>& plane_vector() const { return planes_; }

 private:
  std::vector<std::uint64_t> keys_;  // sorted, unique
  std::vector<JointPlane> planes_;   // one per key
};

}  // namespace demdfn
