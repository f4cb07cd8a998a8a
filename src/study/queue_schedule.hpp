// The order and the split of a study's model queue, from each model's estimated cost
// (model_cost.hpp): the local queue, the MPI ranks and the job-array shards all start the
// longest models first, so that no core waits alone on one long model at the end; and a
// job array's shards get equal shares of the estimated work. Both are deterministic
// functions of the costs, so every shard of an array computes the same split.
#pragma once
#include <cstddef>
#include <string_view>
#include <vector>

namespace demdfn {

// Indices of `costs`, largest cost first; equal costs keep their order.
std::vector<std::size_t> longest_first(const std::vector<double>& costs);

// Shard of each model (0 .. count-1), longest first to the shard with the least work so far
// (the lowest-numbered one among equals): greedy longest-processing-time, whose largest shard
// exceeds the smallest by at most one model's cost.
std::vector<int> assign_shards(const std::vector<double>& costs, int count);

// "K/N" of `--shard K/N` (1 <= K <= N). Throws demdfn::Error naming the option and the rule.
struct Shard {
  int index = 1;  // K, from 1
  int count = 1;  // N
};
Shard parse_shard(std::string_view text);

}  // namespace demdfn
