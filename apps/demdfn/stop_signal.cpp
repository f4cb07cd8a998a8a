#include "stop_signal.hpp"

#include <atomic>
#include <csignal>

namespace demdfn::cli {

namespace {
std::atomic<bool> stop_signal{false};
extern "C" void on_stop_signal(int) {
  stop_signal.store(true);
}
}  // namespace

std::function<bool()> install_stop_signal() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return []() { return stop_signal.load(); };
}

}  // namespace demdfn::cli
