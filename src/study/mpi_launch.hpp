// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun), read from the
// environment the launcher sets, without starting MPI: a study started by a launcher runs its
// queue over the ranks (mpi_queue.hpp); one started by hand never touches MPI.
#pragma once
#include <optional>
#include <string>

namespace demdfn {

struct MpiLaunch {
  std::string variable;  // the environment variable that told, e.g. OMPI_COMM_WORLD_SIZE
  std::string value;
  // Whether the launch may hold other processes: a size other than 1, or a rank other than 0
  // where only the rank is known.
  bool several_processes() const;
};

// The launcher's variable, or nothing when the process was started by hand.
std::optional<MpiLaunch> mpi_launch();

}  // namespace demdfn
