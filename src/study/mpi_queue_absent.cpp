// The MPI study runner of a demdfn built without MPI (CMake DEMDFN_MPI=OFF, or OpenMPI not
// found): starting a session says so. Compiled instead of mpi_queue.cpp.
#include "core/error.hpp"
#include "study/mpi_queue.hpp"

namespace demdfn {

bool mpi_built_in() {
  return false;
}

MpiStudySession::MpiStudySession() {
  throw Error(
      "study: started by an MPI launcher with several processes, but this demdfn was built "
      "without MPI: rebuild it with libopenmpi-dev installed (CMake -DDEMDFN_MPI=ON), run the "
      "study without mpirun, or run it as a job array with --shard K/N and --collect");
}

MpiStudySession::~MpiStudySession() = default;

// Never reached: the constructor refuses.
int MpiStudySession::threads_for(int requested) const {
  return requested;
}

std::vector<ModelStatus> MpiStudySession::run(const std::vector<QueuedModel>&,
                                              const MpiQueueOptions&) {
  return {};
}

void MpiStudySession::serve(const MpiQueueOptions&) {}

void MpiStudySession::release_workers() {}

}  // namespace demdfn
