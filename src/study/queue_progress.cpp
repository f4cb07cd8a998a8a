#include "study/queue_progress.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace demdfn {

namespace {

// At most one "already done" line per this many seconds.
constexpr double kReusedLineSeconds = 1.0;

double seconds_between(std::chrono::steady_clock::time_point a,
                       std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

}  // namespace

std::string duration_text(double seconds) {
  const auto s = static_cast<long>(std::llround(std::max(0.0, seconds)));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", s / 60, s % 60);
  return fmt::format("{} h {:02d} min", s / 3600, (s % 3600) / 60);
}

QueueProgress::QueueProgress(std::size_t models, double total_cost, int workers, bool print)
    : models_(models),
      total_cost_(total_cost),
      workers_(std::max(1, workers)),
      print_(print),
      start_(std::chrono::steady_clock::now()),
      last_reused_line_(start_) {}

double QueueProgress::elapsed() const {
  return seconds_between(start_, std::chrono::steady_clock::now());
}

double QueueProgress::seconds_left() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return seconds_left_locked();
}

double QueueProgress::seconds_left_locked() const {
  if (!(timed_cost_ > 0.0)) return -1.0;
  const double left = std::max(0.0, total_cost_ - done_cost_);
  return left * (timed_seconds_ / timed_cost_) / workers_;
}

void QueueProgress::flush_reused() {
  if (reused_pending_ == 0) return;
  if (print_)
    fmt::print(stderr, "[{}/{}] {} model{} already done (reused)\n", ended_, models_,
               reused_pending_, reused_pending_ == 1 ? "" : "s");
  reused_pending_ = 0;
  last_reused_line_ = std::chrono::steady_clock::now();
}

void QueueProgress::ended(const std::string& label, double cost, const ModelStatus& status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++ended_;
  done_cost_ += cost;
  if (status.outcome == ModelOutcome::reused) {
    ++reused_pending_;
    if (ended_ == models_ ||
        seconds_between(last_reused_line_, std::chrono::steady_clock::now()) > kReusedLineSeconds)
      flush_reused();
    return;
  }
  flush_reused();
  if (status.outcome == ModelOutcome::computed) {  // a resumed one took only part of its time
    timed_cost_ += cost;
    timed_seconds_ += status.seconds;
  }
  if (status.outcome == ModelOutcome::failed)
    failures_.emplace_back(label, first_line(status.error));
  if (!print_) return;
  const double done = total_cost_ > 0.0 ? done_cost_ / total_cost_ : 1.0;
  std::string line =
      fmt::format("[{}/{}] {}: {} in {:.1f} s; {:.0f} % of the work in {}", ended_, models_, label,
                  name_of(status.outcome), status.seconds, 100.0 * done, duration_text(elapsed()));
  const double left = seconds_left_locked();
  if (ended_ < models_ && left >= 0.0) line += ", about " + duration_text(left) + " left";
  if (!status.error.empty()) line += ": " + first_line(status.error);
  fmt::print(stderr, "{}\n", line);
}

void QueueProgress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  flush_reused();
  if (!print_ || failures_.empty()) return;
  std::size_t width = 5;
  for (const auto& f : failures_) width = std::max(width, f.first.size());
  fmt::print(stderr, "{} of {} models failed (each folder's log.txt has the details):\n",
             failures_.size(), models_);
  fmt::print(stderr, "  {:<{}}  error\n", "model", width);
  for (const auto& [label, error] : failures_)
    fmt::print(stderr, "  {:<{}}  {}\n", label, width, error);
}

}  // namespace demdfn
