#include "study/mpi_queue.hpp"

#include <fmt/core.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "core/error.hpp"
#include "study/queue_progress.hpp"
#include "study/queue_schedule.hpp"

namespace demdfn {

namespace {

// Worker to rank 0: a status (index -1: ready for the first model). Rank 0 to a worker: a
// model, or no more work.
constexpr int kStatusTag = 1, kModelTag = 2, kDoneTag = 3;

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Waits for a message from `from` (or any rank) with sleeps between polls that grow from
// 0.2 to 20 ms: a blocking receive would spin a core at full speed all the while.
MPI_Status wait_for_message(int from) {
  auto pause = std::chrono::microseconds(200);
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
}

std::string receive_text(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

std::string status_message(long index, const ModelStatus& s) {
  return nlohmann::json{{"index", index},
                        {"outcome", static_cast<int>(s.outcome)},
                        {"seconds", s.seconds},
                        {"error", s.error}}
      .dump();
}

std::string model_message(std::size_t index, const QueuedModel& m) {
  return nlohmann::json{{"index", index},
                        {"label", m.label},
                        {"folder", m.folder.string()},
                        {"config", to_toml(m.config)},
                        {"cost", m.cost}}
      .dump();
}

// The model of a message; the config is parsed as the model folder's config.toml.
QueuedModel model_of(const nlohmann::json& j) {
  QueuedModel m;
  m.label = j.at("label").get<std::string>();
  m.folder = j.at("folder").get<std::string>();
  m.cost = j.at("cost").get<double>();
  m.config = parse_config(j.at("config").get<std::string>(), (m.folder / "config.toml").string());
  return m;
}

// The queue's longest-first order, shared by rank 0's own worker thread and the ranks it
// serves; after a stop nothing more is handed out.
class Dispenser {
 public:
  Dispenser(const std::vector<QueuedModel>& models, std::function<bool()> stop_requested)
      : stop_requested_(std::move(stop_requested)) {
    std::vector<double> costs;
    for (const QueuedModel& m : models) costs.push_back(m.cost);
    order_ = longest_first(costs);
  }
  std::optional<std::size_t> next() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (stop_requested_ && stop_requested_()) stopping_ = true;
    if (stopping_ || handed_ == order_.size()) return std::nullopt;
    return order_[handed_++];
  }
  void stop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  // The models never handed out (after a stop).
  std::vector<std::size_t> left() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return {order_.begin() + static_cast<long>(handed_), order_.end()};
  }

 private:
  std::function<bool()> stop_requested_;
  std::vector<std::size_t> order_;
  std::size_t handed_ = 0;
  bool stopping_ = false;
  mutable std::mutex mutex_;
};

}  // namespace

bool mpi_built_in() {
  return true;
}

MpiStudySession::MpiStudySession() {
  // Only this (the main) thread calls MPI; rank 0's model thread and OpenMP's never do.
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw Error("study: MPI could not start (MPI_Init_thread failed)");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw Error("study: this MPI library cannot run threads beside MPI (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &ranks_on_node_);
  MPI_Comm_free(&node);
}

MpiStudySession::~MpiStudySession() {
  if (rank_ == 0) release_workers();
  MPI_Finalize();
}

int MpiStudySession::threads_for(int requested) const {
  if (requested > 0) return requested;
  // A rank bound to some cores by the launcher may use all of them; an unbound one shares
  // the node's cores with the node's other ranks.
  const int usable = std::max(1, omp_get_num_procs());
  const int node = std::max<int>(1, static_cast<int>(std::thread::hardware_concurrency()));
  return usable < node ? usable : std::max(1, usable / ranks_on_node_);
}

void MpiStudySession::release_workers() {
  if (released_) return;
  released_ = true;
  // Every worker's first message is its "ready" status: answer each with "no work".
  for (int waiting = size_ - 1; waiting > 0; --waiting) {
    const MPI_Status probed = wait_for_message(MPI_ANY_SOURCE);
    receive_text(probed);
    send_text({}, probed.MPI_SOURCE, kDoneTag);
  }
}

std::vector<ModelStatus> MpiStudySession::run(const std::vector<QueuedModel>& models,
                                              const MpiQueueOptions& options) {
  std::vector<ModelStatus> result(models.size());
  Dispenser dispenser(models, options.stop_requested);
  QueueProgress progress(models.size(), total_cost(models), size_, options.progress);
  const auto record = [&](std::size_t k, const ModelStatus& status) {
    result[k] = status;  // each index is handed out once: no two threads write one slot
    if (status.outcome == ModelOutcome::stopped) dispenser.stop();
    progress.ended(models[k].label, models[k].cost, status);
  };
  const int threads = threads_for(options.threads_per_rank);
  std::thread own([&]() {
    while (const auto k = dispenser.next())
      record(*k, run_queued_model(models[*k], threads, options.stop_requested));
  });
  for (int serving = size_ - 1; serving > 0;) {
    const MPI_Status probed = wait_for_message(MPI_ANY_SOURCE);
    const nlohmann::json reply = nlohmann::json::parse(receive_text(probed));
    const long index = reply.at("index").get<long>();
    if (index >= 0)
      record(static_cast<std::size_t>(index),
             {static_cast<ModelOutcome>(reply.at("outcome").get<int>()),
              reply.at("seconds").get<double>(), reply.at("error").get<std::string>()});
    if (const auto k = dispenser.next()) {
      send_text(model_message(*k, models[*k]), probed.MPI_SOURCE, kModelTag);
    } else {
      send_text({}, probed.MPI_SOURCE, kDoneTag);
      --serving;
    }
  }
  released_ = true;
  own.join();
  for (std::size_t k : dispenser.left()) result[k].outcome = ModelOutcome::stopped;
  progress.finish();
  return result;
}

void MpiStudySession::serve(const MpiQueueOptions& options) {
  const int threads = threads_for(options.threads_per_rank);
  send_text(status_message(-1, {}), 0, kStatusTag);
  for (;;) {
    const MPI_Status probed = wait_for_message(0);
    const std::string text = receive_text(probed);
    if (probed.MPI_TAG == kDoneTag) return;
    const nlohmann::json j = nlohmann::json::parse(text);
    ModelStatus status;
    try {
      status = run_queued_model(model_of(j), threads, options.stop_requested);
    } catch (const std::exception& e) {  // a config this rank cannot read
      status = {ModelOutcome::failed, 0.0, e.what()};
    }
    send_text(status_message(j.at("index").get<long>(), status), 0, kStatusTag);
  }
}

}  // namespace demdfn
