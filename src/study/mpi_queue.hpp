// A study's model queue over the ranks of an MPI job (`mpirun -n N demdfn study ...`): rank 0
// plans, hands the models out longest first as ranks become free, runs models itself on a
// second thread, and writes the outputs; every rank runs one model at a time with its own
// OpenMP threads. Each model goes through run_queued_model (model_queue.hpp) into the shared
// study folder, so the reuse and resume rules are the local queue's: a study begun under MPI
// can be finished without it, and the reverse. A model that fails on a rank is reported and
// the others go on. Messages are small (a model's config as TOML, its status back); waiting
// ranks poll with short sleeps instead of OpenMPI's busy wait, which would take a core from
// the models. Built with MPI (CMake DEMDFN_MPI and OpenMPI found: mpi_queue.cpp), or without
// (mpi_queue_absent.cpp, whose session refuses with a message).
#pragma once
#include <functional>
#include <vector>

#include "study/model_queue.hpp"

namespace demdfn {

// Whether this demdfn has the MPI runner (built with MPI).
bool mpi_built_in();

struct MpiQueueOptions {
  int threads_per_rank = 0;  // OpenMP threads of each rank's model; 0: its share of the node
  bool progress = true;      // rank 0's progress lines
  std::function<bool()> stop_requested;
};

// MPI from MPI_Init to MPI_Finalize. Rank 0 calls run(), every other rank serve().
class MpiStudySession {
 public:
  MpiStudySession();  // throws demdfn::Error when MPI cannot start (or is not built in)
  ~MpiStudySession();
  MpiStudySession(const MpiStudySession&) = delete;
  MpiStudySession& operator=(const MpiStudySession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // The OpenMP threads a rank's model runs with, for `requested` (0: the cores this rank may
  // use, shared with the other ranks of its node when the launcher did not bind it).
  int threads_for(int requested) const;

  // Rank 0: runs the models over every rank, itself included; statuses in the models' order.
  std::vector<ModelStatus> run(const std::vector<QueuedModel>& models,
                               const MpiQueueOptions& options);
  // Other ranks: runs the models rank 0 sends until it has none left.
  void serve(const MpiQueueOptions& options);

 private:
  void release_workers();  // rank 0: tells every rank still waiting that there is no work

  int rank_ = 0, size_ = 1, ranks_on_node_ = 1;
  bool released_ = false;
};

}  // namespace demdfn
