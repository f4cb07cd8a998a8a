#include "contact/joint_set.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

#include "core/error.hpp"

namespace demdfn {

bool JointSet::contains(std::uint64_t key) const {
  return std::binary_search(keys_.begin(), keys_.end(), key);
}

std::optional<std::size_t> JointSet::find(std::uint64_t key) const {
  const auto at = std::lower_bound(keys_.begin(), keys_.end(), key);
  if (at == keys_.end() || *at != key) return std::nullopt;
  return static_cast<std::size_t>(at - keys_.begin());
}

std::size_t JointSet::add(std::vector<std::uint64_t> keys) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::uint64_t> merged;
  merged.reserve(keys_.size() + keys.size());
  std::set_union(keys_.begin(), keys_.end(), keys.begin(), keys.end(), std::back_inserter(merged));
  // Planes follow their keys; pairs new to the set have none.
  std::vector<JointPlane> moved(merged.size());
  for (std::size_t k = 0, o = 0; k < merged.size() && o < keys_.size(); ++k)
    if (merged[k] == keys_[o]) moved[k] = planes_[o++];
  const std::size_t added = merged.size() - keys_.size();
  keys_ = std::move(merged);
  planes_ = std::move(moved);
  return added;
}

void JointSet::record_plane(std::size_t index, const JointPlane& plane) {
  if (!planes_[index].recorded()) planes_[index] = plane;
}

void JointSet::clear() {
  keys_.clear();
  planes_.clear();
}

void JointSet::assign(std::vector<std::uint64_t> keys, std::vector<JointPlane> planes) {
  if (!std::is_sorted(keys.begin(), keys.end()) ||
      std::adjacent_find(keys.begin(), keys.end()) != keys.end())
    throw Error("joint pairs: the keys must be sorted and distinct");
  if (!planes.empty() && planes.size() != keys.size())
    throw Error("joint pairs: one plane per key, or none");
  if (planes.empty()) planes.resize(keys.size());
  keys_ = std::move(keys);
  planes_ = std::move(planes);
}

}  // namespace demdfn
