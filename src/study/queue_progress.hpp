// Progress of a study's model queue on stderr, the same for the local queue and the MPI
// ranks: a line per model as it ends, with the share of the estimated work done (model
// costs, model_cost.hpp) and the time left: the work not yet done at the seconds per unit
// of cost the finished models took, shared by the workers. Models found already done are
// counted into one line (a rerun of a study of 10^4 models prints a handful of lines, not
// 10^4). At the end, a table of the models that failed. Thread-safe; constant work per model.
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "study/model_queue.hpp"

namespace demdfn {

// "42 s", "3 min 05 s", "2 h 07 min".
std::string duration_text(double seconds);

class QueueProgress {
 public:
  // `total_cost`: the summed cost of every model the queue holds; `workers`: models at once.
  QueueProgress(std::size_t models, double total_cost, int workers, bool print);

  // Model `label` (cost `cost`) has ended with `status`.
  void ended(const std::string& label, double cost, const ModelStatus& status);
  // Prints what is still counted and the failure table.
  void finish();

  // Estimated seconds left, from the work done and the time it took; negative while unknown.
  double seconds_left() const;

 private:
  void flush_reused();
  double elapsed() const;
  double seconds_left_locked() const;

  std::size_t models_, ended_ = 0, reused_pending_ = 0;
  double total_cost_, done_cost_ = 0.0;            // done: ended in any way
  double timed_cost_ = 0.0, timed_seconds_ = 0.0;  // of the models computed from the start
  int workers_;
  bool print_;
  std::chrono::steady_clock::time_point start_, last_reused_line_;
  std::vector<std::pair<std::string, std::string>> failures_;  // label, error
  mutable std::mutex mutex_;
};

}  // namespace demdfn
